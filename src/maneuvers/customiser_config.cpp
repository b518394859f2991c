#include "rover_turn_assist/maneuvers/customiser_config.h"

#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::maneuvers
{
void CustomiserNodeConfig::validate() const
{
  maneuvers::validate(limits, "parameter ~");
  maneuvers::validate(planner, "parameter ~");
  Method unused;
  if (!parseMethod(default_method, unused))
    throw ConfigError("parameter ~default_method '" + default_method + "' is not a method");
  if (alternatives < 0 || alternatives > 32)
    throw ConfigError("parameter ~alternatives = " + std::to_string(alternatives) + " must be in 0..32");
  common::requireRange(tf_timeout_s, 0.0, 10.0, "parameter ~tf_timeout_s", "s");
  common::requireRange(holonomic_timeout_s, 0.0, 60.0, "parameter ~holonomic_timeout_s", "s");
  // 0 s would fail every request before the planner could answer.
  common::requirePositive(holonomic_timeout_s, "parameter ~holonomic_timeout_s");
  common::requireRange(marker_step_m, 0.05, 5.0, "parameter ~marker_step_m", "m");
  if (base_frame.empty())
    throw ConfigError("parameter ~base_frame must not be empty");
}
}  // namespace rover_turn_assist::maneuvers
