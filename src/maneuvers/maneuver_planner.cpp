#include "rover_turn_assist/maneuvers/maneuver_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "methods/methods.h"
#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
bool finitePose(const Pose2& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad); }
}  // namespace

void validate(const ManeuverPlannerConfig& config, const std::string& context)
{
  const auto require = [&](int value, int lo, int hi, const char* name) {
    if (value < lo || value > hi)
      throw ConfigError(context + name + " = " + std::to_string(value) + " must be in " + std::to_string(lo) + ".." +
                        std::to_string(hi));
  };
  require(config.checker.lethal_threshold, 1, 100, "lethal_threshold");
  require(config.max_turn_pieces, 1, 64, "max_turn_pieces");
  require(config.max_subdivision_depth, 0, 8, "max_subdivision_depth");
}

// The methods live in methods/ (one file each, listed in methods/registry.cpp).
struct ManeuverPlanner::Impl
{
  // Copies, so the planner can be moved without leaving dangling references.
  const VehicleModel vehicle;
  const ManeuverPlannerConfig config;
  std::optional<FootprintChecker> checker;

  Impl(const VehicleModel& v, const ManeuverPlannerConfig& c) : vehicle(v), config(c) {}
};

ManeuverPlanner::ManeuverPlanner(const VehicleModel& vehicle, const ManeuverPlannerConfig& config)
  : vehicle_(vehicle),
    config_(config)
{
  validate(config_);
  validate(vehicle_.limits);
  if (!(vehicle_.min_radius_m > 0.0 && vehicle_.wheelbase_m > 0.0))
    throw ConfigError("vehicle model: wheelbase and minimum radius must be > 0");
  impl_ = std::make_unique<Impl>(vehicle_, config_);
}

ManeuverPlanner::~ManeuverPlanner() = default;
ManeuverPlanner::ManeuverPlanner(ManeuverPlanner&&) noexcept = default;

void ManeuverPlanner::setMap(const common::OccupancyGrid& grid)
{
  impl_->checker.emplace(grid, vehicle_, config_.checker);
}

bool ManeuverPlanner::hasMap() const { return impl_->checker.has_value(); }

const FootprintChecker& ManeuverPlanner::checker() const { return *impl_->checker; }

ManeuverResult ManeuverPlanner::plan(Method method, const Pose2& start, const Pose2& goal,
                                     const std::vector<Waypoints>& holonomic_paths) const
{
  const auto t0 = std::chrono::steady_clock::now();
  ManeuverResult r;
  r.method = method;
  auto fail = [&](PlanError e, const std::string& msg) {
    r.error = e;
    r.message = msg;
    r.metrics.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!hasMap())
    return fail(PlanError::NoMap, "no occupancy grid received yet");
  const auto& grid = impl_->checker->grid();
  auto inside = [&](const Pose2& p) {
    int cx, cy;
    grid.worldToCell(p.x_m, p.y_m, cx, cy);
    return grid.inside(cx, cy);
  };
  if (!finitePose(start))
    return fail(PlanError::StartInvalid, "start pose is not finite");
  if (!finitePose(goal))
    return fail(PlanError::GoalInvalid, "goal pose is not finite");
  if (!inside(start))
    return fail(PlanError::StartInvalid, "start is outside the map");
  if (!inside(goal))
    return fail(PlanError::GoalInvalid, "goal is outside the map");
  if (impl_->checker->collides(start))
    return fail(PlanError::StartInObstacle, "the rover's footprint at the start touches an obstacle");
  if (impl_->checker->collides(goal))
  {
    // Unseen ground is a reason to sweep, an obstacle a reason to pick another goal.
    const FootprintContact c = impl_->checker->contact(goal);
    if (c.unknown && !c.lethal && !c.outside)
      return fail(PlanError::GoalUnknown, "the rover's footprint at the goal is on ground not seen yet");
    return fail(PlanError::GoalInObstacle, "the rover's footprint at the goal touches an obstacle");
  }

  const PlanningContext ctx{{impl_->vehicle, *impl_->checker, impl_->config.max_turn_pieces}, impl_->config};
  const Attempt a =
      runMethod(ctx, method, {start, goal, holonomic_paths, std::numeric_limits<double>::infinity(), false});
  if (!a.path)
    return fail(PlanError::NoPath, a.reason);
  r.method = a.method;
  r.path = *a.path;
  r.holonomic = a.holonomic;
  r.message = std::string(toString(a.method)) + (a.detail.empty() ? "" : ": " + a.detail);

  r.error = PlanError::Ok;
  r.metrics.length_m = r.path.lengthM();
  r.metrics.cusps = r.path.cusps();
  r.metrics.max_curvature_1pm = r.path.maxAbsCurvature1pm();
  r.metrics.duration_s = r.metrics.length_m / vehicle_.limits.maneuver_speed_mps;
  double clearance = impl_->checker->clearanceM(start);
  for (const auto& s : samplePath(r.path, impl_->checker->sampleStepM()))
    clearance = std::min(clearance, impl_->checker->clearanceM(s.pose));
  r.metrics.min_clearance_m = clearance;
  r.metrics.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Point2 holonomicPoint(const VehicleModel& vehicle, const Pose2& pose)
{
  const double ahead_m = 0.5 * (vehicle.footprint_min_x_m + vehicle.footprint_max_x_m);
  return {pose.x_m + ahead_m * std::cos(pose.yaw_rad), pose.y_m + ahead_m * std::sin(pose.yaw_rad)};
}

Waypoints toBaseLinkWaypoints(Waypoints centre_path, const Pose2& start, const Pose2& goal)
{
  if (centre_path.size() < 2)
    throw DataError("a holonomic path needs a start and a goal, got " + std::to_string(centre_path.size()) + " points");
  centre_path.front() = {start.x_m, start.y_m};
  centre_path.back() = {goal.x_m, goal.y_m};
  return centre_path;
}
}  // namespace rover_turn_assist::maneuvers
