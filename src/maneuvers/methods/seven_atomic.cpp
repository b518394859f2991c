// seven_atomic: thesis 4.2.3, the 7-atomic maneuver (turn - straight - turn) along a holonomic path.
#include "methods.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Per leg: turn on the spot to face the next turn point, drive straight to it. Turn points are
// the waypoints or, where a turn does not fit there, roomier points near them (turnPoints); the
// start and the goal may move along their heading for the same reason.
Attempt sevenAtomic(const PlanningContext& ctx, const Pose2& start, const Pose2& goal, const Waypoints& wp,
                    double bound)
{
  Attempt a;
  const auto pts = legPoints(start, goal, wp);
  // The leg from `from` to a turn point of pts[i]; the last one is the whole 7-atomic maneuver to
  // the goal heading at a turn point on the goal's line, then a straight to the goal.
  auto legTo = [&](const Pose2& from, std::size_t i) -> std::optional<Path> {
    const bool last = i + 1 == pts.size();
    for (const Point2& next : ctx.turnPoints(pts[i], last ? std::optional<double>(goal.yaw_rad) : std::nullopt))
    {
      if (!last)
      {
        if (auto leg = turnAndDrive(ctx, from, next))
          return leg;
        continue;
      }
      const auto maneuver = sevenAtomicManeuver(ctx, from, {next.x_m, next.y_m, goal.yaw_rad});
      if (!maneuver)
        continue;
      Path tail =
          straightTo(ctx.vehicle, maneuver->empty() ? from : maneuver->endPose(), goal.yaw_rad, {goal.x_m, goal.y_m});
      if (ctx.checker.pathFree(tail))
        return PathBuilder(from, ctx.vehicle.wheelbase_m).append(*maneuver).append(tail).path();
    }
    return std::nullopt;
  };
  PathBuilder b(start, ctx.vehicle.wheelbase_m);
  // The first turn point may lie on the start's line; each later leg greedily takes the first
  // turn point that works.
  bool started = false;
  for (const Point2& first : ctx.turnPoints({start.x_m, start.y_m}, start.yaw_rad))
  {
    Path lead = straightTo(ctx.vehicle, start, start.yaw_rad, first);
    if (!ctx.checker.pathFree(lead))
      continue;
    const auto leg = legTo(lead.empty() ? start : lead.endPose(), 1);
    if (leg)
    {
      b.append(lead).append(*leg);
      started = true;
      break;
    }
  }
  if (!started)
  {
    a.reason = "seven_atomic: no free turn + straight towards waypoint 1";
    return a;
  }
  return chainLegs(ctx, b, 2, pts.size(), bound, "seven_atomic", "no free turn + straight towards waypoint", legTo);
}
}  // namespace

Attempt planSevenAtomic(const PlanningContext& ctx, const MethodRequest& request)
{
  return overPaths("seven_atomic", request.paths,
                   [&](const Waypoints& w) { return sevenAtomic(ctx, request.start, request.goal, w, request.bound); });
}
}  // namespace rover_turn_assist::maneuvers
