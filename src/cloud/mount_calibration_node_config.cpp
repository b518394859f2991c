#include "rover_turn_assist/cloud/mount_calibration_node_config.h"

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::cloud
{
void MountCalibrationNodeConfig::validate() const
{
  if (base_frame.empty())
    throw ConfigError("parameter ~base_frame must not be empty");
  common::requirePositive(sweep_timeout_s, "parameter ~sweep_timeout_s");
  cloud::validate(calibration);
}
}  // namespace rover_turn_assist::cloud
