// turn: thesis 4.2.1, the turning maneuver on the spot (the goal at the start position).
#include <cmath>

#include "methods.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// The invariant tolerances (1 cm, 0.5 deg) are looser than this.
constexpr double TURN_POSITION_TOL_M = 1e-3;
}  // namespace

Attempt planTurn(const PlanningContext& ctx, const MethodRequest& request)
{
  const Pose2 &start = request.start, &goal = request.goal;
  Attempt a;
  if (std::hypot(goal.x_m - start.x_m, goal.y_m - start.y_m) > TURN_POSITION_TOL_M)
  {
    a.reason = "turn only changes the heading: the goal must be at the start position";
    return a;
  }
  a.path = rotateTo(ctx, start, goal.yaw_rad);
  if (!a.path)
    a.reason = "turn: no free space for up to " + std::to_string(ctx.config.max_turn_pieces) + " repetitions";
  return a;
}
}  // namespace rover_turn_assist::maneuvers
