#pragma once
/// @file mount_calibration_node's parameters, checked without ROS (docs/cloud.md); the
/// node reads them in readConfig().
#include <string>

#include "rover_turn_assist/cloud/mount_calibration.h"

namespace rover_turn_assist::cloud
{
/// The node's private parameters (docs/cloud.md), read by readConfig() in the node.
struct MountCalibrationNodeConfig
{
  std::string calibration_file;  ///< empty: ROS_HOME/rover_turn_assist/calibration.yaml
  std::string base_frame = "base_link";
  bool calibrate_on_start = false;
  bool write_file = true;         ///< of the calibration on start
  double sweep_timeout_s = 30.0;  ///< [s], > 0
  MountCalibrationConfig calibration;

  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::cloud
