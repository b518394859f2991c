#pragma once
/// @file Collision checking of the rover's oriented rectangle against an occupancy grid.
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
struct CheckerConfig
{
  int lethal_threshold = 50;        ///< cells with a value >= this are obstacles, 1..100
  bool unknown_is_obstacle = true;  ///< treat -1 cells as obstacles
};

/// What a footprint overlaps: why a pose collides.
struct FootprintContact
{
  bool lethal = false;   ///< a cell with a value >= lethal_threshold
  bool unknown = false;  ///< a -1 cell (whether or not unknown_is_obstacle)
  bool outside = false;  ///< the footprint leaves the grid
};

/// Exact footprint test: a pose collides if the rectangle's interior overlaps any obstacle cell
/// or any cell outside the grid. A distance transform accepts poses far from every obstacle
/// without visiting the footprint's cells.
class FootprintChecker
{
public:
  /// @throw DataError if the grid is inconsistent; ConfigError if the threshold is outside 1..100.
  FootprintChecker(const common::OccupancyGrid& grid, const VehicleModel& vehicle, const CheckerConfig& config = {});

  const common::OccupancyGrid& grid() const { return grid_; }
  /// true if the cell is an obstacle or outside the grid.
  bool blocked(int cx, int cy) const
  {
    return !grid_.inside(cx, cy) || blocked_[static_cast<std::size_t>(cy) * grid_.width + cx];
  }
  /// true if the footprint at the pose (grid frame) touches an obstacle cell or leaves the grid.
  bool collides(const Pose2& pose) const;
  /// Every kind of cell the footprint at the pose overlaps (the same overlap test as collides()).
  FootprintContact contact(const Pose2& pose) const;
  /// true if every sample (spacing <= half a cell, at most 2 cm) is collision-free.
  bool pathFree(const Path& path) const;
  /// Centre of the cell to the centre of the nearest obstacle cell (the ring outside the grid counts) [m]:
  /// every point of the cell is within this distance of that obstacle cell's square. 0 if blocked.
  /// Precondition: the cell is inside the grid.
  double cellDistanceM(int cx, int cy) const { return distance_m_[static_cast<std::size_t>(cy) * grid_.width + cx]; }
  /// Distance from a point to the nearest obstacle cell (or the grid border) [m]; 0 inside an obstacle.
  double obstacleDistanceM(double x_m, double y_m) const;
  /// Approximate distance from the footprint at the pose to the nearest obstacle [m] (boundary samples).
  double clearanceM(const Pose2& pose) const;
  /// Sample spacing pathFree() uses [m].
  double sampleStepM() const;

private:
  /// true if a cell (possibly outside the grid) with is(cx, cy) overlaps the footprint's interior.
  template <typename Predicate>
  bool overlapsCell(const Pose2& pose, Predicate is) const;
  /// The same for the rectangle of centre (px, py), axis (c, s) = (cos, sin) of its heading and
  /// half extents hl along it, hw across it [m].
  template <typename Predicate>
  bool overlapsRect(double px, double py, double c, double s, double hl, double hw, Predicate is) const;
  /// true if a blocked cell overlaps that rectangle's interior (radius: hypot(hl, hw)); the
  /// distance transform clears every part far from the obstacles without visiting its cells.
  bool blockedNear(double px, double py, double c, double s, double hl, double hw, double radius) const;

  common::OccupancyGrid grid_;
  VehicleModel vehicle_;
  CheckerConfig config_;
  std::vector<std::uint8_t> blocked_;
  std::vector<float> distance_m_;  ///< centre of cell to centre of nearest blocked cell (border ring blocked)
  double half_length_m_;
  double half_width_m_;
  double centre_offset_m_;  ///< footprint centre ahead of base_link
  double circle_radius_m_;  ///< the footprint's circumradius
};
}  // namespace rover_turn_assist::maneuvers
