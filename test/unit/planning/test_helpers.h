#pragma once
// Independent oracles for the planner tests: brute-force obstacle growth, 4-connected flood fill,
// and a sampled collision check of straight legs against the grown grid.
#include <cmath>
#include <queue>
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"

namespace rta_test
{
using rover_turn_assist::common::OccupancyGrid;
using rover_turn_assist::planning::PlannerConfig;
using rover_turn_assist::planning::Point2;

// Blocked iff an obstacle cell centre (or, with unknown_is_obstacle, a centre just outside the map)
// lies within the robot radius of the cell centre, as documented in docs/planning.md.
inline std::vector<char> bruteForceGrown(const OccupancyGrid& g, const PlannerConfig& c)
{
  const auto obstacle = [&](int x, int y) {
    if (!g.inside(x, y))
      return c.unknown_is_obstacle;
    const int v = g.at(x, y);
    return v >= c.lethal_threshold || (v < 0 && c.unknown_is_obstacle);
  };
  const double r = c.robot_radius_m / g.resolution_m + 1e-3;
  const int k = static_cast<int>(std::ceil(r)) + 1;
  std::vector<char> out(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
    {
      bool blocked = obstacle(x, y);
      for (int dy = -k; dy <= k && !blocked; ++dy)
        for (int dx = -k; dx <= k && !blocked; ++dx)
          if (dx * dx + dy * dy <= r * r && obstacle(x + dx, y + dy))
            blocked = true;
      out[static_cast<std::size_t>(y) * g.width + x] = blocked;
    }
  return out;
}

// Component label per cell of a grown grid (4-connected), -1 for blocked cells.
inline std::vector<int> floodFill(const OccupancyGrid& cspace)
{
  std::vector<int> label(cspace.data.size(), -1);
  int next = 0;
  for (std::size_t seed = 0; seed < label.size(); ++seed)
  {
    if (label[seed] >= 0 || cspace.data[seed] != OccupancyGrid::FREE)
      continue;
    std::queue<std::size_t> q;
    q.push(seed);
    label[seed] = next;
    while (!q.empty())
    {
      const std::size_t i = q.front();
      q.pop();
      const int x = static_cast<int>(i % cspace.width), y = static_cast<int>(i / cspace.width);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int d = 0; d < 4; ++d)
      {
        if (!cspace.inside(nx[d], ny[d]))
          continue;
        const std::size_t j = static_cast<std::size_t>(ny[d]) * cspace.width + nx[d];
        if (label[j] < 0 && cspace.data[j] == OccupancyGrid::FREE)
        {
          label[j] = next;
          q.push(j);
        }
      }
    }
    ++next;
  }
  return label;
}

inline int labelAt(const OccupancyGrid& g, const std::vector<int>& label, const Point2& p)
{
  int cx = 0, cy = 0;
  g.worldToCell(p.x_m, p.y_m, cx, cy);
  return g.inside(cx, cy) ? label[static_cast<std::size_t>(cy) * g.width + cx] : -1;
}

// Samples the leg every 1/20 cell, both ends included; true if any sample is not a free cell.
inline bool legCollides(const OccupancyGrid& cspace, const Point2& a, const Point2& b)
{
  const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const int n = 1 + static_cast<int>(std::ceil(20.0 * len / cspace.resolution_m));
  for (int i = 0; i <= n; ++i)
  {
    const double t = static_cast<double>(i) / n;
    int cx = 0, cy = 0;
    cspace.worldToCell(a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m), cx, cy);
    if (!cspace.inside(cx, cy) || cspace.at(cx, cy) != OccupancyGrid::FREE)
      return true;
  }
  return false;
}

inline int collidingLegs(const OccupancyGrid& cspace, const rover_turn_assist::planning::HolonomicPath& path)
{
  int n = 0;
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i)
    n += legCollides(cspace, path.waypoints[i], path.waypoints[i + 1]);
  return n;
}
}  // namespace rta_test
