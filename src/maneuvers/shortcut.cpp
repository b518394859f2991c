#include "shortcut.h"

#include <algorithm>

#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Jiang's configurations are laid locally; afterwards a single Reeds-Shepp curve often joins two
// of them directly. Greedily replace a stretch between segment boundaries by that curve when it
// is collision-free and lowers length + cusp penalty.
Path shortcut(const PlanningContext& ctx, const Path& path)
{
  // Looking at most this many segments ahead bounds the work at O(n) Reeds-Shepp solutions.
  constexpr std::size_t WINDOW = 16;
  Path best = path;
  for (std::size_t i = 0; i + 1 < best.segments.size(); ++i)
  {
    const auto& segs = best.segments;
    for (std::size_t j = std::min(segs.size(), i + 1 + WINDOW); j > i + 1; --j)
    {
      const Pose2 to = j == segs.size() ? best.endPose() : segs[j].start;
      const Path rs = reedsSheppPath(ctx.vehicle, segs[i].start, to, ctx.vehicle.min_radius_m);
      if (rs.empty())
        continue;
      const auto [old_cost, new_cost] = replacementCosts(ctx, best, i, j, rs);
      if (new_cost >= old_cost - 1e-9 || !ctx.checker.pathFree(rs))
        continue;
      best = splice(ctx, best, i, j, rs);
      break;
    }
  }
  return best;
}
}  // namespace

Path shortcutAll(const PlanningContext& ctx, Path path)
{
  // A shortcut leaves new segment boundaries that may be joined again: repeat while it pays.
  for (Path next = shortcut(ctx, path); ctx.cost(next) < ctx.cost(path) - 1e-9; next = shortcut(ctx, path))
    path = next;
  return path;
}

std::pair<double, double> replacementCosts(const PlanningContext& ctx, const Path& path, std::size_t i, std::size_t j,
                                           const Path& mid)
{
  const double penalty = ctx.vehicle.limits.cusp_penalty_m;
  const auto& segs = path.segments;
  auto joins = [&](int first_dir, int last_dir) {
    return (i > 0 && segs[i - 1].direction != first_dir) + (j < segs.size() && segs[j].direction != last_dir);
  };
  double old_cost = penalty * joins(segs[i].direction, segs[j - 1].direction);
  for (std::size_t k = i; k < j; ++k)
    old_cost += segs[k].length_m + (k > i && segs[k].direction != segs[k - 1].direction ? penalty : 0.0);
  const double new_cost =
      mid.lengthM() + penalty * (mid.cusps() + joins(mid.segments.front().direction, mid.segments.back().direction));
  return {old_cost, new_cost};
}

Path splice(const PlanningContext& ctx, const Path& path, std::size_t i, std::size_t j, const Path& mid)
{
  const auto& segs = path.segments;
  PathBuilder b(path.startPose(), ctx.vehicle.wheelbase_m);
  for (std::size_t k = 0; k < i; ++k)
    b.drive(segs[k].curvature_1pm, segs[k].direction * segs[k].length_m);
  b.append(mid);
  for (std::size_t k = j; k < segs.size(); ++k)
    b.drive(segs[k].curvature_1pm, segs[k].direction * segs[k].length_m);
  return b.path();
}
}  // namespace rover_turn_assist::maneuvers
