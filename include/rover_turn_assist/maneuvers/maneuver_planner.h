#pragma once
/// @file The Ackermann path customiser (thesis chapter 4): turns holonomic waypoints into
/// drivable, collision-free maneuvers by one of several methods.
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/common/plan_error.h"
#include "rover_turn_assist/maneuvers/footprint_checker.h"
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
enum class Method
{
  Turn,         ///< 3-segment turn on the spot (goal position = start position)
  Shift,        ///< shifting maneuver (goal heading = start heading)
  SixAtomic,    ///< shift then turn between consecutive waypoints
  SevenAtomic,  ///< turn - straight - turn between consecutive waypoints
  Smooth,       ///< Jiang et al. as the thesis describes it: direct, indirect, reversal transfers (jiang_smooth.h)
  Lattice,      ///< RS transfers along the waypoints, lattice search, shortcuts (`smooth` before issue 21)
  ReedsShepp,   ///< OMPL Reeds-Shepp, direct or between waypoints
  Auto          ///< cheapest (length + cusp penalty) collision-free result of the above but Smooth
};
/// Name used in messages, JSON and the CLI ("turn", "shift", "six_atomic", ...).
const char* toString(Method method);
/// @return false if the name is unknown.
bool parseMethod(const std::string& name, Method& method);

/// Outcome of plan(); the customiser adds its own service codes.
using common::PlanError;

/// A holonomic path (start ... goal) in the grid frame [m].
using Waypoints = std::vector<Point2>;

struct ManeuverMetrics
{
  double length_m = 0.0;
  int cusps = 0;
  double max_curvature_1pm = 0.0;
  double min_clearance_m = 0.0;
  double planning_time_s = 0.0;
  double duration_s = 0.0;  ///< estimate at limits.maneuver_speed_mps
};

struct ManeuverResult
{
  PlanError error = PlanError::NoPath;
  std::string message;           ///< why it failed, or which holonomic path / method was used
  Method method = Method::Auto;  ///< the method that produced the path (never Auto on success)
  Path path;
  Waypoints holonomic;  ///< the holonomic path the maneuver follows (empty for direct methods)
  ManeuverMetrics metrics;
};

struct ManeuverPlannerConfig
{
  CheckerConfig checker;
  int max_turn_pieces = 24;       ///< most repetitions of the turning maneuver tried, >= 1
  int max_subdivision_depth = 5;  ///< smooth, lattice: halvings of a blocked transfer, 0..8
};
/// @param[in] context  prefixed to the field's name, e.g. "parameter ~" in the customiser node
/// @throw ConfigError naming the bad field and its value.
void validate(const ManeuverPlannerConfig& config, const std::string& context = "");

class ManeuverPlanner
{
public:
  /// @throw ConfigError if the configuration is invalid.
  ManeuverPlanner(const VehicleModel& vehicle, const ManeuverPlannerConfig& config);
  ~ManeuverPlanner();
  ManeuverPlanner(ManeuverPlanner&&) noexcept;
  ManeuverPlanner(const ManeuverPlanner&) = delete;
  ManeuverPlanner& operator=(const ManeuverPlanner&) = delete;
  /// @throw DataError if the grid is inconsistent.
  void setMap(const common::OccupancyGrid& grid);
  bool hasMap() const;
  /// The checker of the current map. Precondition: hasMap().
  const FootprintChecker& checker() const;
  const VehicleModel& vehicle() const { return vehicle_; }

  /// Plan from start to goal (grid frame). Methods that follow a holonomic path try the paths in
  /// order (shortest first) and take the first that yields a collision-free maneuver. Every path
  /// returned with PlanError::Ok ends at the goal, respects the curvature bound and is
  /// collision-free at every sample. Never throws on bad input: the error and message say why.
  ManeuverResult plan(Method method, const Pose2& start, const Pose2& goal,
                      const std::vector<Waypoints>& holonomic_paths) const;

private:
  struct Impl;
  VehicleModel vehicle_;
  ManeuverPlannerConfig config_;
  std::unique_ptr<Impl> impl_;
};

/// Where the equivalent holonomic robot of a pose stands: the footprint's centre, not base_link
/// (the rear axle), so that its disc covers the rover's body and not the ground behind it.
Point2 holonomicPoint(const VehicleModel& vehicle, const Pose2& pose);

/// A holonomic path planned between the holonomicPoint()s of start and goal, as waypoints for
/// the methods: its ends become the base_link positions of start and goal, the corners between
/// are kept. @throw DataError if the path has fewer than two points.
Waypoints toBaseLinkWaypoints(Waypoints centre_path, const Pose2& start, const Pose2& goal);
}  // namespace rover_turn_assist::maneuvers
