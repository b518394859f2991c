// six_atomic: thesis 4.2.3, the 6-atomic maneuver (shift - turn) along a holonomic path.
#include "methods.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Per leg: shift to the next turn point (heading unchanged), turn there to face the next leg.
// Turn points as in seven_atomic; away from the start the rover first drives along its heading
// and turns to face waypoint 1 where the start has no room for the shift.
Attempt sixAtomic(const PlanningContext& ctx, const Pose2& start, const Pose2& goal, const Waypoints& wp, double bound)
{
  Attempt a;
  const auto pts = legPoints(start, goal, wp);
  // Shift from `from` to a turn point of pts[i] and turn there to face the next leg; the last leg
  // is the whole 6-atomic maneuver to the goal heading at a turn point on the goal's line, then a
  // straight to the goal.
  auto legTo = [&](const Pose2& from, std::size_t i) -> std::optional<Path> {
    const bool last = i + 1 == pts.size();
    for (const Point2& next : ctx.turnPoints(pts[i], last ? std::optional<double>(goal.yaw_rad) : std::nullopt))
    {
      if (last)
      {
        const auto maneuver = sixAtomicManeuver(ctx, from, {next.x_m, next.y_m, goal.yaw_rad});
        if (!maneuver)
          continue;
        PathBuilder b(from, ctx.vehicle.wheelbase_m);
        b.append(*maneuver);
        Path tail = straightTo(ctx.vehicle, b.pose(), goal.yaw_rad, {goal.x_m, goal.y_m});
        if (ctx.checker.pathFree(tail))
          return b.append(tail).path();
        continue;
      }
      const auto sh = shiftTo(ctx, from, next);
      if (!sh)
        continue;
      PathBuilder b(from, ctx.vehicle.wheelbase_m);
      b.append(*sh);
      if (const auto rot = turnToFace(ctx, b.pose(), pts[i + 1]))
        return b.append(*rot).path();
    }
    return std::nullopt;
  };
  PathBuilder b(start, ctx.vehicle.wheelbase_m);
  bool started = false;
  for (const Point2& first : ctx.turnPoints({start.x_m, start.y_m}, start.yaw_rad))
  {
    PathBuilder lead(start, ctx.vehicle.wheelbase_m);
    lead.append(straightTo(ctx.vehicle, start, start.yaw_rad, first));
    if (!ctx.checker.pathFree(lead.path()))
      continue;
    if (!lead.path().empty())
    {
      const auto rot = turnToFace(ctx, lead.pose(), pts[1]);
      if (!rot)
        continue;
      lead.append(*rot);
    }
    if (const auto leg = legTo(lead.pose(), 1))
    {
      b.append(lead.path()).append(*leg);
      started = true;
      break;
    }
  }
  if (!started)
  {
    a.reason = "six_atomic: no free shift + turn at waypoint 1";
    return a;
  }
  return chainLegs(ctx, b, 2, pts.size(), bound, "six_atomic", "no free shift + turn at waypoint", legTo);
}
}  // namespace

Attempt planSixAtomic(const PlanningContext& ctx, const MethodRequest& request)
{
  return overPaths("six_atomic", request.paths,
                   [&](const Waypoints& w) { return sixAtomic(ctx, request.start, request.goal, w, request.bound); });
}
}  // namespace rover_turn_assist::maneuvers
