#include "rover_turn_assist/planning/planner_node_config.h"

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::planning
{
void PlannerNodeConfig::validate() const
{
  if (base_frame.empty())
    throw ConfigError("parameter ~base_frame must not be empty");
  common::requireRange(radius_margin_m, 0.0, 10.0, "parameter ~radius_margin_m", "m");
  if (lethal_threshold < 1 || lethal_threshold > 100)
    throw ConfigError("parameter ~lethal_threshold = " + std::to_string(lethal_threshold) + " must lie in [1, 100]");
  common::requireRange(transform_timeout_s, 0.0, 10.0, "parameter ~transform_timeout_s", "s");
}
}  // namespace rover_turn_assist::planning
