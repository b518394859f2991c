#pragma once
/// @file The grid a planner plans on: the latest map with the rover's footprint free where it stands.
#include <cmath>
#include <optional>
#include <utility>

#include "rover_turn_assist/common/occupancy_grid.h"

namespace rover_turn_assist::common
{
/// The map is as old as its sweep, the rover's pose is current: the footprint at the current pose
/// is marked free (markFootprintFree) on a copy of the received map, again whenever the rover has
/// moved by more than half a cell or half a degree since.
class FootprintFreeGrid
{
public:
  FootprintFreeGrid(const BodyRect& footprint, double margin_m) : footprint_(footprint), margin_m_(margin_m) {}

  /// A new map; the footprint is marked at the last pose given to update(), if any.
  void setReceived(const OccupancyGrid& grid)
  {
    received_ = grid;
    grid_ = grid;
    if (pose_)
      mark();
  }
  bool hasMap() const { return received_.has_value(); }

  /// The rover stands at (x_m, y_m, yaw_rad) in the map's frame. @return true if the planning
  /// grid changed (the caller rebuilds what it derived from it).
  bool update(double x_m, double y_m, double yaw_rad)
  {
    if (pose_ && received_)
    {
      const double dx = x_m - pose_->x, dy = y_m - pose_->y;
      const double dyaw = std::remainder(yaw_rad - pose_->yaw, 2.0 * M_PI);
      if (std::hypot(dx, dy) <= 0.5 * received_->resolution_m && std::abs(dyaw) <= 0.5 * M_PI / 180.0)
        return false;
    }
    pose_ = Pose{x_m, y_m, yaw_rad};
    if (!received_)
      return false;
    grid_ = *received_;
    mark();
    return true;
  }

  /// The received map with the footprint free. Precondition: hasMap().
  const OccupancyGrid& grid() const { return grid_; }
  /// Cells the last marking changed.
  int lastChanged() const { return changed_; }

private:
  struct Pose
  {
    double x, y, yaw;
  };
  int mark()
  {
    changed_ = markFootprintFree(grid_, footprint_, margin_m_, pose_->x, pose_->y, pose_->yaw);
    return changed_;
  }

  BodyRect footprint_;
  double margin_m_;
  std::optional<OccupancyGrid> received_;
  OccupancyGrid grid_;
  std::optional<Pose> pose_;
  int changed_ = 0;
};
}  // namespace rover_turn_assist::common
