#pragma once
/// @file Traversability grid from the filtered elevation and the Pfaff classes.
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/elevation_map.h"

namespace rover_turn_assist::elevation
{
/// Thresholds (YAML section elevation_mapper). A cell is lethal (100) if it is a vertical
/// structure, rises more than max_step_m above the lowest known cell within step_window_m, its
/// roughness over slope_window_m exceeds the limit, or its slope over slope_window_m does while
/// the relief within step_window_m (highest minus lowest known cell) exceeds the climbable rise
/// R = min(max_step_m, window width x tan(max_slope_rad)) (a steep plane among heights within R of
/// each other is the edge of a step the rover climbs: its slope term is at most relief / R), if
/// a ceiling (layer::CEILING closed with a square of radius ceiling_window_m: it covers the cells
/// between a ceiling's samples, never beyond them) is between max_step_m and gap_clearance_m
/// above it (under a low table), or it belongs to a plateau: a 4-connected region of
/// non-lethal cells whose lowest cell is more than max_step_m above the lowest cell within
/// step_window_m + slope_window_m of the region (the top of a wide box). Otherwise its cost is
/// 99 x the largest of step/max_step, slope/max_slope, roughness/max_roughness (0 = flat): below
/// 100 the rover can drive there.
/// A ceiling only counts where no 8-neighbour without a ceiling of its own has points across
/// it: a wall face split between two cells leaves false gaps in each, the neighbour fills them.
struct TraversabilityConfig
{
  double max_step_m = 0.05;     ///< climbable step
  double step_window_m = 0.15;  ///< radius of the window the step is measured in
  double max_slope_rad = 0.35;
  double max_roughness_m = 0.03;   ///< RMS deviation from the local plane
  double slope_window_m = 0.05;    ///< half size of the slope/roughness window (plane fit)
  double gap_clearance_m = 0.415;  ///< headroom the rover needs (URDF height + overhang margin)
  double ceiling_window_m = 0.10;  ///< closing radius: gaps up to twice this between a ceiling's samples are covered
  double interval_join_m = 0.10;   ///< height gaps up to this are one surface (GridConfig's)
  int unknown_value = common::OccupancyGrid::UNKNOWN;  ///< what cells without data become (-1, 0..100)
  /// Cost of Knowledge::BOUNDED cells (hidden in a shadow, traversable by the height bound),
  /// 0..99; below the planner's lethal_threshold they are planned through.
  int bounded_cost = 30;

  /// @throw ConfigError naming the first bad field.
  void validate() const;
};

/// An axis-aligned box in the robot frame (x forward, y left) [m].
struct RobotBox
{
  double min_x_m = 0.0, max_x_m = 0.0, min_y_m = 0.0, max_y_m = 0.0;
};

/// The robot's pose in the map's frame.
struct RobotPose
{
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

/// Areas a tilting laser never sees but the rover can be assumed to drive on, each grown by
/// margin_m on every side: the footprint (the rover stands there; costmap_2d clears its
/// footprint the same way) and the blind zone, the strip between the front of the footprint and
/// the line where the laser's lowest-tilt rays meet the ground (0 = the ground under base_link).
/// An obstacle in the blind zone taller than the rays passing over it is still seen: only its
/// unknown cells are assumed free. Empty boxes are left out. @throw ConfigError if margin_m < 0.
std::vector<RobotBox> assumedFreeBoxes(const common::VehicleGeometry& vehicle, bool footprint, bool blind_zone,
                                       double margin_m);

/// An occupancy grid on the map's geometry and frame with every cell set to fill.
common::OccupancyGrid gridLike(const ElevationMap& map, std::int8_t fill);

/// Compute the grid from layer::FILTERED (layer::ELEVATION if there is no filtered layer) and
/// layer::CLASS; GAP cells use their floor (already in elevation). FROM_ABOVE cells (and cells
/// without a class, e.g. filled holes) that end up below lethal become CellClass::TRAVERSABLE;
/// GAP cells keep their class. Unknown cells that layer::KNOWLEDGE (if present) marks BOUNDED get
/// bounded_cost. Unknown cells inside assumed_free (boxes placed at pose) get
/// cost 0 instead of unknown_value; seen cells keep their cost. Cells whose layer::KNOWLEDGE (if
/// present) is DRIVEN_OVER get cost 0.
/// @return a grid with the map's geometry and frame, identity orientation.
/// @throw DataError if the map lacks the elevation or class layer.
common::OccupancyGrid computeTraversability(ElevationMap& map, const TraversabilityConfig& config,
                                            const std::vector<RobotBox>& assumed_free = {}, const RobotPose& pose = {});
}  // namespace rover_turn_assist::elevation
