#include "rover_turn_assist/elevation/param_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
void ParamMap::fail(const std::string& key, const std::string& what) const
{
  throw ConfigError((context_.empty() ? "" : context_ + ": ") + "parameter '" + key + "' " + what);
}

double ParamMap::getDouble(const std::string& key, double def, double min, double max) const
{
  auto it = values_.find(key);
  if (it == values_.end())
    return def;
  double v = 0.0;
  if (const double* d = std::get_if<double>(&it->second))
    v = *d;
  else if (const long* l = std::get_if<long>(&it->second))
    v = static_cast<double>(*l);
  else
    fail(key, "must be a number");
  if (!std::isfinite(v) || v < min || v > max)
  {
    std::ostringstream os;
    os << "= " << v << " is outside [" << min << ", " << max << "]";
    fail(key, os.str());
  }
  return v;
}

long ParamMap::getInt(const std::string& key, long def, long min, long max) const
{
  auto it = values_.find(key);
  if (it == values_.end())
    return def;
  const long* l = std::get_if<long>(&it->second);
  if (!l)
    fail(key, "must be an integer");
  if (*l < min || *l > max)
    fail(key, "= " + std::to_string(*l) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return *l;
}

bool ParamMap::getBool(const std::string& key, bool def) const
{
  auto it = values_.find(key);
  if (it == values_.end())
    return def;
  const bool* b = std::get_if<bool>(&it->second);
  if (!b)
    fail(key, "must be true or false");
  return *b;
}

std::string ParamMap::getString(const std::string& key, const std::string& def,
                                const std::vector<std::string>& allowed) const
{
  auto it = values_.find(key);
  if (it == values_.end())
    return def;
  const std::string* s = std::get_if<std::string>(&it->second);
  if (!s)
    fail(key, "must be a string");
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *s) == allowed.end())
  {
    std::string list;
    for (const auto& a : allowed)
      list += (list.empty() ? "" : ", ") + a;
    fail(key, "= '" + *s + "' is not one of: " + list);
  }
  return *s;
}

void ParamMap::requireOnly(const std::vector<std::string>& allowed) const
{
  for (const auto& kv : values_)
    if (std::find(allowed.begin(), allowed.end(), kv.first) == allowed.end())
      fail(kv.first, "is unknown");
}
}  // namespace rover_turn_assist::elevation
