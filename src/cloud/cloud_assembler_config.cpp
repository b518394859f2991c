#include "rover_turn_assist/cloud/cloud_assembler_config.h"

#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::cloud
{
void CloudAssemblerConfig::validate() const
{
  if (fixed_frame.empty())
    throw ConfigError("parameter ~fixed_frame must not be empty");
  common::requireRange(tf_tolerance_s, 0.0, 10.0, "parameter ~tf_tolerance_s", "s");
  common::requireRange(mixed_pixel_min_angle_rad, 0.0, 1.5, "parameter ~mixed_pixel_min_angle_rad", "rad");
  try
  {
    sweep.validate();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(std::string("parameter ~") + e.what());
  }
  if (queue_size <= 0)
    throw ConfigError("parameter ~queue_size must be > 0");
}
}  // namespace rover_turn_assist::cloud
