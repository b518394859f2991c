#include "rover_turn_assist/teleop/relay_rules.h"

#include <cmath>
#include <set>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::teleop
{
namespace
{
std::string describe(std::size_t index, const RelayRule& rule)
{
  return "relay rule " + std::to_string(index) + " (" + rule.input + " -> " + rule.output + ")";
}

// operator_ns + "/" + name, where an absolute name keeps its root under the namespace:
// ("/operator", "/move_base_simple/goal") -> "/operator/move_base_simple/goal".
std::string join(const std::string& ns, const std::string& name)
{
  std::string head = ns;
  while (!head.empty() && head.back() == '/')
    head.pop_back();
  std::string tail = name;
  while (!tail.empty() && tail.front() == '/')
    tail.erase(tail.begin());
  return head + "/" + tail;
}
}  // namespace

void validateRelayRules(const std::vector<RelayRule>& rules)
{
  std::set<std::string> outputs;
  std::set<std::string> inputs;
  for (const auto& rule : rules)
    inputs.insert(rule.input);
  for (std::size_t i = 0; i < rules.size(); ++i)
  {
    const RelayRule& rule = rules[i];
    if (rule.input.empty() || rule.output.empty())
      throw ConfigError(describe(i, rule) + ": empty topic name");
    if (rule.input == rule.output)
      throw ConfigError(describe(i, rule) + ": input and output are the same topic");
    if (!std::isfinite(rule.delay_s) || rule.delay_s < 0.0)
      throw ConfigError(describe(i, rule) + ": delay_s must be finite and >= 0, got " + std::to_string(rule.delay_s));
    if (!outputs.insert(rule.output).second)
      throw ConfigError(describe(i, rule) + ": output topic already used by another rule");
    if (inputs.count(rule.output) != 0)
      throw ConfigError(describe(i, rule) + ": output topic is also relayed as an input");
  }
}

std::vector<RelayRule> twoWayRules(const std::string& operator_ns, const std::vector<std::string>& uplink,
                                   const std::vector<std::string>& downlink, double delay_s)
{
  std::string trimmed = operator_ns;
  while (!trimmed.empty() && trimmed.back() == '/')
    trimmed.pop_back();
  if (trimmed.empty())
    throw ConfigError("operator_ns must name a namespace other than the root, got '" + operator_ns + "'");
  std::vector<RelayRule> rules;
  for (const auto& name : uplink)
    rules.push_back({join(trimmed, name), name, delay_s});
  for (const auto& name : downlink)
    rules.push_back({name, join(trimmed, name), delay_s});
  return rules;
}
}  // namespace rover_turn_assist::teleop
