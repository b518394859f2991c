#include "rover_turn_assist/elevation/mapper_node_config.h"

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::elevation
{
void ElevationMapperNodeConfig::validate() const
{
  if (fixed_frame.empty() || robot_frame.empty())
    throw ConfigError("parameters ~fixed_frame and ~robot_frame must not be empty");
  common::requireRange(mesh_cell_stride, 1, 100, "parameter ~mesh_cell_stride");
  common::requirePositive(tf_cache_time_s, "parameter ~tf_cache_time_s");
}
}  // namespace rover_turn_assist::elevation
