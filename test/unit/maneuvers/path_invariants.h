#pragma once
/// @file Test helpers: the rover model, test maps, and the checks every returned path must pass.
#include <string>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"

namespace rover_turn_assist::maneuvers::test
{
/// The rover from urdf/outdoor_merlin.urdf and config/outdoor_merlin.yaml.
VehicleModel roverModel();
/// An all-free grid [m].
common::OccupancyGrid freeGrid(double width_m, double height_m, double resolution_m);
/// Marks every cell whose centre lies in [x0, x1] x [y0, y1] [m] lethal.
void fillRect(common::OccupancyGrid& g, double x0_m, double y0_m, double x1_m, double y1_m);
/// rover_sim's corridor_turn scene as a grid (test/data/maneuvers/corridor_turn.yaml holds the same).
common::OccupancyGrid corridorGrid();
/// Start of corridor_turn (scene start_pose): rear axle on the corridor axis, facing the closed end.
Pose2 corridorStart();
/// Independent exact test (polygon clipping, no shared code with FootprintChecker).
bool footprintTouchesObstacle(const common::OccupancyGrid& grid, const VehicleModel& v, const Pose2& pose);
/// Empty string if the path satisfies every invariant of the contract, else the first violation:
/// start/goal within 1 cm and 0.5 deg, |curvature| <= 1/rho, steering matches curvature,
/// segments join, length >= Reeds-Shepp distance and >= the obstacle-aware lower bound (2 mm for
/// the ends' tolerance), footprint free at every sample (<= half a cell).
std::string pathViolation(const Path& path, const Pose2& start, const Pose2& goal, const common::OccupancyGrid& grid,
                          const VehicleModel& v);
/// Empty string if auto finds a path along the holonomic waypoints that satisfies every invariant
/// and is no shorter than bound_m, else why not.
std::string autoPathNoShorterThan(const ManeuverPlanner& planner, const common::OccupancyGrid& grid, const Pose2& start,
                                  const Pose2& goal, const Waypoints& holonomic, double bound_m);
}  // namespace rover_turn_assist::maneuvers::test
