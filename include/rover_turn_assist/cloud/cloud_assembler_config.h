#pragma once
/// @file cloud_assembler_node's parameters, checked without ROS (docs/cloud.md); the node
/// reads them in readConfig().
#include <cmath>
#include <string>

#include "rover_turn_assist/cloud/sweep_assembler.h"

namespace rover_turn_assist::cloud
{
/// The node's private parameters (docs/cloud.md), read by readConfig() in the node.
struct CloudAssemblerConfig
{
  std::string fixed_frame = "odom";
  double tf_tolerance_s = 0.1;  ///< [s], [0, 10]
  /// Rays seen along a line more grazing than this are mixed pixels, dropped
  /// (cloud::dropMixedPixels) [rad], [0, 1.5]; 0 keeps every ray.
  double mixed_pixel_min_angle_rad = 10.0 * M_PI / 180.0;
  SweepAssembler::Config sweep;  ///< ~sweep_wait_s, ~max_buffered_scans
  int queue_size = 200;          ///< scans, > 0

  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::cloud
