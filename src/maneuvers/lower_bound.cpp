#include "rover_turn_assist/maneuvers/lower_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
    case NE:
      return dx > 0 && dy > 0;
    case NW:
      return dx < 0 && dy > 0;
    case SW:
      return dx < 0 && dy < 0;
    default:
      return dx > 0 && dy < 0;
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

LengthLowerBound pathLengthLowerBound(const FootprintChecker& checker, const VehicleModel& vehicle, const Pose2& start,
                                      const Pose2& goal)
{
  LengthLowerBound b;
  b.reeds_shepp_m = reedsSheppDistance(start, goal, vehicle.min_radius_m);
  const double min_x = vehicle.footprint_min_x_m, max_x = vehicle.footprint_max_x_m;
  const double r = std::min(vehicle.footprint_half_width_m, 0.5 * (max_x - min_x));
  const double d = std::clamp(0.0, min_x + r, max_x - r);
  const double stretch = std::sqrt(1.0 + (d / vehicle.min_radius_m) * (d / vehicle.min_radius_m));
  // The disc clears every obstacle cell at the checked samples, and between two samples its centre
  // is within half a sample step (stretched) of one; a cell wholly within that reduced radius of
  // an obstacle cell can hold no point of its track. The small margin covers float distances.
  const double reach = r - 0.5 * checker.sampleStepM() * stretch - 1e-4;
  const auto& grid = checker.grid();
  BlockedMask m{grid.width, grid.height, grid.resolution_m, grid.origin_x_m, grid.origin_y_m, {}};
  m.blocked.resize(static_cast<std::size_t>(grid.width) * grid.height);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
      m.blocked[static_cast<std::size_t>(cy) * grid.width + cx] = checker.cellDistanceM(cx, cy) < reach;
  auto point = [&](const Pose2& p) { return std::pair{p.x_m + d * std::cos(p.yaw_rad), p.y_m + d * std::sin(p.yaw_rad)}; };
  const auto [sx, sy] = point(start);
  const auto [gx, gy] = point(goal);
  const FreeSpacePath fp = shortestFreeSpacePath(m, sx, sy, gx, gy);
  b.free_space_m = fp.found ? fp.length_m / stretch : INF;
  b.length_m = std::max(b.reeds_shepp_m, b.free_space_m);
  return b;
}
}  // namespace rover_turn_assist::maneuvers
