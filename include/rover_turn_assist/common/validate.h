#pragma once
/// @file The range checks of every configuration's validate(): one wording for all of them.
/// name is the key as the user wrote it, with its context ("elevation grid: resolution_m",
/// "parameter ~cluster"); every check refuses NaN and infinity.
#include <string>

namespace rover_turn_assist::common
{
/// @throw ConfigError "<name> = <value> must be finite" if value is NaN or infinite.
void requireFinite(double value, const std::string& name);
/// @throw ConfigError "<name> = <value> must be positive" unless value is finite and > 0.
void requirePositive(double value, const std::string& name);
/// @throw ConfigError "<name> = <value> must be >= 0" unless value is finite and >= 0.
void requireNonNegative(double value, const std::string& name);
/// @throw ConfigError "<name> = <value> must lie in [lo, hi]" unless value is finite and in the
/// closed interval; lo and hi appear with their unit when one is given (e.g. "m").
void requireRange(double value, double lo, double hi, const std::string& name, const std::string& unit = "");
}  // namespace rover_turn_assist::common
