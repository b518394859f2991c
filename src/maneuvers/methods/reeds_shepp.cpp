// reeds_shepp: the Reeds-Shepp curve start -> goal; where it is blocked, the lattice search with
// Reeds-Shepp shots and Reeds-Shepp curves through the holonomic waypoints, the cheaper.
#include <algorithm>
#include <cmath>
#include <limits>

#include "lattice_search.h"
#include "methods.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"
#include "shortcut.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Lattice search expansions where the direct curve is blocked, at 0.1 m per cell.
constexpr double SEARCH_EXPANSIONS_AT_10CM = 8000.0;
}  // namespace

// Where small obstacles block the direct curve, the lattice search with Reeds-Shepp shots from
// start to goal comes within a few percent of the direct curve's length. An expansion costs
// about the footprint's cell count, so the budget shrinks with the cells: 8000 expansions at
// 0.1 m, 80 at 1 cm. bound: the best cost so far; nothing costlier is searched for.
Attempt searchAround(const PlanningContext& ctx, const Pose2& start, const Pose2& goal, double bound)
{
  Attempt a;
  const int expansions =
      static_cast<int>(std::lround(SEARCH_EXPANSIONS_AT_10CM * std::min(1.0, ctx.cellAreaRelativeTo(0.1))));
  if (auto searched = latticeSearch(ctx, start, goal, expansions, bound))
  {
    a.path = shortcutAll(ctx, *searched);
    a.detail = "lattice search with Reeds-Shepp shots";
  }
  else
    a.reason = "the lattice search found no path" +
               std::string(std::isfinite(bound) ? " cheaper than the best so far" : "") + " in " +
               std::to_string(expansions) + " expansions";
  return a;
}

// The lattice search runs here only outside auto (auto runs it last, bounded by the other
// methods' best cost).
Attempt planReedsShepp(const PlanningContext& ctx, const MethodRequest& request)
{
  const Pose2 &start = request.start, &goal = request.goal;
  const auto& paths = request.paths;
  Attempt a;
  Path direct = reedsSheppPath(ctx.vehicle, start, goal, ctx.vehicle.min_radius_m);
  if (ctx.checker.pathFree(direct))
  {
    a.path = direct;
    a.detail = "direct";
    return a;
  }
  if (!request.for_auto)
    a = searchAround(ctx, start, goal, std::numeric_limits<double>::infinity());
  for (const auto& wp : paths)
  {
    const auto q = configurations(start, goal, legPoints(start, goal, wp));
    PathBuilder out(start, ctx.vehicle.wheelbase_m);
    bool ok = true;
    for (std::size_t i = 0; ok && i + 1 < q.size(); ++i)
    {
      Path p = reedsSheppPath(ctx.vehicle, out.pose(), q[i + 1], ctx.vehicle.min_radius_m);
      ok = ctx.checker.pathFree(p);
      out.append(p);
    }
    if (!ok)
      continue;
    if (!a.path || ctx.cost(out.path()) < ctx.cost(*a.path))
    {
      a.path = out.path();
      a.holonomic = wp;
      a.detail = "through the waypoints";
    }
    break;
  }
  // a.reason is the search's, if it ran and failed.
  if (!a.path)
    a.reason = "reeds_shepp: the direct curve collides, " + (a.reason.empty() ? std::string() : a.reason + ", ") +
               (paths.empty() ? "there is no holonomic path" : "every waypoint chain collides");
  return a;
}
}  // namespace rover_turn_assist::maneuvers
