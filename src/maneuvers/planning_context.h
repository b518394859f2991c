#pragma once
/// @file What every customiser method needs (private to the maneuvers library): the vehicle, the
/// configuration, the map's checker; what a method is asked and what it answers; the helpers
/// several methods share.
#include <optional>
#include <string>
#include <vector>

#include "rover_turn_assist/maneuvers/atomic_maneuvers.h"
#include "rover_turn_assist/maneuvers/footprint_checker.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"

namespace rover_turn_assist::maneuvers
{
/// The vehicle, the map's checker and the turn repetitions (the atomic maneuvers' ManeuverFit),
/// plus the rest of the planner's configuration. Built per plan() call; it refers to the
/// planner's copies.
struct PlanningContext : ManeuverFit
{
  const ManeuverPlannerConfig& config;

  /// What auto minimises: length + cusp penalty per cusp.
  double cost(const Path& p) const { return p.lengthM() + vehicle.limits.cusp_penalty_m * p.cusps(); }

  /// A lattice search expansion costs about the footprint's cell count, so search budgets scale
  /// with the cell area: (resolution / reference)^2.
  double cellAreaRelativeTo(double reference_resolution_m) const
  {
    const double r = checker.grid().resolution_m / reference_resolution_m;
    return r * r;
  }

  /// Where to turn on the spot instead of at p: p itself, then points within 1.5 m whose free disc
  /// lets the footprint swing round base_link, nearest first. A holonomic corner hugs an obstacle,
  /// so the turn usually fits only further into the crossing. With line_yaw the points lie on the
  /// line through p along that heading (the rover reaches them without turning).
  std::vector<Point2> turnPoints(const Point2& p, std::optional<double> line_yaw) const;
};

/// What a method is asked.
struct MethodRequest
{
  const Pose2& start;
  const Pose2& goal;
  const std::vector<Waypoints>& paths;  ///< holonomic paths, shortest first
  /// The cost of the best path found so far (auto): the atomic methods stop once their partial
  /// path costs as much, since length and cusps only grow.
  double bound;
  bool for_auto;  ///< auto runs this method among others (reeds_shepp then leaves its search to auto)
};

/// A method's answer: a candidate or the reason there is none.
struct Attempt
{
  std::optional<Path> path;
  std::string reason;
  Waypoints holonomic;           ///< the holonomic path followed (empty for direct methods)
  std::string detail;            ///< method-specific note for the result message
  Method method = Method::Auto;  ///< who made the path (set by runMethod; auto: the winner)
};

/// start, the interior waypoints, goal; coincident points merged (the goal may coincide with the
/// start: then the only leg has zero length).
std::vector<Point2> legPoints(const Pose2& start, const Pose2& goal, const Waypoints& wp);

/// Configurations along the path: start, waypoints heading along the bisector of their legs, goal.
std::vector<Pose2> configurations(const Pose2& start, const Pose2& goal, const std::vector<Point2>& pts);

/// The atomic methods' later legs: from `path`'s end, legTo(pose, i) for i = first .. last - 1 in
/// turn. Fails with "<name>: <no_leg> i" where a leg cannot be made, and once the path costs
/// `bound` (auto has something at least as cheap: length and cusps only grow).
template <typename LegTo>
Attempt chainLegs(const PlanningContext& ctx, PathBuilder path, std::size_t first, std::size_t last, double bound,
                  const std::string& name, const std::string& no_leg, LegTo legTo)
{
  Attempt a;
  for (std::size_t i = first; i < last; ++i)
  {
    if (ctx.cost(path.path()) >= bound)
    {
      a.reason = name + ": costlier than a path already found";
      return a;
    }
    const auto leg = legTo(path.pose(), i);
    if (!leg)
    {
      a.reason = name + ": " + no_leg + " " + std::to_string(i);
      return a;
    }
    path.append(*leg);
  }
  a.path = path.path();
  return a;
}

/// Try a waypoint method on each holonomic path, shortest first (Jiang's "next shortest path"); the
/// first that yields a path wins and its detail names the path.
template <typename F>
Attempt overPaths(const char* name, const std::vector<Waypoints>& paths, F method)
{
  Attempt a;
  if (paths.empty())
  {
    a.reason = std::string(name) + " needs a holonomic path and there is none";
    return a;
  }
  std::string reasons;
  for (std::size_t i = 0; i < paths.size(); ++i)
  {
    Attempt t = method(paths[i]);
    if (t.path)
    {
      t.holonomic = paths[i];
      t.detail = "holonomic path " + std::to_string(i + 1) + "/" + std::to_string(paths.size()) +
                 (t.detail.empty() ? "" : ", " + t.detail);
      return t;
    }
    reasons += (reasons.empty() ? "" : "; ") + t.reason;
  }
  a.reason = reasons;
  return a;
}
}  // namespace rover_turn_assist::maneuvers
