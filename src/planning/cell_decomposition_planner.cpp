#include "rover_turn_assist/planning/cell_decomposition_planner.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <sstream>
#include <utility>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::planning
{
namespace
{
constexpr int GOAL_TRANSITION = -1;  // the last step of a path: from the goal cell to the goal point

double distance(const Point2& a, const Point2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

std::string formatPoint(const Point2& p)
{
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x_m << ", " << p.y_m << ") m";
  return s.str();
}

// A path as the search sees it: the portals crossed, in order, and the total length.
struct PortalPath
{
  std::vector<int> portals;
  double cost = 0.0;
};
}  // namespace

void validate(const PlannerConfig& config)
{
  if (!std::isfinite(config.robot_radius_m) || config.robot_radius_m < 0.0)
    throw ConfigError("robot_radius_m: " + std::to_string(config.robot_radius_m) + " is not a finite value >= 0");
  if (config.lethal_threshold < 1 || config.lethal_threshold > 100)
    throw ConfigError("lethal_threshold: " + std::to_string(config.lethal_threshold) + " not in [1, 100]");
}

struct CellDecompositionPlanner::Impl
{
  PlannerConfig config;
  bool has_map = false;
  common::OccupancyGrid input;   // the map as received (for messages: occupied vs unknown vs grown)
  common::OccupancyGrid cspace;  // grown grid
  std::vector<int> cell_of;      // per grid cell: decomposition cell or -1
  std::vector<Cell> cells;
  std::vector<Portal> portals;
  std::vector<int> cell_portal_begin;  // CSR: portals of cell c are cell_portals[begin[c] .. begin[c+1])
  std::vector<int> cell_portals;

  // Keeps the capacity of every buffer: a new map of the same size then costs no allocations.
  void clear()
  {
    has_map = false;
    input.width = input.height = 0;
    input.data.clear();
    cspace.width = cspace.height = 0;
    cspace.data.clear();
    cell_of.clear();
    cells.clear();
    portals.clear();
    cell_portal_begin.clear();
    cell_portals.clear();
  }

  bool isObstacle(std::int8_t v) const { return v >= config.lethal_threshold || (v < 0 && config.unknown_is_obstacle); }

  void growObstacles(const common::OccupancyGrid& grid)
  {
    cspace = grid;
    const int w = grid.width, h = grid.height;
    // The map border counts as obstacle only when unknown space does: outside is unknown.
    const int pad = config.unknown_is_obstacle ? 1 : 0;
    cv::Mat free_mask(h + 2 * pad, w + 2 * pad, CV_8UC1, cv::Scalar(pad ? 0 : 255));
    bool any_obstacle = pad != 0;
    for (int cy = 0; cy < h; ++cy)
    {
      auto* row = free_mask.ptr<std::uint8_t>(cy + pad) + pad;
      for (int cx = 0; cx < w; ++cx)
      {
        const bool obstacle = isObstacle(grid.at(cx, cy));
        row[cx] = obstacle ? 0 : 255;
        any_obstacle = any_obstacle || obstacle;
      }
    }
    const double radius_cells = config.robot_radius_m / grid.resolution_m;
    cv::Mat dist;
    if (any_obstacle && radius_cells > 0.0)
      // Exact Euclidean distance between cell centres (Felzenszwalb's algorithm in OpenCV).
      cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    // The tolerance absorbs float rounding of sqrt(integer) so that a centre exactly at the robot
    // radius counts as blocked, as documented.
    const float limit = static_cast<float>(radius_cells + 1e-3);
    for (int cy = 0; cy < h; ++cy)
    {
      const auto* mask = free_mask.ptr<std::uint8_t>(cy + pad) + pad;
      const float* d = dist.empty() ? nullptr : dist.ptr<float>(cy + pad) + pad;
      for (int cx = 0; cx < w; ++cx)
      {
        const bool blocked = mask[cx] == 0 || (d != nullptr && d[cx] <= limit);
        cspace.at(cx, cy) = blocked ? common::OccupancyGrid::LETHAL : common::OccupancyGrid::FREE;
      }
    }
  }

  // Row sweep from the lowest y: each row's maximal free runs either continue the cell of an
  // identical run in the row below or start a new cell. Identical runs mean no polygon vertex on
  // the line between them, so the cells are exactly the trapezoids (here rectangles) of the
  // horizontal decomposition of the rectilinear free polygon.
  void decompose()
  {
    const int w = cspace.width, h = cspace.height;
    cell_of.assign(static_cast<std::size_t>(w) * h, -1);
    struct Run
    {
      int x0, x1, cell;
    };
    std::vector<Run> below, current;
    std::vector<std::pair<int, int>> portal_ends;  // x range of each portal in grid cells, inclusive
    for (int cy = 0; cy < h; ++cy)
    {
      current.clear();
      const std::int8_t* row = &cspace.data[static_cast<std::size_t>(cy) * w];
      for (int cx = 0; cx < w;)
      {
        if (row[cx] != common::OccupancyGrid::FREE)
        {
          ++cx;
          continue;
        }
        const int x0 = cx;
        while (cx < w && row[cx] == common::OccupancyGrid::FREE)
          ++cx;
        current.push_back({x0, cx - 1, -1});
      }
      std::size_t j = 0;
      for (auto& run : current)
      {
        while (j < below.size() && below[j].x1 < run.x0)
          ++j;
        // Runs below that overlap this one: below[j..k).
        std::size_t k = j;
        while (k < below.size() && below[k].x0 <= run.x1)
          ++k;
        if (k == j + 1 && below[j].x0 == run.x0 && below[j].x1 == run.x1)
        {
          run.cell = below[j].cell;
          cells[run.cell].max_cy = cy;
        }
        else
        {
          run.cell = static_cast<int>(cells.size());
          cells.push_back({run.x0, run.x1, cy, cy});
          for (std::size_t m = j; m < k; ++m)
          {
            Portal p;
            p.below = below[m].cell;
            p.above = run.cell;
            p.y_m = cspace.origin_y_m + cy * cspace.resolution_m;
            const int lo = std::max(run.x0, below[m].x0), hi = std::min(run.x1, below[m].x1);
            p.x0_m = cspace.origin_x_m + lo * cspace.resolution_m;
            p.x1_m = cspace.origin_x_m + (hi + 1) * cspace.resolution_m;
            portals.push_back(p);
          }
        }
        // The next run may overlap the last run below too (k - 1), so do not skip past it.
        if (k > j)
          j = k - 1;
        int* ids = &cell_of[static_cast<std::size_t>(cy) * w];
        std::fill(ids + run.x0, ids + run.x1 + 1, run.cell);
      }
      std::swap(below, current);
    }
    cell_portal_begin.assign(cells.size() + 1, 0);
    for (const auto& p : portals)
    {
      ++cell_portal_begin[p.below + 1];
      ++cell_portal_begin[p.above + 1];
    }
    for (std::size_t c = 0; c < cells.size(); ++c)
      cell_portal_begin[c + 1] += cell_portal_begin[c];
    cell_portals.resize(2 * portals.size());
    std::vector<int> fill(cell_portal_begin.begin(), cell_portal_begin.end() - 1);
    for (std::size_t i = 0; i < portals.size(); ++i)
    {
      cell_portals[fill[portals[i].below]++] = static_cast<int>(i);
      cell_portals[fill[portals[i].above]++] = static_cast<int>(i);
    }
  }

  Point2 centre(int c) const
  {
    const Cell& cell = cells[c];
    return {cspace.origin_x_m + 0.5 * (cell.min_cx + cell.max_cx + 1) * cspace.resolution_m,
            cspace.origin_y_m + 0.5 * (cell.min_cy + cell.max_cy + 1) * cspace.resolution_m};
  }

  // A straight leg between two points of one cell that both lie on its bottom or both on its top
  // edge would run along the cell border, next to obstacles. Such a leg bends at a point half a grid
  // cell inside the cell (every cell is at least one grid cell high), which keeps both halves in the
  // open rectangle and costs almost nothing, unlike a detour through the centroid of a large cell.
  // Returns false when the straight leg is fine.
  bool bendPoint(const Point2& a, const Point2& b, int c, Point2& bend) const
  {
    const Cell& cell = cells[c];
    const double eps = 1e-9 * cspace.resolution_m;
    const double bottom = cspace.origin_y_m + cell.min_cy * cspace.resolution_m;
    const double top = cspace.origin_y_m + (cell.max_cy + 1) * cspace.resolution_m;
    bend.x_m = 0.5 * (a.x_m + b.x_m);
    if (std::abs(a.y_m - bottom) < eps && std::abs(b.y_m - bottom) < eps)
      bend.y_m = bottom + 0.5 * cspace.resolution_m;
    else if (std::abs(a.y_m - top) < eps && std::abs(b.y_m - top) < eps)
      bend.y_m = top - 0.5 * cspace.resolution_m;
    else
      return false;
    return true;
  }

  double legCost(const Point2& a, const Point2& b, int c) const
  {
    Point2 m;
    if (bendPoint(a, b, c, m))
      return distance(a, m) + distance(m, b);
    return distance(a, b);
  }

  int otherCell(int portal, int c) const
  {
    return portals[portal].below == c ? portals[portal].above : portals[portal].below;
  }

  // The cell two different portals share, or -1.
  int sharedCell(int p, int q) const
  {
    const Portal &a = portals[p], &b = portals[q];
    if (a.below == b.below || a.below == b.above)
      return a.below;
    if (a.above == b.below || a.above == b.above)
      return a.above;
    return -1;
  }

  // The point of portal q (shrunk by half a grid cell at both ends, away from obstacle corners)
  // that minimises |a - x| + |x - goal|: where the straight line a -> goal, or a -> the goal
  // mirrored in the portal's line when both lie on one side, meets it, clamped to the portal.
  Point2 crossing(const Point2& a, const Point2& goal, int q) const
  {
    const Portal& p = portals[q];
    const double half = 0.5 * cspace.resolution_m;
    const double lo = std::min(p.x0_m + half, p.midpoint().x_m), hi = std::max(p.x1_m - half, p.midpoint().x_m);
    Point2 b = goal;
    if ((a.y_m - p.y_m) * (b.y_m - p.y_m) > 0.0)
      b.y_m = 2.0 * p.y_m - b.y_m;
    double x = b.x_m;
    if (a.y_m != b.y_m)
      x = a.x_m + (p.y_m - a.y_m) / (b.y_m - a.y_m) * (b.x_m - a.x_m);
    return {std::clamp(x, lo, hi), p.y_m};
  }

  // A* over the portals from a point in from_cell to the goal. Cells in `banned` are not entered
  // (from_cell is left at once even if banned); `banned_first` lists portals (or GOAL_TRANSITION)
  // the first step may not take. Edge costs are leg lengths, so the Euclidean distance to the goal
  // never overestimates. `to_goal`, if not empty, replaces it by the distances through portal
  // midpoints in the graph without bans: a much tighter guide for Yen's spur searches, and a portal
  // it cannot connect to the goal is never expanded. Any path found is valid; the search's choice
  // among cell sequences is heuristic (paths are shortened within their sequence afterwards).
  bool search(const Point2& from, int from_cell, const Point2& goal, int goal_cell, const std::vector<char>& banned,
              const std::vector<int>& banned_first, const std::vector<double>& to_goal, PortalPath& out) const
  {
    const auto first_banned = [&](int t) {
      return std::find(banned_first.begin(), banned_first.end(), t) != banned_first.end();
    };
    double best = std::numeric_limits<double>::infinity();
    int best_last = -2;  // -2: none; GOAL_TRANSITION: straight from `from`; else last portal
    if (from_cell == goal_cell && !first_banned(GOAL_TRANSITION))
    {
      best = legCost(from, goal, from_cell);
      best_last = GOAL_TRANSITION;
    }
    const std::size_t n = portals.size();
    std::vector<double> g(n, std::numeric_limits<double>::infinity());
    std::vector<int> parent(n, -2);  // -1: reached from `from`
    std::vector<char> closed(n, 0);
    std::vector<Point2> pos(n);  // where the best path so far crosses each portal
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    // Reached from point a in cell c: cross the portal where a straight line towards the goal would.
    const auto push = [&](int q, const Point2& a, int c, double g_a, int par) {
      const Point2 x = crossing(a, goal, q);
      const double cost = g_a + legCost(a, x, c);
      if (cost < g[q])
      {
        const double h = to_goal.empty() ? distance(x, goal) : to_goal[q];
        if (!std::isfinite(h))
          return;
        g[q] = cost;
        parent[q] = par;
        pos[q] = x;
        open.push({cost + h, q});
      }
    };
    for (int i = cell_portal_begin[from_cell]; i < cell_portal_begin[from_cell + 1]; ++i)
    {
      const int q = cell_portals[i];
      if (banned[otherCell(q, from_cell)] || first_banned(q))
        continue;
      push(q, from, from_cell, 0.0, -1);
    }
    while (!open.empty())
    {
      const auto [f, p] = open.top();
      open.pop();
      if (f >= best)
        break;
      if (closed[p])
        continue;
      closed[p] = 1;
      const Point2 mp = pos[p];
      for (const int c : {portals[p].below, portals[p].above})
      {
        if (banned[c])
          continue;
        if (c == goal_cell)
        {
          const double cost = g[p] + legCost(mp, goal, c);
          if (cost < best)
          {
            best = cost;
            best_last = p;
          }
        }
        for (int i = cell_portal_begin[c]; i < cell_portal_begin[c + 1]; ++i)
        {
          const int q = cell_portals[i];
          if (q == p || closed[q] || banned[otherCell(q, c)])
            continue;
          push(q, mp, c, g[p], p);
        }
      }
    }
    if (best_last == -2)
      return false;
    out.portals.clear();
    for (int p = best_last; p >= 0; p = parent[p])
      out.portals.push_back(p);
    std::reverse(out.portals.begin(), out.portals.end());
    out.cost = best;
    return true;
  }

  // Dijkstra from the goal over the portal midpoints: the length of the best path to the goal.
  std::vector<double> distancesToGoal(const Point2& goal, int goal_cell) const
  {
    std::vector<double> d(portals.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    for (int i = cell_portal_begin[goal_cell]; i < cell_portal_begin[goal_cell + 1]; ++i)
    {
      const int q = cell_portals[i];
      d[q] = legCost(portals[q].midpoint(), goal, goal_cell);
      open.push({d[q], q});
    }
    while (!open.empty())
    {
      const auto [dp, p] = open.top();
      open.pop();
      if (dp > d[p])
        continue;
      const Point2 mp = portals[p].midpoint();
      for (const int c : {portals[p].below, portals[p].above})
        for (int i = cell_portal_begin[c]; i < cell_portal_begin[c + 1]; ++i)
        {
          const int q = cell_portals[i];
          const double cost = dp + legCost(mp, portals[q].midpoint(), c);
          if (cost < d[q])
          {
            d[q] = cost;
            open.push({cost, q});
          }
        }
    }
    return d;
  }

  // Cell sequence of a portal path: the start cell, the cell each leg runs in, the goal cell.
  std::vector<int> cellSequence(const PortalPath& path, int start_cell, int goal_cell) const
  {
    std::vector<int> seq{start_cell};
    for (std::size_t i = 0; i + 1 < path.portals.size(); ++i)
      seq.push_back(sharedCell(path.portals[i], path.portals[i + 1]));
    if (!path.portals.empty())
      seq.push_back(goal_cell);
    return seq;
  }

  // The path through the midpoints is what the search optimises; the waypoints then take the
  // shortest route through the same cell sequence (the funnel algorithm over the portals, each
  // seen from the direction of travel). Portals are shrunk by half a grid cell at both ends so
  // that no waypoint sits on an obstacle corner, and legs that would run along a cell border
  // (both ends on the same edge) are forced through the bend point.
  HolonomicPath toHolonomic(const PortalPath& path, const Point2& start, const Point2& goal, int start_cell,
                            int goal_cell) const
  {
    struct Gate
    {
      Point2 left, right;  // as seen when crossing it
    };
    HolonomicPath out;
    out.cells = cellSequence(path, start_cell, goal_cell);
    std::vector<Point2> anchors{start};  // where the search's legs start and end
    for (const int p : path.portals)
      anchors.push_back(portals[p].midpoint());
    anchors.push_back(goal);
    std::vector<Gate> gates{{start, start}};
    const double half = 0.5 * cspace.resolution_m;
    for (std::size_t i = 0; i + 1 < anchors.size(); ++i)
    {
      Point2 bend;
      if (bendPoint(anchors[i], anchors[i + 1], out.cells[i], bend))
        gates.push_back({bend, bend});
      if (i + 1 == anchors.size() - 1)
        break;
      const Portal& portal = portals[path.portals[i]];
      const int before = out.cells[i], after = out.cells[i + 1];
      const Point2 west{std::min(portal.x0_m + half, portal.midpoint().x_m), portal.y_m};
      const Point2 east{std::max(portal.x1_m - half, portal.midpoint().x_m), portal.y_m};
      if (before == after)
        gates.push_back({anchors[i + 1], anchors[i + 1]});  // touched, not crossed
      else if (after == portal.above)
        gates.push_back({west, east});  // moving up: west is on the left
      else
        gates.push_back({east, west});
    }
    gates.push_back({goal, goal});
    out.waypoints = funnel(gates);
    for (std::size_t i = 0; i + 1 < out.waypoints.size(); ++i)
      out.length_m += distance(out.waypoints[i], out.waypoints[i + 1]);
    return out;
  }

  // Shortest polyline from the first to the last gate that crosses every gate between its ends
  // (Lee and Preparata's funnel, in the "simple stupid funnel" formulation). cross > 0: c lies left
  // of the ray a->b.
  template <typename Gate>
  static std::vector<Point2> funnel(const std::vector<Gate>& gates)
  {
    const auto cross = [](const Point2& a, const Point2& b, const Point2& c) {
      return (b.x_m - a.x_m) * (c.y_m - a.y_m) - (b.y_m - a.y_m) * (c.x_m - a.x_m);
    };
    const auto same = [](const Point2& a, const Point2& b) { return a.x_m == b.x_m && a.y_m == b.y_m; };
    std::vector<Point2> out{gates.front().left};
    Point2 apex = gates.front().left, left = apex, right = apex;
    std::size_t left_i = 0, right_i = 0;
    for (std::size_t i = 1; i < gates.size(); ++i)
    {
      const Point2 &l = gates[i].left, &r = gates[i].right;
      if (cross(apex, right, r) >= 0.0)  // r does not widen the funnel on the right
      {
        if (same(apex, right) || cross(apex, left, r) < 0.0)
        {
          right = r;
          right_i = i;
        }
        else
        {
          // The right side crossed the left one: the left corner is on the path.
          out.push_back(left);
          apex = left;
          right = apex;
          i = right_i = left_i;
          continue;
        }
      }
      if (cross(apex, left, l) <= 0.0)
      {
        if (same(apex, left) || cross(apex, right, l) > 0.0)
        {
          left = l;
          left_i = i;
        }
        else
        {
          out.push_back(right);
          apex = right;
          left = apex;
          i = left_i = right_i;
          continue;
        }
      }
    }
    // The goal always ends the path, even when it coincides with the start.
    if (out.size() == 1 || !same(out.back(), gates.back().left))
      out.push_back(gates.back().left);
    return out;
  }

  // Describe why a point cannot be planned from/to; empty when it is a free point of the C-space.
  PlanError checkPoint(const Point2& p, const char* what, PlanError invalid, PlanError in_obstacle,
                       std::string& message) const
  {
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m))
    {
      message = std::string(what) + " is not a finite point (NaN or infinite coordinates)";
      return invalid;
    }
    int cx = 0, cy = 0;
    const double fx = std::floor((p.x_m - cspace.origin_x_m) / cspace.resolution_m);
    const double fy = std::floor((p.y_m - cspace.origin_y_m) / cspace.resolution_m);
    if (fx < 0 || fy < 0 || fx >= cspace.width || fy >= cspace.height)
    {
      std::ostringstream s;
      s.precision(3);
      s << std::fixed << what << " " << formatPoint(p) << " lies outside the map [" << cspace.origin_x_m << ", "
        << cspace.origin_x_m + cspace.width * cspace.resolution_m << "] x [" << cspace.origin_y_m << ", "
        << cspace.origin_y_m + cspace.height * cspace.resolution_m << "] m";
      message = s.str();
      return invalid;
    }
    cx = static_cast<int>(fx);
    cy = static_cast<int>(fy);
    if (cell_of[static_cast<std::size_t>(cy) * cspace.width + cx] >= 0)
      return PlanError::Ok;
    const std::int8_t v = input.at(cx, cy);
    std::ostringstream s;
    s << what << " " << formatPoint(p) << " (map cell " << cx << ", " << cy << ") ";
    if (v >= config.lethal_threshold)
      s << "is on an obstacle (occupancy " << int(v) << " >= lethal threshold " << config.lethal_threshold << ")";
    else if (v < 0 && config.unknown_is_obstacle)
      s << "is on unknown terrain, which counts as an obstacle";
    else
      s << "is closer than the robot radius " << config.robot_radius_m << " m to an obstacle or unknown terrain";
    message = s.str();
    return in_obstacle;
  }
};

CellDecompositionPlanner::CellDecompositionPlanner(const PlannerConfig& config) : impl_(std::make_unique<Impl>())
{
  validate(config);
  impl_->config = config;
  impl_->clear();
}

CellDecompositionPlanner::~CellDecompositionPlanner() = default;

void CellDecompositionPlanner::setMap(const common::OccupancyGrid& grid)
{
  impl_->clear();
  if (grid.width <= 0 || grid.height <= 0)
    throw DataError("map: size " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                    " cells is empty");
  if (!std::isfinite(grid.resolution_m) || grid.resolution_m <= 0.0)
    throw DataError("map: resolution " + std::to_string(grid.resolution_m) + " m is not a positive number");
  if (!std::isfinite(grid.origin_x_m) || !std::isfinite(grid.origin_y_m))
    throw DataError("map: origin is not finite");
  if (!grid.consistent())
    throw DataError("map: " + std::to_string(grid.data.size()) + " data values for " + std::to_string(grid.width) +
                    " x " + std::to_string(grid.height) + " cells");
  impl_->input = grid;
  impl_->growObstacles(grid);
  impl_->decompose();
  impl_->has_map = true;
}

bool CellDecompositionPlanner::hasMap() const { return impl_->has_map; }
const PlannerConfig& CellDecompositionPlanner::config() const { return impl_->config; }
const common::OccupancyGrid& CellDecompositionPlanner::configurationSpace() const { return impl_->cspace; }
const std::vector<Cell>& CellDecompositionPlanner::cells() const { return impl_->cells; }
const std::vector<Portal>& CellDecompositionPlanner::portals() const { return impl_->portals; }
Point2 CellDecompositionPlanner::cellCentre(int cell) const { return impl_->centre(cell); }

int CellDecompositionPlanner::cellAt(const Point2& p) const
{
  if (!impl_->has_map || !std::isfinite(p.x_m) || !std::isfinite(p.y_m))
    return -1;
  const auto& g = impl_->cspace;
  const double fx = std::floor((p.x_m - g.origin_x_m) / g.resolution_m);
  const double fy = std::floor((p.y_m - g.origin_y_m) / g.resolution_m);
  if (fx < 0 || fy < 0 || fx >= g.width || fy >= g.height)
    return -1;
  return impl_->cell_of[static_cast<std::size_t>(fy) * g.width + static_cast<std::size_t>(fx)];
}

PlanResult CellDecompositionPlanner::plan(const Point2& start, const Point2& goal, int alternatives) const
{
  PlanResult result;
  const Impl& m = *impl_;
  if (!m.has_map)
  {
    result.error = PlanError::NoMap;
    result.message = "no valid map yet: nothing usable has arrived on the traversability grid";
    return result;
  }
  result.error = m.checkPoint(start, "start", PlanError::StartInvalid, PlanError::StartInObstacle, result.message);
  if (result.error != PlanError::Ok)
    return result;
  result.error = m.checkPoint(goal, "goal", PlanError::GoalInvalid, PlanError::GoalInObstacle, result.message);
  if (result.error != PlanError::Ok)
    return result;
  const int start_cell = cellAt(start), goal_cell = cellAt(goal);
  std::vector<char> banned(m.cells.size(), 0);
  PortalPath shortest;
  if (!m.search(start, start_cell, goal, goal_cell, banned, {}, {}, shortest))
  {
    result.error = PlanError::NoPath;
    result.message = "no path: start " + formatPoint(start) + " and goal " + formatPoint(goal) +
                     " lie in different free regions once obstacles are grown by the robot radius " +
                     std::to_string(m.config.robot_radius_m) + " m";
    return result;
  }
  // Yen's k shortest loopless paths, on cell sequences: a spur leaves the root path at cell i and
  // may not re-enter any root cell, nor take a step that an accepted path with the same root took.
  const int wanted = 1 + std::clamp(alternatives, 0, MAX_ALTERNATIVES);
  std::vector<PortalPath> accepted{shortest};
  std::vector<HolonomicPath> shaped{m.toHolonomic(shortest, start, goal, start_cell, goal_cell)};
  std::vector<std::pair<PortalPath, HolonomicPath>> candidates;
  std::set<std::vector<int>> seen{shortest.portals};
  const std::vector<double> to_goal = wanted > 1 ? m.distancesToGoal(goal, goal_cell) : std::vector<double>();
  while (static_cast<int>(accepted.size()) < wanted)
  {
    const PortalPath& last = accepted.back();
    const std::vector<int> last_cells = shaped.back().cells;
    for (std::size_t i = 0; i < last_cells.size(); ++i)
    {
      // Spur at cell last_cells[i], after crossing the first i portals.
      std::vector<int> banned_first;
      for (std::size_t a = 0; a < accepted.size(); ++a)
      {
        const auto& ap = accepted[a].portals;
        if (ap.size() >= i && std::equal(ap.begin(), ap.begin() + i, last.portals.begin()))
          banned_first.push_back(ap.size() > i ? ap[i] : GOAL_TRANSITION);
      }
      // Root cells c0..ci: the spur only leaves ci.
      banned[last_cells[i]] = 1;
      const Point2 spur_point = i == 0 ? start : m.portals[last.portals[i - 1]].midpoint();
      PortalPath spur;
      if (!m.search(spur_point, last_cells[i], goal, goal_cell, banned, banned_first, to_goal, spur))
        continue;
      PortalPath total;
      total.portals.assign(last.portals.begin(), last.portals.begin() + i);
      total.portals.insert(total.portals.end(), spur.portals.begin(), spur.portals.end());
      if (!seen.insert(total.portals).second)
        continue;
      // Candidates compete on the length of the path they finally give, not on search estimates.
      HolonomicPath candidate = m.toHolonomic(total, start, goal, start_cell, goal_cell);
      total.cost = candidate.length_m;
      candidates.push_back({total, std::move(candidate)});
    }
    for (const int c : last_cells)
      banned[c] = 0;
    if (candidates.empty())
      break;
    const auto best = std::min_element(candidates.begin(), candidates.end(),
                                       [](const auto& a, const auto& b) { return a.first.cost < b.first.cost; });
    accepted.push_back(best->first);
    shaped.push_back(best->second);
    candidates.erase(best);
  }
  result.paths = std::move(shaped);
  // Shortening through the funnel can reorder paths of similar length; report the shortest first.
  std::stable_sort(result.paths.begin(), result.paths.end(),
                   [](const HolonomicPath& a, const HolonomicPath& b) { return a.length_m < b.length_m; });
  result.error = PlanError::Ok;
  result.message = "found " + std::to_string(result.paths.size()) + " path(s), shortest " +
                   std::to_string(result.paths.front().length_m) + " m through " +
                   std::to_string(result.paths.front().cells.size()) + " cell(s)";
  return result;
}
}  // namespace rover_turn_assist::planning
