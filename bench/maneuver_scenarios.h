#pragma once
/// @file The maneuver benchmarks' queries: rover_sim's corridor U-turn, Moving AI scenarios on the
/// shared street maps, and the holonomic paths as the customiser gets them. (bench_maneuvers.cpp
/// holds the same pieces in its own file; it can include this header instead.)
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"

namespace rover_turn_assist::bench
{
constexpr double STREET_RESOLUTION_M = 0.1;  // test/data/bench_maps/README.md
constexpr int STREET_SCENARIOS_PER_MAP = 8;
constexpr int HOLONOMIC_ALTERNATIVES = 3;

struct ManeuverQuery
{
  std::string map;
  maneuvers::Pose2 start, goal;
};

struct ManeuverCase
{
  std::string name;
  common::OccupancyGrid grid;
  std::vector<ManeuverQuery> queries;
};

/// The holonomic planner as the customiser's launch file configures it (obstacles grown by the
/// rover's half width).
inline std::unique_ptr<planning::CellDecompositionPlanner> holonomicPlanner(const maneuvers::VehicleModel& v,
                                                                            const common::OccupancyGrid& grid)
{
  planning::PlannerConfig config;
  config.robot_radius_m = v.footprint_half_width_m;
  auto planner = std::make_unique<planning::CellDecompositionPlanner>(config);
  planner->setMap(grid);
  return planner;
}

/// The holonomic paths as the customiser and plan_tool get them: planned between the footprint
/// centres (the planner's disc stands for the body), ends moved back to base_link.
inline std::vector<maneuvers::Waypoints> customiserHolonomicPaths(planning::CellDecompositionPlanner& holonomic,
                                                                  const maneuvers::VehicleModel& v,
                                                                  const maneuvers::Pose2& start,
                                                                  const maneuvers::Pose2& goal)
{
  const auto hs = maneuvers::holonomicPoint(v, start), hg = maneuvers::holonomicPoint(v, goal);
  std::vector<maneuvers::Waypoints> paths;
  for (const auto& p : holonomic.plan({hs.x_m, hs.y_m}, {hg.x_m, hg.y_m}, HOLONOMIC_ALTERNATIVES).paths)
  {
    maneuvers::Waypoints w;
    for (const auto& pt : p.waypoints)
      w.push_back({pt.x_m, pt.y_m});
    paths.push_back(maneuvers::toBaseLinkWaypoints(w, start, goal));
  }
  return paths;
}

/// Up to `count` scenarios spread over the file (every k-th from its second quarter on) whose start
/// and goal footprints fit; the start faces the goal and the goal heading is the same.
inline std::vector<ManeuverQuery> streetScenarios(const common::OccupancyGrid& grid,
                                                  const maneuvers::FootprintChecker& checker,
                                                  const std::vector<planning::MovingAiScenario>& scen,
                                                  const std::string& name, int count)
{
  std::vector<ManeuverQuery> out;
  const std::size_t stride = std::max<std::size_t>(1, scen.size() / (4 * count));
  for (std::size_t i = scen.size() / 4; i < scen.size() && static_cast<int>(out.size()) < count; i += stride)
  {
    const auto s = planning::movingAiCellCentre(grid, scen[i].start_col, scen[i].start_row);
    const auto g = planning::movingAiCellCentre(grid, scen[i].goal_col, scen[i].goal_row);
    const double yaw = std::atan2(g.y_m - s.y_m, g.x_m - s.x_m);
    const ManeuverQuery q{name, {s.x_m, s.y_m, yaw}, {g.x_m, g.y_m, yaw}};
    if (!checker.collides(q.start) && !checker.collides(q.goal))
      out.push_back(q);
  }
  return out;
}

/// corridor_turn's U-turn (0.05 m per cell) and STREET_SCENARIOS_PER_MAP scenarios on each of
/// Berlin_0_256 and Boston_2_512 at STREET_RESOLUTION_M.
inline std::vector<ManeuverCase> streetCases(const maneuvers::VehicleModel& v, const std::string& source_dir,
                                             const std::string& bench_maps_dir)
{
  std::vector<ManeuverCase> cases;
  ManeuverCase corridor{"corridor_turn @0.05 m",
                        planning::loadMapServerMap(source_dir + "/test/data/maneuvers/corridor_turn.yaml"), {}};
  corridor.queries.push_back({corridor.name, {1.0, 0.0, 0.0}, {1.0, 0.0, M_PI}});
  cases.push_back(corridor);
  for (const char* name : {"Berlin_0_256", "Boston_2_512"})
  {
    const std::string base = bench_maps_dir + "/" + name + ".map";
    ManeuverCase c{std::string(name) + " @0.1 m", planning::loadMovingAiMap(base, STREET_RESOLUTION_M), {}};
    const maneuvers::FootprintChecker checker(c.grid, v);
    c.queries = streetScenarios(c.grid, checker, planning::loadMovingAiScenarios(base + ".scen"), c.name,
                                STREET_SCENARIOS_PER_MAP);
    cases.push_back(c);
  }
  return cases;
}
}  // namespace rover_turn_assist::bench
