#include "rover_turn_assist/maneuvers/lower_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
constexpr double INF = std::numeric_limits<double>::infinity();

// Quadrants around a grid point, as bits of a corner's mask.
enum : std::uint8_t
{
  SW = 1,
  SE = 2,
  NW = 4,
  NE = 8
};

// Coordinates below are in cells: cell (i, j) is the square [i, i+1] x [j, j+1].
struct Vertex
{
  double x, y;
  std::uint8_t blocked_quadrants;  // 0 for start and goal
};

bool strictlyInside(std::uint8_t quadrant, double dx, double dy)
{
  switch (quadrant)
  {
    case NE: return dx > 0 && dy > 0;
    case NW: return dx < 0 && dy > 0;
    case SW: return dx < 0 && dy < 0;
    default: return dx > 0 && dy < 0;
  }
}

// A shortest path bends only around a corner it touches tangentially: the line through the corner
// in direction (dx, dy) must not cut into a blocked quadrant on either side.
bool tangent(const Vertex& v, double dx, double dy)
{
  for (std::uint8_t q : {SW, SE, NW, NE})
    if ((v.blocked_quadrants & q) && (strictlyInside(q, dx, dy) || strictlyInside(q, -dx, -dy)))
      return false;
  return true;
}

// true if the segment enters no blocked cell's interior. A segment on a grid line only separates
// two cells, so it is blocked where both of them are.
bool segmentFree(const BlockedMask& m, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay;
  if (dx == 0.0 && dy == 0.0)
    return true;
  if (dx == 0.0 && ax == std::floor(ax))
  {
    const int i = static_cast<int>(ax);
    for (int j = static_cast<int>(std::floor(std::min(ay, by))); j < std::ceil(std::max(ay, by)); ++j)
      if (m.blockedCell(i - 1, j) && m.blockedCell(i, j))
        return false;
    return true;
  }
  if (dy == 0.0 && ay == std::floor(ay))
  {
    const int j = static_cast<int>(ay);
    for (int i = static_cast<int>(std::floor(std::min(ax, bx))); i < std::ceil(std::max(ax, bx)); ++i)
      if (m.blockedCell(i, j - 1) && m.blockedCell(i, j))
        return false;
    return true;
  }
  // Walk the grid-line crossings in order; the middle of each piece names the cell it runs through.
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  double kx = dx > 0 ? std::floor(ax) + 1 : std::ceil(ax) - 1;
  double ky = dy > 0 ? std::floor(ay) + 1 : std::ceil(ay) - 1;
  double tx = dx != 0.0 ? (kx - ax) / dx : INF;
  double ty = dy != 0.0 ? (ky - ay) / dy : INF;
  double t0 = 0.0;
  while (t0 < 1.0)
  {
    const double t1 = std::min({tx, ty, 1.0});
    if (t1 - t0 > 1e-12)
    {
      const double tm = 0.5 * (t0 + t1);
      if (m.blockedCell(static_cast<int>(std::floor(ax + tm * dx)), static_cast<int>(std::floor(ay + tm * dy))))
        return false;
    }
    t0 = t1;
    if (tx == t1)
    {
      kx += sx;
      tx = (kx - ax) / dx;
    }
    if (ty == t1)
    {
      ky += sy;
      ty = (ky - ay) / dy;
    }
  }
  return true;
}

// Convex corners of the blocked region: grid points with one blocked cell of four, or two
// diagonal ones (a pinch). Outside the mask is blocked, so the border adds none.
std::vector<Vertex> convexCorners(const BlockedMask& m)
{
  std::vector<Vertex> out;
  for (int j = 0; j <= m.height; ++j)
    for (int i = 0; i <= m.width; ++i)
    {
      const std::uint8_t mask = (m.blockedCell(i - 1, j - 1) ? SW : 0) | (m.blockedCell(i, j - 1) ? SE : 0) |
                                (m.blockedCell(i - 1, j) ? NW : 0) | (m.blockedCell(i, j) ? NE : 0);
      const bool one = mask == SW || mask == SE || mask == NW || mask == NE;
      const bool pinch = mask == (SW | NE) || mask == (SE | NW);
      if (one || pinch)
        out.push_back({static_cast<double>(i), static_cast<double>(j), mask});
    }
  return out;
}
}  // namespace

FreeSpacePath shortestFreeSpacePath(const BlockedMask& mask, double start_x_m, double start_y_m, double goal_x_m,
                                    double goal_y_m)
{
  if (mask.width <= 0 || mask.height <= 0 || !(mask.resolution_m > 0.0) || !std::isfinite(mask.resolution_m) ||
      mask.blocked.size() != static_cast<std::size_t>(mask.width) * mask.height)
    throw DataError("blocked mask is inconsistent (size, resolution or data length)");
  FreeSpacePath result;
  const double res = mask.resolution_m;
  const Vertex start{(start_x_m - mask.origin_x_m) / res, (start_y_m - mask.origin_y_m) / res, 0};
  const Vertex goal{(goal_x_m - mask.origin_x_m) / res, (goal_y_m - mask.origin_y_m) / res, 0};
  // A point on a cell's edge or corner is free if any cell it touches is.
  auto inBlockedCell = [&](const Vertex& v) {
    if (!(v.x >= 0.0 && v.y >= 0.0 && v.x <= mask.width && v.y <= mask.height))
      return true;  // also NaN
    const int i = static_cast<int>(std::floor(v.x)), j = static_cast<int>(std::floor(v.y));
    const int i0 = v.x == i ? i - 1 : i, j0 = v.y == j ? j - 1 : j;
    for (int cj = j0; cj <= j; ++cj)
      for (int ci = i0; ci <= i; ++ci)
        if (!mask.blockedCell(ci, cj))
          return false;
    return true;
  };
  if (inBlockedCell(start) || inBlockedCell(goal))
    return result;

  std::vector<Vertex> v{start, goal};
  const auto corners = convexCorners(mask);
  v.insert(v.end(), corners.begin(), corners.end());
  const std::size_t n = v.size();
  constexpr std::size_t GOAL = 1;
  std::vector<double> g(n, INF);
  std::vector<std::size_t> parent(n, 0);
  std::vector<std::uint8_t> closed(n, 0);
  auto h = [&](std::size_t i) { return std::hypot(goal.x - v[i].x, goal.y - v[i].y); };
  using Item = std::pair<double, std::size_t>;  // f, vertex
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  g[0] = 0.0;
  open.push({h(0), 0});
  while (!open.empty())
  {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u])
      continue;
    closed[u] = 1;
    if (u == GOAL)
      break;
    for (std::size_t w = 1; w < n; ++w)
    {
      if (closed[w])
        continue;
      const double dx = v[w].x - v[u].x, dy = v[w].y - v[u].y;
      const double gw = g[u] + std::hypot(dx, dy);
      // A* with a consistent heuristic: nothing at or above the goal's cost so far can improve it.
      if (gw >= g[w] || gw + h(w) >= g[GOAL])
        continue;
      if (!tangent(v[u], dx, dy) || !tangent(v[w], dx, dy) || !segmentFree(mask, v[u].x, v[u].y, v[w].x, v[w].y))
        continue;
      g[w] = gw;
      parent[w] = u;
      open.push({gw + h(w), w});
    }
  }
  if (!closed[GOAL])
    return result;
  result.found = true;
  result.length_m = g[GOAL] * res;
  for (std::size_t i = GOAL;; i = parent[i])
  {
    result.points.push_back({mask.origin_x_m + v[i].x * res, mask.origin_y_m + v[i].y * res});
    if (i == 0)
      break;
  }
  std::reverse(result.points.begin(), result.points.end());
  return result;
}

ReferencePoint referencePoint(const VehicleModel& v)
{
  const double min_x = v.footprint_min_x_m, max_x = v.footprint_max_x_m;
  const double r = std::min(v.footprint_half_width_m, 0.5 * (max_x - min_x));
  const double d = std::clamp(0.0, min_x + r, max_x - r);
  const double reach =
      std::max(std::hypot(max_x - d, v.footprint_half_width_m), std::hypot(min_x - d, v.footprint_half_width_m));
  return {r, d, std::sqrt(1.0 + (d / v.min_radius_m) * (d / v.min_radius_m)), reach};
}

Point2 ReferencePoint::of(const Pose2& p) const
{
  return {p.x_m + ahead_m * std::cos(p.yaw_rad), p.y_m + ahead_m * std::sin(p.yaw_rad)};
}

Pose2 ReferencePoint::baseLinkAt(double x_m, double y_m, double yaw_rad) const
{
  return {x_m - ahead_m * std::cos(yaw_rad), y_m - ahead_m * std::sin(yaw_rad), yaw_rad};
}

double ReferencePoint::clearAtAnyHeadingM(double resolution_m) const
{
  // The reference point is within half a diagonal of the cell's centre, the obstacle within half
  // a diagonal of its cell's centre.
  return reach_m + resolution_m * M_SQRT2;
}

int probesPerCell(double resolution_m, double max_probe_m)
{
  return std::max(1, static_cast<int>(std::ceil(resolution_m / max_probe_m - 1e-9)));
}

std::optional<FootprintChecker> shrunkFootprintChecker(const common::OccupancyGrid& grid, const VehicleModel& v,
                                                       double shrink_m)
{
  VehicleModel m = v;
  m.footprint_half_width_m -= shrink_m;
  m.footprint_min_x_m += shrink_m;
  m.footprint_max_x_m -= shrink_m;
  if (m.footprint_half_width_m <= 0.0 || m.footprint_max_x_m <= m.footprint_min_x_m)
    return std::nullopt;
  return FootprintChecker(grid, m);
}

namespace
{
// Whether the rectangle fits at no heading anywhere in a cell, for any pose of a sampled path:
// each track pose is within half a sample step (stretched, and turned by at most that arc over
// rho) of a checked one. A footprint shrunk by every offset a probe can have from such a pose
// (half the probe's diagonal, half its heading bin times the reach about the reference point, the
// sampling gap) lies inside that pose's footprint: where the shrunk one collides, no track pose is
// within the probe's square and bin. Probes of 1 cm x 2 deg rule most of a cell out; a probe they
// cannot is split into 0.5 cm x 1 deg ones, whose smaller shrink decides narrow gaps.
class HeadingProbe
{
public:
  HeadingProbe(const FootprintChecker& checker, const VehicleModel& v, const ReferencePoint& ref)
    : ref_(ref),
      sub_(probesPerCell(checker.grid().resolution_m, COARSE_STEP_M)),
      probe_m_(checker.grid().resolution_m / sub_),
      clear_m_(ref.clearAtAnyHeadingM(checker.grid().resolution_m))
  {
    const double half_step = 0.5 * checker.sampleStepM();
    auto shrunk = [&](double probe_m, int bins) {
      return shrunkFootprintChecker(checker.grid(), v,
                                    probe_m * M_SQRT1_2 + half_step * ref.stretch +
                                        ref.reach_m * (M_PI / bins + half_step / v.min_radius_m) + 1e-4);
    };
    coarse_ = shrunk(probe_m_, BINS);
    fine_ = shrunk(0.5 * probe_m_, 2 * BINS);
  }

  /// @param hint heading bin to try first (neighbouring cells mostly fit at the same heading);
  /// set to the bin that fits.
  bool fitsNowhere(const FootprintChecker& checker, int cx, int cy, int& hint) const
  {
    if (!coarse_ || !fine_ || checker.cellDistanceM(cx, cy) >= clear_m_)
      return false;
    const auto& g = checker.grid();
    const double probe = probe_m_;
    auto fits = [&](const FootprintChecker& shrunk, double x_m, double y_m, double yaw) {
      return !shrunk.collides(ref_.baseLinkAt(x_m, y_m, yaw));
    };
    for (int n = 0; n < BINS; ++n)
    {
      const int k = (hint + n) % BINS;
      const double bin = 2.0 * M_PI / BINS, yaw = (k + 0.5) * bin;
      for (int j = 0; j < sub_; ++j)
        for (int i = 0; i < sub_; ++i)
        {
          const double px = g.origin_x_m + cx * g.resolution_m + (i + 0.5) * probe;
          const double py = g.origin_y_m + cy * g.resolution_m + (j + 0.5) * probe;
          if (!fits(*coarse_, px, py, yaw))
            continue;
          for (int f = 0; f < 8; ++f)
            if (fits(*fine_, px + ((f & 1) - 0.5) * 0.5 * probe, py + (((f >> 1) & 1) - 0.5) * 0.5 * probe,
                     yaw + ((f >> 2) - 0.5) * 0.5 * bin))
            {
              hint = k;
              return false;
            }
        }
    }
    return true;
  }

private:
  static constexpr double COARSE_STEP_M = 0.01;
  static constexpr int BINS = 180;
  ReferencePoint ref_;
  int sub_;
  double probe_m_;
  double clear_m_;
  std::optional<FootprintChecker> coarse_, fine_;
};
}  // namespace

BlockedMask referenceBlockedMask(const FootprintChecker& checker, const VehicleModel& vehicle, BoundMask kind)
{
  const ReferencePoint ref = referencePoint(vehicle);
  // The disc clears every obstacle cell at the checked samples, and between two samples its centre
  // is within half a sample step (stretched) of one; a cell wholly within that reduced radius of
  // an obstacle cell can hold no point of its track. The small margin covers float distances.
  const double reach = ref.radius_m - 0.5 * checker.sampleStepM() * ref.stretch - 1e-4;
  const auto& grid = checker.grid();
  BlockedMask m{grid.width, grid.height, grid.resolution_m, grid.origin_x_m, grid.origin_y_m, {}};
  m.blocked.resize(static_cast<std::size_t>(grid.width) * grid.height);
  std::optional<HeadingProbe> probe;
  if (kind == BoundMask::Headings)
    probe.emplace(checker, vehicle, ref);
  int hint = 0;
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
      m.blocked[static_cast<std::size_t>(cy) * grid.width + cx] =
          checker.cellDistanceM(cx, cy) < reach || (probe && probe->fitsNowhere(checker, cx, cy, hint));
  return m;
}

LengthLowerBound pathLengthLowerBound(const FootprintChecker& checker, const VehicleModel& vehicle, const Pose2& start,
                                      const Pose2& goal)
{
  return pathLengthLowerBound(referenceBlockedMask(checker, vehicle, BoundMask::Disc), checker, vehicle, start, goal);
}

LengthLowerBound pathLengthLowerBound(const BlockedMask& mask, const FootprintChecker& checker,
                                      const VehicleModel& vehicle, const Pose2& start, const Pose2& goal)
{
  const auto& grid = checker.grid();
  if (mask.width != grid.width || mask.height != grid.height || mask.resolution_m != grid.resolution_m ||
      mask.origin_x_m != grid.origin_x_m || mask.origin_y_m != grid.origin_y_m)
    throw DataError("blocked mask does not match the checker's grid");
  LengthLowerBound b;
  b.reeds_shepp_m = reedsSheppDistance(start, goal, vehicle.min_radius_m);
  const ReferencePoint ref = referencePoint(vehicle);
  const Point2 s = ref.of(start), g = ref.of(goal);
  const FreeSpacePath fp = shortestFreeSpacePath(mask, s.x_m, s.y_m, g.x_m, g.y_m);
  b.free_space_m = fp.found ? fp.length_m / ref.stretch : INF;
  b.length_m = std::max(b.reeds_shepp_m, b.free_space_m);
  return b;
}
}  // namespace rover_turn_assist::maneuvers
