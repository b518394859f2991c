// shift: thesis 4.2.2, the shifting maneuver (the goal heading equal to the start heading).
#include <cmath>

#include "methods.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// The invariant tolerances (1 cm, 0.5 deg) are looser than this.
constexpr double SHIFT_HEADING_TOL_RAD = 1e-3;
}  // namespace

Attempt planShift(const PlanningContext& ctx, const MethodRequest& request)
{
  const Pose2 &start = request.start, &goal = request.goal;
  Attempt a;
  if (std::abs(wrapAngle(goal.yaw_rad - start.yaw_rad)) > SHIFT_HEADING_TOL_RAD)
  {
    a.reason = "shift keeps the heading: the goal heading must equal the start heading";
    return a;
  }
  a.path = shiftTo(ctx, start, {goal.x_m, goal.y_m});
  if (a.path)
    a.path = PathBuilder(start, ctx.vehicle.wheelbase_m).append(*a.path).path();
  else
    a.reason = "shift: every variant collides";
  return a;
}
}  // namespace rover_turn_assist::maneuvers
