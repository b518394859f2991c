// Properties of every result on the shared benchmark maps (0.1 m per cell), with the real
// holonomic planner supplying the waypoints.
#include <gtest/gtest.h>

#include <cmath>

#include "path_invariants.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;

class BenchMaps : public ::testing::TestWithParam<const char*>
{
};

TEST_P(BenchMaps, EveryResultSatisfiesTheInvariants)
{
  const std::string base = std::string(RTA_BENCH_MAPS_DIR) + "/" + GetParam() + ".map";
  const auto grid = planning::loadMovingAiMap(base, 0.1);
  const auto scenarios = planning::loadMovingAiScenarios(base + ".scen");
  const VehicleModel v = t::roverModel();
  ManeuverPlanner planner(v, ManeuverPlannerConfig{});
  planner.setMap(grid);
  planning::PlannerConfig hc;
  hc.robot_radius_m = v.footprint_half_width_m;
  planning::CellDecompositionPlanner holonomic(hc);
  holonomic.setMap(grid);
  int checked = 0, solved = 0, auto_solved = 0;
  for (std::size_t i = 0; i < scenarios.size() && checked < 6; i += scenarios.size() / 40 + 1)
  {
    const auto s = planning::movingAiCellCentre(grid, scenarios[i].start_col, scenarios[i].start_row);
    const auto g = planning::movingAiCellCentre(grid, scenarios[i].goal_col, scenarios[i].goal_row);
    // Reversed goal heading: the rover has to turn somewhere.
    const double yaw = std::atan2(g.y_m - s.y_m, g.x_m - s.x_m);
    const Pose2 start{s.x_m, s.y_m, yaw}, goal{g.x_m, g.y_m, yaw + M_PI};
    if (planner.checker().collides(start) || planner.checker().collides(goal))
      continue;
    ++checked;
    const auto h = holonomic.plan(s, g, 2);
    std::vector<Waypoints> paths;
    for (const auto& p : h.paths)
    {
      Waypoints w;
      for (const auto& q : p.waypoints)
        w.push_back({q.x_m, q.y_m});
      paths.push_back(w);
    }
    for (Method m : {Method::SixAtomic, Method::SevenAtomic, Method::Smooth, Method::ReedsShepp, Method::Auto})
    {
      const auto r = planner.plan(m, start, goal, paths);
      if (r.error != ManeuverError::Ok)
      {
        EXPECT_EQ(r.error, ManeuverError::NoPath);
        EXPECT_FALSE(r.message.empty());
        continue;
      }
      ++solved;
      auto_solved += m == Method::Auto;
      EXPECT_EQ(t::pathViolation(r.path, start, goal, grid, v), "") << GetParam() << " scenario " << i << " "
                                                                     << toString(m);
    }
  }
  EXPECT_GE(checked, 4);
  EXPECT_GT(solved, 0);
  EXPECT_GE(2 * auto_solved, checked);  // the streets are narrow at 0.1 m per cell, but not that narrow
}

INSTANTIATE_TEST_SUITE_P(SharedMaps, BenchMaps, ::testing::Values("Berlin_0_256", "Boston_2_512"));

// Boston_2_512, a drive along a street with two bends (a bench scenario): Jiang's transfers leave
// one reversal at a bend; searching the stretch around it again finds the forward swing OMPL's
// BIT* also finds (0 cusps), and a shorter path.
TEST(BenchMapsCusps, ABendNeedsNoReversal)
{
  const std::string base = std::string(RTA_BENCH_MAPS_DIR) + "/Boston_2_512.map";
  const auto grid = planning::loadMovingAiMap(base, 0.1);
  const VehicleModel v = t::roverModel();
  ManeuverPlanner planner(v, ManeuverPlannerConfig{});
  planner.setMap(grid);
  planning::PlannerConfig hc;
  hc.robot_radius_m = v.footprint_half_width_m;
  planning::CellDecompositionPlanner holonomic(hc);
  holonomic.setMap(grid);
  const double yaw = std::atan2(27.75 - 46.05, 9.85 - 20.55);
  const Pose2 start{20.55, 46.05, yaw}, goal{9.85, 27.75, yaw};
  const Point2d hs = holonomicPoint(v, start), hg = holonomicPoint(v, goal);
  const auto h = holonomic.plan({hs.x_m, hs.y_m}, {hg.x_m, hg.y_m}, 3);
  std::vector<Waypoints> paths;
  for (const auto& p : h.paths)
  {
    Waypoints w;
    for (const auto& q : p.waypoints)
      w.push_back({q.x_m, q.y_m});
    paths.push_back(toBaseLinkWaypoints(w, start, goal));
  }
  ASSERT_FALSE(paths.empty());
  const auto r = planner.plan(Method::Smooth, start, goal, paths);
  ASSERT_EQ(r.error, ManeuverError::Ok) << r.message;
  EXPECT_EQ(t::pathViolation(r.path, start, goal, grid, v), "");
  EXPECT_EQ(r.path.cusps(), 0) << r.message;
  EXPECT_LT(r.path.lengthM(), 24.9);  // 24.93 m with the reversal
}
