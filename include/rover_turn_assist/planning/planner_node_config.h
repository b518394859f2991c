#pragma once
/// @file cell_decomposition_planner_node's parameters, checked without ROS (docs/planning.md);
/// the node reads them in readConfig().
#include <string>

namespace rover_turn_assist::planning
{
/// Parameters of cell_decomposition_planner_node (private namespace).
struct PlannerNodeConfig
{
  double radius_margin_m = 0.05;         ///< added to the footprint half width to get the robot radius
  bool unknown_is_obstacle = true;       ///< unknown cells (-1) and the outside of the map are obstacles
  int lethal_threshold = 50;             ///< occupancy >= this is an obstacle, 1..100
  double transform_timeout_s = 0.2;      ///< wait for tf when start/goal are not in the map frame
  std::string base_frame = "base_link";  ///< the rover: its footprint at the latest pose is free

  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::planning
