#pragma once
/// @file ROS-free occupancy grid with nav_msgs/OccupancyGrid's conventions.
#include <algorithm>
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

/// A rectangle in a body frame (x forward, y left) [m].
struct BodyRect
{
  double min_x_m = 0.0, max_x_m = 0.0, min_y_m = 0.0, max_y_m = 0.0;
};

/// Call f(cx, cy) for every cell of a grid (origin, resolution, width x height as in
/// OccupancyGrid) whose centre lies in rect placed at the pose (x_m, y_m, yaw_rad).
template <class F>
void forEachCellInRect(double origin_x_m, double origin_y_m, double resolution_m, int width, int height,
                       const BodyRect& rect, double x_m, double y_m, double yaw_rad, F&& f)
{
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (double bx : {rect.min_x_m, rect.max_x_m})
    for (double by : {rect.min_y_m, rect.max_y_m})
    {
      const double wx = x_m + c * bx - s * by, wy = y_m + s * bx + c * by;
      lo_x = std::min(lo_x, wx);
      hi_x = std::max(hi_x, wx);
      lo_y = std::min(lo_y, wy);
      hi_y = std::max(hi_y, wy);
    }
  const int x0 = std::max(0, static_cast<int>(std::floor((lo_x - origin_x_m) / resolution_m)));
  const int x1 = std::min(width - 1, static_cast<int>(std::floor((hi_x - origin_x_m) / resolution_m)));
  const int y0 = std::max(0, static_cast<int>(std::floor((lo_y - origin_y_m) / resolution_m)));
  const int y1 = std::min(height - 1, static_cast<int>(std::floor((hi_y - origin_y_m) / resolution_m)));
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx)
    {
      const double dx = origin_x_m + (cx + 0.5) * resolution_m - x_m, dy = origin_y_m + (cy + 0.5) * resolution_m - y_m;
      const double rx = c * dx + s * dy, ry = -s * dx + c * dy;
      if (rx >= rect.min_x_m && rx <= rect.max_x_m && ry >= rect.min_y_m && ry <= rect.max_y_m)
        f(cx, cy);
    }
}

/// The rover stands at (x_m, y_m, yaw_rad), so the ground under its footprint is free whatever
/// the map says (a stale sweep, a cell never seen): every cell the footprint overlaps (centre
/// within the footprint grown by half a cell diagonal) becomes FREE, and the unknown cells of the
/// ring up to margin_m around it too (so that a planner's disc at the footprint centre starts on
/// known ground; obstacles in the ring stay). @return the cells changed.
inline int markFootprintFree(OccupancyGrid& grid, const BodyRect& footprint, double margin_m, double x_m, double y_m,
                             double yaw_rad)
{
  auto grow = [&](double by) {
    return BodyRect{footprint.min_x_m - by, footprint.max_x_m + by, footprint.min_y_m - by, footprint.max_y_m + by};
  };
  int changed = 0;
  auto visit = [&](const BodyRect& rect, bool only_unknown) {
    forEachCellInRect(grid.origin_x_m, grid.origin_y_m, grid.resolution_m, grid.width, grid.height, rect, x_m, y_m,
                      yaw_rad, [&](int cx, int cy) {
                        std::int8_t& v = grid.at(cx, cy);
                        if (v == OccupancyGrid::FREE || (only_unknown && v >= 0))
                          return;
                        ++changed;
                        v = OccupancyGrid::FREE;
                      });
  };
  const double half_diagonal = 0.5 * std::sqrt(2.0) * grid.resolution_m;
  visit(grow(half_diagonal + std::max(0.0, margin_m)), true);
  visit(grow(half_diagonal), false);
  return changed;
}
}  // namespace rover_turn_assist::common
