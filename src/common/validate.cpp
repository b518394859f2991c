#include "rover_turn_assist/common/validate.h"

#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::common
{
namespace
{
/// The shortest form that shows the value (0.5, 1e-05, nan), unlike std::to_string's 0.000010.
std::string show(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void fail(double value, const std::string& name, const std::string& what)
{
  throw ConfigError(name + " = " + show(value) + " must " + what);
}
}  // namespace

void requireFinite(double value, const std::string& name)
{
  if (!std::isfinite(value))
    fail(value, name, "be finite");
}

void requirePositive(double value, const std::string& name)
{
  if (!std::isfinite(value) || value <= 0.0)
    fail(value, name, "be positive");
}

void requireNonNegative(double value, const std::string& name)
{
  if (!std::isfinite(value) || value < 0.0)
    fail(value, name, "be >= 0");
}

void requireRange(double value, double lo, double hi, const std::string& name, const std::string& unit)
{
  if (!std::isfinite(value) || value < lo || value > hi)
    fail(value, name, "lie in [" + show(lo) + ", " + show(hi) + "]" + (unit.empty() ? "" : " " + unit));
}
}  // namespace rover_turn_assist::common
