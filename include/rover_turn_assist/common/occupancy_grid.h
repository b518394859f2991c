#pragma once
/// @file ROS-free occupancy grid with nav_msgs/OccupancyGrid's conventions.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace rover_turn_assist::common
{
/// Row-major grid; cell (cx, cy) covers [origin_x + cx*res, origin_x + (cx+1)*res) x the same in y;
/// row 0 is the lowest y. Values: 0 free .. 100 lethal, -1 unknown (nav_msgs/OccupancyGrid).
struct OccupancyGrid
{
  static constexpr std::int8_t FREE = 0;
  static constexpr std::int8_t LETHAL = 100;
  static constexpr std::int8_t UNKNOWN = -1;

  std::string frame_id = "odom";
  double resolution_m = 0.01;
  int width = 0;
  int height = 0;
  double origin_x_m = 0.0;  ///< lower-left corner of cell (0,0)
  double origin_y_m = 0.0;
  std::vector<std::int8_t> data;

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  std::int8_t at(int cx, int cy) const { return data[static_cast<std::size_t>(cy) * width + cx]; }
  std::int8_t& at(int cx, int cy) { return data[static_cast<std::size_t>(cy) * width + cx]; }
  /// Cell containing world point (x, y); may lie outside the grid.
  void worldToCell(double x_m, double y_m, int& cx, int& cy) const
  {
    cx = static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m));
    cy = static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m));
  }
  double cellCenterX(int cx) const { return origin_x_m + (cx + 0.5) * resolution_m; }
  double cellCenterY(int cy) const { return origin_y_m + (cy + 0.5) * resolution_m; }
  /// @return true if sizes are positive, finite and data holds width*height cells.
  bool consistent() const
  {
    return width > 0 && height > 0 && std::isfinite(resolution_m) && resolution_m > 0.0 && std::isfinite(origin_x_m) &&
           std::isfinite(origin_y_m) && data.size() == static_cast<std::size_t>(width) * height;
  }
};
}  // namespace rover_turn_assist::common
