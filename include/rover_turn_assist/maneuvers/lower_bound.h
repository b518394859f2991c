#pragma once
/// @file Obstacle-aware lower bound on the length of any collision-free path between two poses.
///
/// The Reeds-Shepp distance ignores obstacles, so where a detour is forced it lies far below
/// every feasible path. The free-space bound ignores the turning radius instead: a disc inscribed
/// in the footprint must get from its start to its goal position around the obstacles, and no
/// curve does that shorter than the exact Euclidean shortest path (docs/maneuvers.md, "Lower
/// bound"). The larger of the two is a lower bound for every path the FootprintChecker accepts.
#include <cstdint>
#include <optional>
#include <vector>

#include "rover_turn_assist/maneuvers/footprint_checker.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"

namespace rover_turn_assist::maneuvers
{
/// Cells a point may not enter, with the grid's geometry; outside the mask counts as blocked.
struct BlockedMask
{
  int width = 0;
  int height = 0;
  double resolution_m = 0.0;
  double origin_x_m = 0.0;  ///< lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;
  std::vector<std::uint8_t> blocked;  ///< row-major, non-zero = blocked

  bool blockedCell(int cx, int cy) const
  {
    return cx < 0 || cy < 0 || cx >= width || cy >= height || blocked[static_cast<std::size_t>(cy) * width + cx];
  }
};

/// A polyline in the map frame [m].
struct FreeSpacePath
{
  bool found = false;
  double length_m = 0.0;
  Waypoints points;  ///< start, the obstacle corners it bends around, goal
};

/// Exact Euclidean shortest path of a point that may not enter a blocked cell's interior (it may
/// run along a blocked cell's edge and through the corner two diagonal blocked cells share): A*
/// over the visibility graph of the blocked region's convex corners.
/// @return found = false if start or goal lies in a blocked cell or no path exists.
/// @throw DataError if the mask is inconsistent (size, resolution).
FreeSpacePath shortestFreeSpacePath(const BlockedMask& mask, double start_x_m, double start_y_m, double goal_x_m,
                                    double goal_y_m);

/// The bounds' reference point: the centre of the largest disc inscribed in the footprint nearest
/// base_link.
struct ReferencePoint
{
  double radius_m = 0.0;  ///< the disc's radius
  double ahead_m = 0.0;   ///< its centre ahead of base_link
  double stretch = 1.0;   ///< it travels at most this times base_link's distance: sqrt(1 + (d / rho)^2)
  double reach_m = 0.0;   ///< farthest footprint point from it

  /// Where a base_link pose puts the reference point [m].
  Point2 of(const Pose2& base_link) const;
  /// The base_link pose that puts the reference point at (x_m, y_m), heading yaw_rad.
  Pose2 baseLinkAt(double x_m, double y_m, double yaw_rad) const;
  /// A cell whose centre is at least this far from every obstacle cell's centre holds the whole
  /// footprint, at any heading, with the reference point anywhere in it [m].
  double clearAtAnyHeadingM(double resolution_m) const;
};
ReferencePoint referencePoint(const VehicleModel& vehicle);

/// Probes per cell side so that none is wider than max_probe_m (at least one).
int probesPerCell(double resolution_m, double max_probe_m);

/// A checker for the footprint shrunk by shrink_m on every side; nullopt if nothing is left.
std::optional<FootprintChecker> shrunkFootprintChecker(const common::OccupancyGrid& grid, const VehicleModel& vehicle,
                                                       double shrink_m);

/// Which cells the reference point (the inscribed disc's centre) is kept out of.
enum class BoundMask
{
  /// Cells where the inscribed disc overlaps an obstacle: a distance transform, milliseconds.
  Disc,
  /// Also cells where the rectangle fits at no heading (a diagonal staircase the disc slips
  /// through): probes of 1 cm x 2 deg, split to 0.5 cm x 1 deg where needed, in the cells near
  /// obstacles; about 0.7 s per 256 x 256 street map. Made once per map, for a benchmark's bound.
  Headings
};

/// Cells no point of the reference point's track can be in, for every path whose footprint the
/// checker accepts at samples checker.sampleStepM() apart (docs/maneuvers.md, "Lower bound").
BlockedMask referenceBlockedMask(const FootprintChecker& checker, const VehicleModel& vehicle, BoundMask kind);

/// The two lower bounds and the larger of them [m].
struct LengthLowerBound
{
  double reeds_shepp_m = 0.0;  ///< Reeds-Shepp distance at the minimum radius
  double free_space_m = 0.0;   ///< free-space bound; infinity if the disc cannot get there at all
  double length_m = 0.0;       ///< max of the two
};

/// Lower bound on the length (of base_link's track) of every path from start to goal whose
/// footprint the checker accepts at samples checker.sampleStepM() apart. The disc is the largest
/// inscribed one nearest base_link, at distance d ahead of it; a point that far ahead travels at
/// most sqrt(1 + (d / rho)^2) times base_link's distance, which the free-space bound divides out.
/// Start and goal must be collision-free poses.
LengthLowerBound pathLengthLowerBound(const FootprintChecker& checker, const VehicleModel& vehicle, const Pose2& start,
                                      const Pose2& goal);

/// The same bound with a mask referenceBlockedMask() made for this checker and vehicle.
/// @throw DataError if the mask does not match the checker's grid.
LengthLowerBound pathLengthLowerBound(const BlockedMask& mask, const FootprintChecker& checker,
                                      const VehicleModel& vehicle, const Pose2& start, const Pose2& goal);
}  // namespace rover_turn_assist::maneuvers
