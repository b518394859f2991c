#pragma once
/// @file elevation_mapper_node's own parameters, checked without ROS (docs/elevation.md); the
/// node reads them in readConfig().
#include <string>
#include <vector>

namespace rover_turn_assist::elevation
{
/// The node's own private parameters (docs/elevation.md), read by readConfig() in the node; the
/// mapper's thresholds and the filter chain are the core's (readSettings(), also on reload_config).
struct ElevationMapperNodeConfig
{
  std::string fixed_frame = "odom";
  std::string robot_frame = "base_link";
  bool follow_robot = true;
  int mesh_cell_stride = 4;  ///< cells between mesh vertices, 1..100
  /// tf history kept [s], > 0: the shadows are cast from the pose at the sweep cloud's stamp, its
  /// first scan, which a continuous 0.25 deg sweep (20 s) leaves twice tf's default 10 s behind.
  double tf_cache_time_s = 60.0;
  std::vector<std::string> map_layers{"mean", "variance", "count", "min", "max", "filtered", "class"};

  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::elevation
