#include "cusp_repair.h"

#include <algorithm>

#include "lattice_search.h"
#include "shortcut.h"

namespace rover_turn_assist::maneuvers
{
// The number of cusps searched again is bounded by what the searches cost: a path with more is
// a multi-point turn in a tight space, where such a swing does not exist.
Path repairCusps(const PlanningContext& ctx, const Path& path)
{
  constexpr double REACH_M = 2.0;  // path searched again on each side of a cusp
  constexpr int EXPANSIONS = 1000;
  // A search costs about the footprint's cell count: ~0.1 s at 1 cm (3 cusps), ~1 ms at 0.1 m
  // (10 cusps).
  const int max_cusps = static_cast<int>(std::clamp(3.0 * ctx.cellAreaRelativeTo(0.01), 3.0, 10.0));
  if (path.cusps() > max_cusps)
    return path;
  Path best = path;
  for (std::size_t c = 1; c < best.segments.size(); ++c)
  {
    const auto& segs = best.segments;
    if (segs[c].direction == segs[c - 1].direction)
      continue;
    std::size_t i = c, j = c;
    for (double back = 0.0; i > 0 && back < REACH_M;)
      back += segs[--i].length_m;
    for (double ahead = 0.0; j < segs.size() && ahead < REACH_M;)
      ahead += segs[j++].length_m;
    const Pose2 to = j == segs.size() ? best.endPose() : segs[j].start;
    const auto local = latticeSearch(ctx, segs[i].start, to, EXPANSIONS);
    if (!local || local->segments.empty())
      continue;
    const auto [old_cost, new_cost] = replacementCosts(ctx, best, i, j, *local);
    if (new_cost >= old_cost - 1e-9)
      continue;
    best = splice(ctx, best, i, j, *local);
    c = i;  // the stretch changed: look again from its start
  }
  return best;
}
}  // namespace rover_turn_assist::maneuvers
