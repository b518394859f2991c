// auto: every method of the registry marked for auto, then reeds_shepp's lattice search bounded by
// the best so far; the collision-free result with the lowest length + cusp penalty wins.
#include <cmath>
#include <limits>

#include "methods.h"

namespace rover_turn_assist::maneuvers
{
Attempt planAuto(const PlanningContext& ctx, const MethodRequest& request)
{
  double best_cost = std::numeric_limits<double>::infinity();
  Attempt best;
  std::string reasons;
  auto consider = [&](Attempt a) {
    if (!a.path)
    {
      reasons += (reasons.empty() ? "" : "; ") + a.reason;
      return;
    }
    const double cost = ctx.cost(*a.path);
    if (cost < best_cost)
    {
      best_cost = cost;
      best = std::move(a);
    }
  };
  for (const auto& m : methodRegistry())
    if (m.in_auto)
      consider(runMethod(ctx, m.method, {request.start, request.goal, request.paths, best_cost, true}));
  // reeds_shepp's lattice search last, bounded by the best cost so far (it stops there at once
  // where the direct curve was free).
  Attempt a = searchAround(ctx, request.start, request.goal, best_cost);
  a.method = Method::ReedsShepp;
  if (!a.path)
    a.reason = "reeds_shepp: " + a.reason;
  checkGuarantees(ctx, request, a);
  consider(std::move(a));
  if (!best.path)
    best.reason = reasons;
  return best;
}
}  // namespace rover_turn_assist::maneuvers
