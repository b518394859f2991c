// lattice (until issue 21 this was `smooth`): starts like Jiang, Seneviratne & Earles 1999
// (configurations along the holonomic path, Reeds-Shepp transfers sized by the local free space),
// then the lattice search, Reeds-Shepp shortcutting and cusp repair do most of the work.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cusp_repair.h"
#include "lattice_search.h"
#include "methods.h"
#include "rover_turn_assist/maneuvers/jiang_smooth.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"
#include "shortcut.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Most distance between consecutive configurations along a leg [m].
constexpr double CONFIG_SPACING_M = 1.0;

// D_min of the thesis across the path at (x, y), marched cell by cell. Each side stops at the
// swept width at full lock: beyond it D_min no longer changes the steering (radiusForFreeWidth
// gives rho).
double freeWidth(const PlanningContext& ctx, double x, double y, double nx, double ny)
{
  const double step = ctx.checker.grid().resolution_m;
  return freeWidthM(ctx.checker, x, y, nx, ny, sweptWidthM(ctx.vehicle, ctx.vehicle.max_steering_rad) + step, step);
}

double radiusForFreeWidth(const PlanningContext& ctx, double d_min)
{
  if (sweptWidthM(ctx.vehicle, ctx.vehicle.max_steering_rad) < d_min)
    return ctx.vehicle.min_radius_m;
  double lo = 1e-3, hi = ctx.vehicle.max_steering_rad;  // w_s grows with alpha
  for (int i = 0; i < 40; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (sweptWidthM(ctx.vehicle, mid) < d_min ? lo : hi) = mid;
  }
  return ctx.vehicle.wheelbase_m / std::tan(lo);
}

enum class Transfer
{
  Direct,
  Indirect,
  Reversal
};
Transfer classify(const Path& p)
{
  if (p.cusps() > 0)
    return Transfer::Reversal;
  int sign = 0;
  for (const auto& s : p.segments)
  {
    const int k = (s.curvature_1pm > 0) - (s.curvature_1pm < 0);
    if (k != 0 && sign != 0 && k != sign)
      return Transfer::Indirect;
    if (k != 0)
      sign = k;
  }
  return Transfer::Direct;
}

// Reeds-Shepp transfer at the given radius, then at the minimum radius; a blocked transfer is
// split at an intermediate configuration (mean position and heading) up to `depth` times.
bool transfer(const PlanningContext& ctx, const Pose2& qa, const Pose2& qb, double radius, int depth, PathBuilder& out,
              int counts[3])
{
  for (double r : {radius, ctx.vehicle.min_radius_m})
  {
    Path p = reedsSheppPath(ctx.vehicle, qa, qb, r);
    if (ctx.checker.pathFree(p))
    {
      ++counts[static_cast<int>(classify(p))];
      out.append(p);
      return true;
    }
    if (r == ctx.vehicle.min_radius_m)
      break;
  }
  if (depth == 0)
    return false;
  // Split at the midpoint; its heading is the mean of the two, or along / against the chord
  // (the first fits turns in open space, the others narrow streets).
  const double mx = 0.5 * (qa.x_m + qb.x_m), my = 0.5 * (qa.y_m + qb.y_m);
  std::vector<double> headings{wrapAngle(qa.yaw_rad + 0.5 * wrapAngle(qb.yaw_rad - qa.yaw_rad))};
  if (std::hypot(qb.x_m - qa.x_m, qb.y_m - qa.y_m) > SAME_POINT_M)
  {
    const double chord = std::atan2(qb.y_m - qa.y_m, qb.x_m - qa.x_m);
    for (double h : {chord, wrapAngle(chord + M_PI)})
      if (std::abs(wrapAngle(h - headings.front())) > 1e-6)
        headings.push_back(h);
  }
  for (double h : headings)
  {
    const Pose2 qm{mx, my, h};
    if (ctx.checker.collides(qm))
      continue;
    // Reassembling the halves from out's pose keeps the path exactly continuous.
    PathBuilder trial = out;
    int trial_counts[3] = {counts[0], counts[1], counts[2]};
    if (transfer(ctx, qa, qm, radius, depth - 1, trial, trial_counts) &&
        transfer(ctx, trial.pose(), qb, radius, depth - 1, trial, trial_counts))
    {
      out = trial;
      std::copy(trial_counts, trial_counts + 3, counts);
      return true;
    }
  }
  return false;
}

Attempt lattice(const PlanningContext& ctx, const Pose2& start, const Pose2& goal, const Waypoints& wp)
{
  Attempt a;
  const auto pts = legPoints(start, goal, wp);
  const double res = ctx.checker.grid().resolution_m;
  const double b2 = 2.0 * ctx.vehicle.footprint_half_width_m;
  // Local free-space evaluation: D_min, the free width across the path, at every cell along it.
  std::vector<double> d_min(pts.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
  {
    const double dx = pts[i + 1].x_m - pts[i].x_m, dy = pts[i + 1].y_m - pts[i].y_m;
    const double len = std::hypot(dx, dy);
    if (len <= SAME_POINT_M)
      continue;
    const int n = std::max(1, static_cast<int>(std::ceil(len / res)));
    for (int j = 0; j <= n; ++j)
    {
      const double t = static_cast<double>(j) / n;
      const double x = pts[i].x_m + t * dx, y = pts[i].y_m + t * dy;
      const double d = freeWidth(ctx, x, y, -dy / len, dx / len);
      // The start and goal footprints were checked exactly; the test matters between them.
      if (d - b2 <= 0.0 && !((i == 0 && j == 0) || (i + 2 == pts.size() && j == n)))
      {
        std::ostringstream m;
        m << "lattice: local free space " << d << " m < rover width " << b2 << " m at (" << x << ", " << y << ")";
        a.reason = m.str();
        return a;
      }
      d_min[i] = std::min(d_min[i], d);
      d_min[i + 1] = std::min(d_min[i + 1], d);
    }
  }
  auto q = configurations(start, goal, pts);
  // Lay configurations along the legs too (heading along the leg), at most CONFIG_SPACING_M apart,
  // so each transfer is local.
  std::vector<Pose2> dense{q.front()};
  std::vector<double> dense_dmin{d_min.front()};
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
  {
    const double dx = q[i + 1].x_m - q[i].x_m, dy = q[i + 1].y_m - q[i].y_m;
    const int n = static_cast<int>(std::ceil(std::hypot(dx, dy) / CONFIG_SPACING_M));
    const double along = std::atan2(dy, dx);
    for (int j = 1; j < n; ++j)
    {
      dense.push_back({q[i].x_m + dx * j / n, q[i].y_m + dy * j / n, along});
      dense_dmin.push_back(std::min(d_min[i], d_min[i + 1]));
    }
    dense.push_back(q[i + 1]);
    dense_dmin.push_back(d_min[i + 1]);
  }
  // A configuration must be free: try the headings of its incoming and outgoing legs before
  // dropping it (start and goal were checked already).
  q.clear();
  d_min.clear();
  for (std::size_t i = 0; i < dense.size(); ++i)
  {
    Pose2 c = dense[i];
    if (i > 0 && i + 1 < dense.size() && ctx.checker.collides(c))
    {
      const double in = std::atan2(c.y_m - dense[i - 1].y_m, c.x_m - dense[i - 1].x_m);
      const double out = std::atan2(dense[i + 1].y_m - c.y_m, dense[i + 1].x_m - c.x_m);
      bool found = false;
      for (double h : {in, out})
        if (!found && !ctx.checker.collides({c.x_m, c.y_m, h}))
        {
          c.yaw_rad = h;
          found = true;
        }
      if (!found)
        continue;
    }
    q.push_back(c);
    d_min.push_back(dense_dmin[i]);
  }
  PathBuilder out(start, ctx.vehicle.wheelbase_m);
  int counts[3] = {0, 0, 0};
  // A blocked transfer may skip a few configurations and aim at a later one instead.
  constexpr std::size_t MAX_SKIP = 3;
  for (std::size_t i = 0; i + 1 < q.size();)
  {
    bool ok = false;
    for (std::size_t next = i + 1; !ok && next < q.size() && next <= i + 1 + MAX_SKIP; ++next)
    {
      const double radius = std::max(radiusForFreeWidth(ctx, d_min[i]), radiusForFreeWidth(ctx, d_min[next]));
      if (transfer(ctx, out.pose(), q[next], radius, ctx.config.max_subdivision_depth, out, counts))
      {
        ok = true;
        i = next;
      }
    }
    for (std::size_t next = i + 1; !ok && next < q.size() && next <= i + 1 + MAX_SKIP; ++next)
    {
      const auto p = latticeSearch(ctx, out.pose(), q[next]);
      if (p)
      {
        ++counts[static_cast<int>(classify(*p))];
        out.append(*p);
        ok = true;
        i = next;
      }
    }
    if (!ok)
    {
      a.reason = "lattice: no collision-free transfer from configuration " + std::to_string(i);
      return a;
    }
  }
  Path best = shortcutAll(ctx, out.path());
  const int cusps_before = best.cusps();
  const Path repaired = repairCusps(ctx, best);
  if (ctx.cost(repaired) < ctx.cost(best) - 1e-9)
    best = shortcutAll(ctx, repaired);
  a.path = best;
  a.detail = std::to_string(counts[0]) + " direct, " + std::to_string(counts[1]) + " indirect, " +
             std::to_string(counts[2]) + " reversal transfers before the shortcut, " +
             std::to_string(cusps_before - best.cusps()) + " cusps searched away";
  return a;
}
}  // namespace

Attempt planLattice(const PlanningContext& ctx, const MethodRequest& request)
{
  return overPaths("lattice", request.paths,
                   [&](const Waypoints& w) { return lattice(ctx, request.start, request.goal, w); });
}
}  // namespace rover_turn_assist::maneuvers
