#include "rover_turn_assist/maneuvers/pose_space_bound.h"

#include <bitset>
#include <cmath>
#include <limits>
#include <set>

#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
constexpr int BINS = 360;               // 1 deg heading bins
constexpr double PROBE_STEP_M = 0.01;   // position probes, at most this wide
constexpr double WINDOW_HALF_M = 1.0;   // windows are 2 x 2 m ...
constexpr double NODE_SPACING_M = 1.0;  // ... centred on a 1 m lattice, so each point lies 0.5 m inside one
constexpr int MAX_ROUNDS = 16;
using Bins = std::bitset<BINS>;

// One heading bin either way, round the circle.
Bins dilated(const Bins& b)
{
  Bins out = b | (b << 1) | (b >> 1);
  out[0] = out[0] || b[BINS - 1];
  out[BINS - 1] = out[BINS - 1] || b[0];
  return out;
}

int binOf(double yaw_rad)
{
  const double turns = yaw_rad / (2.0 * M_PI);
  const int k = static_cast<int>(std::floor((turns - std::floor(turns)) * BINS));
  return std::clamp(k, 0, BINS - 1);
}
}  // namespace

PoseSpaceBound::PoseSpaceBound(const FootprintChecker& checker, const VehicleModel& vehicle)
  : checker_(checker),
    vehicle_(vehicle),
    ref_(referencePoint(vehicle)),
    headings_(referenceBlockedMask(checker, vehicle, BoundMask::Headings)),
    sub_(probesPerCell(checker.grid().resolution_m, PROBE_STEP_M)),
    probe_m_(checker.grid().resolution_m / sub_)
{
  // A pose within a probe's square and bin moves the footprint by at most half the square's
  // diagonal plus half the bin times the reach: shrunk by that, the footprint at the probe's
  // centre lies inside the pose's, so where the shrunk one collides the pose does.
  probe_ = shrunkFootprintChecker(checker.grid(), vehicle, probe_m_ * M_SQRT1_2 + ref_.reach_m * M_PI / BINS + 1e-4);
  block_ =
      shrunkFootprintChecker(checker.grid(), vehicle, probe_m_ * M_SQRT2 + ref_.reach_m * 2.0 * M_PI / BINS + 1e-4);
}

std::vector<std::pair<int, int>> PoseSpaceBound::unreachedCells(const Window& w, const Pose2& start,
                                                                const Pose2& goal) const
{
  const auto& g = checker_.grid();
  const int sub = sub_;
  const double probe = probe_m_;
  const int nx = (w.cx1 - w.cx0) * sub, ny = (w.cy1 - w.cy0) * sub;
  const double x0 = g.origin_x_m + w.cx0 * g.resolution_m, y0 = g.origin_y_m + w.cy0 * g.resolution_m;
  auto at = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  const double clear_m = ref_.clearAtAnyHeadingM(g.resolution_m);

  // Which heading bins may hold a free pose, per probe position: none in a closed cell, all in a
  // cell clear of every obstacle; probes in the cells between ("tight") are tested in blocks of
  // 2 x 2 positions and two bins first: most headings put the footprint deep into a wall, and one
  // test rules the eight out.
  std::vector<Bins> free(static_cast<std::size_t>(nx) * ny);
  auto tight = [&](int i, int j) {
    const int cx = w.cx0 + i / sub, cy = w.cy0 + j / sub;
    return !headings_.blockedCell(cx, cy) && checker_.cellDistanceM(cx, cy) < clear_m;
  };
  auto fits = [&](const FootprintChecker& shrunk, double x_m, double y_m, double yaw) {
    return !shrunk.collides(ref_.baseLinkAt(x_m, y_m, yaw));
  };
  const double bin = 2.0 * M_PI / BINS;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (!headings_.blockedCell(w.cx0 + i / sub, w.cy0 + j / sub) && !tight(i, j))
        free[at(i, j)].set();
  for (int bj = 0; bj < ny; bj += 2)
    for (int bi = 0; bi < nx; bi += 2)
    {
      const int i1 = std::min(bi + 2, nx), j1 = std::min(bj + 2, ny);
      bool any = false;
      for (int j = bj; j < j1; ++j)
        for (int i = bi; i < i1; ++i)
          any = any || tight(i, j);
      if (!any)
        continue;
      const double bx = x0 + (bi + 1) * probe, by = y0 + (bj + 1) * probe;
      Bins maybe;
      for (int k = 0; k < BINS; k += 2)
        if (fits(*block_, bx, by, (k + 1) * bin))
          maybe[k] = maybe[k + 1] = true;
      for (int j = bj; j < j1; ++j)
        for (int i = bi; i < i1; ++i)
          if (tight(i, j))
            for (int k = 0; k < BINS; ++k)
              if (maybe[k])
                free[at(i, j)][k] = fits(*probe_, x0 + (i + 0.5) * probe, y0 + (j + 0.5) * probe, (k + 0.5) * bin);
    }

  // Flood fill from the rim: a path's pose with its reference point in the window got there
  // from the rim (or from start or goal inside), through probes whose indices differ by at most
  // one in x, y and heading, each holding a free pose.
  std::vector<Bins> reached(free.size());
  std::vector<std::size_t> stack;
  auto seed = [&](std::size_t p, const Bins& bits) {
    const Bins add = bits & free[p] & ~reached[p];
    if (add.any())
    {
      reached[p] |= add;
      stack.push_back(p);
    }
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1)
        seed(at(i, j), free[at(i, j)]);
  for (const Pose2* p : {&start, &goal})
  {
    const Point2 r = ref_.of(*p);
    const int i = static_cast<int>(std::floor((r.x_m - x0) / probe));
    const int j = static_cast<int>(std::floor((r.y_m - y0) / probe));
    if (i >= 0 && j >= 0 && i < nx && j < ny)
    {
      Bins b;
      b.set(static_cast<std::size_t>(binOf(p->yaw_rad)));
      seed(at(i, j), b);
    }
  }
  while (!stack.empty())
  {
    const std::size_t p = stack.back();
    stack.pop_back();
    // Turning on the spot between bins is a move too: fill each free run the reached bits touch.
    Bins r = reached[p];
    for (Bins next = dilated(r) & free[p]; next != r; next = dilated(r) & free[p])
      r = next;
    reached[p] = r;
    const Bins spread = dilated(r);
    const int i = static_cast<int>(p % nx), j = static_cast<int>(p / nx);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if ((di || dj) && i + di >= 0 && j + dj >= 0 && i + di < nx && j + dj < ny)
          seed(at(i + di, j + dj), spread);
  }

  std::vector<std::pair<int, int>> out;
  for (int cy = w.cy0; cy < w.cy1; ++cy)
    for (int cx = w.cx0; cx < w.cx1; ++cx)
    {
      bool any = false;
      for (int j = (cy - w.cy0) * sub; j < (cy - w.cy0 + 1) * sub && !any; ++j)
        for (int i = (cx - w.cx0) * sub; i < (cx - w.cx0 + 1) * sub && !any; ++i)
          any = reached[at(i, j)].any();
      if (!any && !headings_.blockedCell(cx, cy))
        out.push_back({cx, cy});
    }
  return out;
}

LengthLowerBound PoseSpaceBound::bound(const Pose2& start, const Pose2& goal)
{
  const auto& g = checker_.grid();
  BlockedMask mask = headings_;
  const Point2 s = ref_.of(start), e = ref_.of(goal);
  const double sx = s.x_m, sy = s.y_m, gx = e.x_m, gy = e.y_m;
  std::set<std::pair<int, int>> applied;  // this query's windows
  // Without a shrunk footprint left (a tiny rover on a coarse grid) it is the heading mask's bound.
  FreeSpacePath fp = shortestFreeSpacePath(mask, sx, sy, gx, gy);
  for (int round = 0; round < MAX_ROUNDS && fp.found && probe_ && block_; ++round)
  {
    bool closed_any = false;
    for (const auto& v : fp.points)
    {
      const std::pair<int, int> node{static_cast<int>(std::lround(v.x_m / NODE_SPACING_M)),
                                     static_cast<int>(std::lround(v.y_m / NODE_SPACING_M))};
      if (!applied.insert(node).second)
        continue;
      const double ncx = node.first * NODE_SPACING_M, ncy = node.second * NODE_SPACING_M;
      Window w{};
      g.worldToCell(ncx - WINDOW_HALF_M, ncy - WINDOW_HALF_M, w.cx0, w.cy0);
      g.worldToCell(ncx + WINDOW_HALF_M, ncy + WINDOW_HALF_M, w.cx1, w.cy1);
      w.cx0 = std::clamp(w.cx0, 0, g.width), w.cy0 = std::clamp(w.cy0, 0, g.height);
      w.cx1 = std::clamp(w.cx1, 0, g.width), w.cy1 = std::clamp(w.cy1, 0, g.height);
      if (w.cx1 <= w.cx0 || w.cy1 <= w.cy0)
        continue;
      // A window holding start or goal is seeded from them too, so it is only good for this query.
      auto inside = [&](double x, double y) {
        int cx, cy;
        g.worldToCell(x, y, cx, cy);
        return cx >= w.cx0 && cx < w.cx1 && cy >= w.cy0 && cy < w.cy1;
      };
      const bool shared = !inside(sx, sy) && !inside(gx, gy);
      std::vector<std::pair<int, int>> cells;
      if (const auto kept = cache_.find(node); shared && kept != cache_.end())
        cells = kept->second;
      else
      {
        cells = unreachedCells(w, start, goal);
        ++windows_analysed_;
        if (shared)
          cache_[node] = cells;
      }
      for (const auto& [cx, cy] : cells)
      {
        auto& m = mask.blocked[static_cast<std::size_t>(cy) * mask.width + cx];
        closed_any = closed_any || !m;
        m = 1;
      }
    }
    if (!closed_any)
      break;
    fp = shortestFreeSpacePath(mask, sx, sy, gx, gy);
  }
  LengthLowerBound b;
  b.reeds_shepp_m = reedsSheppDistance(start, goal, vehicle_.min_radius_m);
  b.free_space_m = fp.found ? fp.length_m / ref_.stretch : std::numeric_limits<double>::infinity();
  b.length_m = std::max(b.reeds_shepp_m, b.free_space_m);
  return b;
}
}  // namespace rover_turn_assist::maneuvers
