#pragma once
/// @file ackermann_path_customiser_node's parameters, checked without ROS (docs/maneuvers.md);
/// the node reads them in readConfig().
#include <string>

#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
/// The node's private parameters (docs/maneuvers.md), read by readConfig() in the node.
struct CustomiserNodeConfig
{
  /// ~maneuver_speed_mps, ~cusp_penalty_m, ~clearance_margin_m
  VehicleLimits limits;
  /// ~lethal_threshold, ~unknown_is_obstacle, ~max_turn_pieces, ~max_subdivision_depth
  ManeuverPlannerConfig planner;
  std::string base_frame = "base_link";
  std::string default_method = "auto";  ///< a parseMethod name
  int alternatives = 3;                 ///< holonomic paths asked for, 0..32
  double tf_timeout_s = 0.5;            ///< [s], [0, 10]
  double holonomic_timeout_s = 5.0;     ///< [s], (0, 60]
  double marker_step_m = 1.0;           ///< [m], [0.05, 5]

  /// The core configs first (their own wording), then the node's values.
  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::maneuvers
