// bench_planning --output FILE.json: the cell decomposition planner on an 800 x 800 grid with 15 %
// random obstacles, against an 8-connected grid A* on the same grown grid and OMPL's RRT* in R2.
#include <nlohmann/json.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <opencv2/core.hpp>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "rover_turn_assist/planning/cell_decomposition_planner.h"

#include "bench_stats.h"

using namespace rover_turn_assist::planning;
using rover_turn_assist::common::OccupancyGrid;
using Clock = std::chrono::steady_clock;
using rover_turn_assist::bench::entry;
using rover_turn_assist::bench::stats;

namespace
{
constexpr int SIZE = 800;
constexpr double RESOLUTION_M = 0.05;
constexpr double DENSITY = 0.15;
constexpr int QUERIES = 25;
constexpr double OMPL_BUDGET_S = 0.020;  // the planner's own target (issue 6): the same time budget

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// Random axis-aligned blocks of 2..12 cells a side until DENSITY of the cells is lethal.
OccupancyGrid makeMap(std::mt19937& rng)
{
  OccupancyGrid g;
  g.frame_id = "map";
  g.resolution_m = RESOLUTION_M;
  g.width = g.height = SIZE;
  g.data.assign(SIZE * SIZE, OccupancyGrid::FREE);
  std::uniform_int_distribution<int> pos(0, SIZE - 1), side(2, 12);
  std::size_t lethal = 0;
  while (lethal < DENSITY * SIZE * SIZE)
  {
    const int x0 = pos(rng), y0 = pos(rng), w = side(rng), h = side(rng);
    for (int y = y0; y < std::min(SIZE, y0 + h); ++y)
      for (int x = x0; x < std::min(SIZE, x0 + w); ++x)
        if (g.at(x, y) != OccupancyGrid::LETHAL)
        {
          g.at(x, y) = OccupancyGrid::LETHAL;
          ++lethal;
        }
  }
  return g;
}

// 8-connected A* without corner cutting, octile heuristic; returns the length in metres or -1.
double gridAStar(const OccupancyGrid& cs, int sx, int sy, int gx, int gy)
{
  const int w = cs.width, h = cs.height;
  std::vector<double> g(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
  std::vector<char> closed(g.size(), 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    return (std::max(dx, dy) - std::min(dx, dy)) + std::sqrt(2.0) * std::min(dx, dy);
  };
  const auto free = [&](int x, int y) { return cs.inside(x, y) && cs.at(x, y) == OccupancyGrid::FREE; };
  g[sy * w + sx] = 0.0;
  open.push({heuristic(sx, sy), sy * w + sx});
  while (!open.empty())
  {
    const int i = open.top().second;
    open.pop();
    if (closed[i])
      continue;
    closed[i] = 1;
    const int x = i % w, y = i / w;
    if (x == gx && y == gy)
      return g[i] * cs.resolution_m;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        if ((dx == 0 && dy == 0) || !free(x + dx, y + dy) ||
            (dx != 0 && dy != 0 && (!free(x + dx, y) || !free(x, y + dy))))
          continue;
        const int j = (y + dy) * w + x + dx;
        const double cost = g[i] + ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        if (cost < g[j])
        {
          g[j] = cost;
          open.push({cost + heuristic(x + dx, y + dy), j});
        }
      }
  }
  return -1.0;
}

struct Rrt
{
  bool solved = false;
  double length_m = 0.0;
};

Rrt rrtStar(const OccupancyGrid& cs, const Point2& s, const Point2& g)
{
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, cs.origin_x_m);
  bounds.setHigh(0, cs.origin_x_m + cs.width * cs.resolution_m);
  bounds.setLow(1, cs.origin_y_m);
  bounds.setHigh(1, cs.origin_y_m + cs.height * cs.resolution_m);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&cs](const ob::State* state) {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    int cx = 0, cy = 0;
    cs.worldToCell(v->values[0], v->values[1], cx, cy);
    return cs.inside(cx, cy) && cs.at(cx, cy) == OccupancyGrid::FREE;
  });
  // Check motions every half cell, the resolution of the grid itself.
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * cs.resolution_m / space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  start[0] = s.x_m;
  start[1] = s.y_m;
  goal[0] = g.x_m;
  goal[1] = g.y_m;
  ss.setStartAndGoalStates(start, goal, 0.5 * cs.resolution_m);
  ss.setPlanner(std::make_shared<og::RRTstar>(ss.getSpaceInformation()));
  const auto status = ss.solve(OMPL_BUDGET_S);
  Rrt out;
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (out.solved)
    out.length_m = ss.getSolutionPath().length();
  return out;
}

}  // namespace

int main(int argc, char** argv)
{
  const auto cli = rover_turn_assist::bench::parseArgs(argc, argv, "planning");
  if (!cli)
    return 2;
  cv::setNumThreads(1);  // "on one core": OpenCV's distance transform may use a thread pool
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::mt19937 rng(33);
  const OccupancyGrid map = makeMap(rng);
  PlannerConfig config;
  config.robot_radius_m = 0.0;  // the 15 % obstacles are the configuration space itself
  CellDecompositionPlanner planner(config);

  std::vector<double> build_ms;
  for (int i = 0; i < 15; ++i)
  {
    const auto t0 = Clock::now();
    planner.setMap(map);
    build_ms.push_back(ms(Clock::now() - t0));
  }
  // The growth step on its own: the rover's radius (half width 0.22 m + 0.05 m margin) on the same map.
  std::vector<double> grown_ms;
  {
    PlannerConfig rover = config;
    rover.robot_radius_m = 0.27;
    CellDecompositionPlanner grown(rover);
    for (int i = 0; i < 15; ++i)
    {
      const auto t0 = Clock::now();
      grown.setMap(map);
      grown_ms.push_back(ms(Clock::now() - t0));
    }
  }
  const OccupancyGrid& cs = planner.configurationSpace();

  // Query pairs: free cell centres at least 10 m apart (the grid is 40 m wide).
  std::uniform_int_distribution<int> cell(0, SIZE - 1);
  std::vector<std::pair<Point2, Point2>> queries;
  while (static_cast<int>(queries.size()) < QUERIES)
  {
    const int sx = cell(rng), sy = cell(rng), gx = cell(rng), gy = cell(rng);
    if (cs.at(sx, sy) != OccupancyGrid::FREE || cs.at(gx, gy) != OccupancyGrid::FREE ||
        std::hypot(sx - gx, sy - gy) * RESOLUTION_M < 10.0)
      continue;
    queries.push_back({{cs.cellCenterX(sx), cs.cellCenterY(sy)}, {cs.cellCenterX(gx), cs.cellCenterY(gy)}});
  }

  std::vector<double> search_ms, total_ms, alt_ms, astar_ms, ours_len, length_ratio_astar, length_ratio_rrt;
  std::vector<double> astar_len, ours_success, rrt_success;
  for (const auto& [s, g] : queries)
  {
    // Full pipeline per query on a fresh planner, then the query again with the decomposition reused.
    auto t0 = Clock::now();
    {
      CellDecompositionPlanner fresh(config);
      fresh.setMap(map);
      fresh.plan(s, g, 0);
    }
    total_ms.push_back(ms(Clock::now() - t0));
    t0 = Clock::now();
    const PlanResult r = planner.plan(s, g, 0);
    search_ms.push_back(ms(Clock::now() - t0));
    t0 = Clock::now();
    planner.plan(s, g, 3);
    alt_ms.push_back(ms(Clock::now() - t0));
    int sx = 0, sy = 0, gx = 0, gy = 0;
    cs.worldToCell(s.x_m, s.y_m, sx, sy);
    cs.worldToCell(g.x_m, g.y_m, gx, gy);
    t0 = Clock::now();
    const double a = gridAStar(cs, sx, sy, gx, gy);
    astar_ms.push_back(ms(Clock::now() - t0));
    const Rrt rrt = rrtStar(cs, s, g);
    const bool ok = r.error == PlanError::Ok;
    ours_success.push_back(ok ? 100.0 : 0.0);
    rrt_success.push_back(rrt.solved ? 100.0 : 0.0);
    if ((a >= 0.0) != ok)
      std::cerr << "disagreement between A* (8-connected) and the decomposition (4-connected) on a query\n";
    if (ok && a > 0.0)
    {
      ours_len.push_back(r.paths[0].length_m);
      astar_len.push_back(a);
      length_ratio_astar.push_back(r.paths[0].length_m / a);
    }
    if (ok && rrt.solved)
      length_ratio_rrt.push_back(r.paths[0].length_m / rrt.length_m);
  }
  const std::string map_note =
      "800 x 800 cells at 0.05 m, 15 % lethal in random 2-12 cell blocks (seed 33), point "
      "robot; " +
      std::to_string(planner.cells().size()) + " cells, " + std::to_string(planner.portals().size()) +
      " portals; queries >= 10 m apart";
  const double astar_median = stats(astar_ms).median;
  nlohmann::json results = nlohmann::json::array();
  results.push_back(entry("decomposition + search (800x800, 15 %)", "ms", total_ms,
                          "8-connected grid A* on the same map (search only, measured in the same run)", astar_median,
                          "<= 20 ms", "fresh planner: setMap + one query; " + map_note));
  results.push_back(entry("search with the decomposition reused", "ms", search_ms, "8-connected grid A*", astar_median,
                          "", "start/goal change only; " + map_note));
  results.push_back(
      entry("search with 3 alternatives (Yen)", "ms", alt_ms, "8-connected grid A*", astar_median, "", map_note));
  results.push_back(entry("setMap: configuration space + decomposition", "ms", build_ms, "8-connected grid A*",
                          astar_median, "", map_note));
  results.push_back(entry("setMap with robot radius 0.27 m (distance transform + decomposition)", "ms", grown_ms,
                          "8-connected grid A*", astar_median, "",
                          "same map; at this radius most of the 15 % map is blocked, so this times the growth step"));
  results.push_back(entry("path length ratio decomposition / grid A*", "ratio", length_ratio_astar,
                          "8-connected grid A* (no corner cutting) length on the same grid = 1", 1.0, "",
                          "per query; median lengths: decomposition " + std::to_string(stats(ours_len).median) +
                              " m, grid A* " + std::to_string(stats(astar_len).median) + " m"));
  results.push_back(entry(
      "path length ratio decomposition / OMPL RRT*", "ratio", length_ratio_rrt,
      "OMPL RRT* (R2, " + std::to_string(static_cast<int>(OMPL_BUDGET_S * 1000.0)) + " ms budget) length = 1", 1.0, "",
      "queries both solved: " + std::to_string(length_ratio_rrt.size()) + " of " + std::to_string(QUERIES)));
  const double rrt_rate = 100.0 * std::count(rrt_success.begin(), rrt_success.end(), 100.0) / rrt_success.size();
  const double ours_rate = 100.0 * std::count(ours_success.begin(), ours_success.end(), 100.0) / ours_success.size();
  results.push_back(
      {{"name", "success rate decomposition vs OMPL RRT*"},
       {"unit", "%"},
       {"repeats", QUERIES},
       {"min", ours_rate},
       {"median", ours_rate},
       {"max", ours_rate},
       {"anchor", "OMPL RRT* R2, " + std::to_string(static_cast<int>(OMPL_BUDGET_S * 1000.0)) + " ms budget"},
       {"anchor_median", rrt_rate},
       {"ratio", rrt_rate > 0.0 ? ours_rate / rrt_rate : 0.0},
       {"target", ""},
       {"note", "RRT* is anytime: it always uses its whole budget"}});
  results.push_back(entry("decomposition + search vs OMPL RRT* budget", "ms", total_ms, "OMPL RRT* time budget [ms]",
                          OMPL_BUDGET_S * 1000.0, "", map_note));
  if (!rover_turn_assist::bench::writeResults("planning", results, cli->output))
    return 1;
  return 0;
}
