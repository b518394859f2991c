#pragma once
/// @file A small ROS-free parameter map for filters and configuration (the ROS layer converts
/// XmlRpc values into it, the CLI converts YAML).
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace rover_turn_assist::elevation
{
/// Key -> bool, integer, double or string. Getters check type and range and throw ConfigError
/// naming the key (and the context given at construction, e.g. the filter name).
class ParamMap
{
public:
  using Value = std::variant<bool, long, double, std::string>;

  ParamMap() = default;
  /// @param context prefix of every error message (e.g. "filter 'smooth'").
  explicit ParamMap(std::string context) : context_(std::move(context)) {}

  void set(const std::string& key, Value value) { values_[key] = std::move(value); }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::string& context() const { return context_; }
  void setContext(std::string context) { context_ = std::move(context); }
  const std::map<std::string, Value>& values() const { return values_; }

  /// A number (integers are accepted) in [min, max], or def if absent. @throw ConfigError
  double getDouble(const std::string& key, double def, double min, double max) const;
  /// An integer in [min, max], or def if absent. @throw ConfigError (also for 2.5)
  long getInt(const std::string& key, long def, long min, long max) const;
  /// A boolean, or def if absent. @throw ConfigError
  bool getBool(const std::string& key, bool def) const;
  /// One of allowed, or def if absent. @throw ConfigError
  std::string getString(const std::string& key, const std::string& def, const std::vector<std::string>& allowed) const;
  /// @throw ConfigError naming the first key that is not in allowed (catches typos).
  void requireOnly(const std::vector<std::string>& allowed) const;

private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string context_;
  std::map<std::string, Value> values_;
};
}  // namespace rover_turn_assist::elevation
