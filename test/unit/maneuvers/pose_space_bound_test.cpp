#include "rover_turn_assist/maneuvers/pose_space_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "path_invariants.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Every path the planner returns is at least as long as the bound, which is at least the heading
// mask's: seeded clutter at the customiser's resolutions, random poses.
TEST(PoseSpaceBound, NoPlannedPathIsShorterAndItIsNoLooserThanTheHeadingMask)
{
  const VehicleModel v = test::roverModel();
  std::mt19937 rng(17);
  int compared = 0, tighter = 0;
  for (int map = 0; map < 3; ++map)
  {
    common::OccupancyGrid g = test::freeGrid(6.0, 6.0, map % 2 ? 0.05 : 0.1);
    std::uniform_real_distribution<double> pos(0.0, 6.0), size(0.2, 1.0), yaw(-M_PI, M_PI);
    for (int k = 0; k < 7; ++k)
    {
      const double x = pos(rng), y = pos(rng);
      test::fillRect(g, x, y, x + size(rng), y + size(rng));
    }
    ManeuverPlanner planner(v, ManeuverPlannerConfig{});
    planner.setMap(g);
    const FootprintChecker& checker = planner.checker();
    PoseSpaceBound bound(checker, v);
    const BlockedMask headings = referenceBlockedMask(checker, v, BoundMask::Headings);
    for (int q = 0; q < 3; ++q)
    {
      Pose2 start, goal;
      do
        start = {pos(rng), pos(rng), yaw(rng)};
      while (checker.collides(start));
      do
        goal = {pos(rng), pos(rng), yaw(rng)};
      while (checker.collides(goal));
      const double b = bound.bound(start, goal).length_m;
      const double h = pathLengthLowerBound(headings, checker, v, start, goal).length_m;
      EXPECT_GE(b, h) << "map " << map << " query " << q;
      tighter += b > h + 1e-9;
      const auto r = planner.plan(Method::Auto, start, goal, {{{start.x_m, start.y_m}, {goal.x_m, goal.y_m}}});
      if (r.error != PlanError::Ok)
        continue;
      ++compared;
      EXPECT_EQ(test::pathViolation(r.path, start, goal, g, v), "");
      EXPECT_GE(r.path.lengthM(), b - 2e-3) << "map " << map << " query " << q << ": " << r.message;
    }
  }
  EXPECT_GE(compared, 5);
  EXPECT_GE(tighter, 1);  // the windows did close something somewhere
}

// A 0.7 m corridor turning twice at right angles (0.05 m cells): the rover gets round each corner
// with room to spare on neither side, so the windows there must keep it open.
TEST(PoseSpaceBound, ACorridorTheRoverDrivesStaysOpen)
{
  const VehicleModel v = test::roverModel();
  common::OccupancyGrid g = test::freeGrid(6.0, 6.0, 0.05);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      const bool first = y > 1.0 && y < 1.7 && x > 0.1 && x < 3.7;
      const bool second = x > 3.0 && x < 3.7 && y > 1.0 && y < 5.0;
      const bool third = y > 4.3 && y < 5.0 && x > 3.0 && x < 5.9;
      if (!first && !second && !third)
        g.at(cx, cy) = common::OccupancyGrid::LETHAL;
    }
  ManeuverPlanner planner(v, ManeuverPlannerConfig{});
  planner.setMap(g);
  const Pose2 start{1.2, 1.35, 0.0}, goal{5.0, 4.65, 0.0};
  PoseSpaceBound bound(planner.checker(), v);
  const double b = bound.bound(start, goal).length_m;
  EXPECT_GT(b, 5.5);  // along the corridor, not through a wall
  EXPECT_GT(bound.windowsAnalysed(), 1);
  EXPECT_EQ(
      test::autoPathNoShorterThan(planner, g, start, goal, {{1.2, 1.35}, {3.35, 1.35}, {3.35, 4.65}, {5.0, 4.65}}, b),
      "");
}

TEST(PoseSpaceBound, AWalledOffGoalHasNoFiniteBound)
{
  const VehicleModel v = test::roverModel();
  common::OccupancyGrid g = test::freeGrid(6.0, 3.0, 0.05);
  test::fillRect(g, 2.9, -1.0, 3.1, 4.0);
  const FootprintChecker checker(g, v);
  PoseSpaceBound bound(checker, v);
  EXPECT_TRUE(std::isinf(bound.bound({1.0, 1.5, 0.0}, {5.0, 1.5, 0.0}).length_m));
}

// Windows without start or goal are kept per map: the same query again looks only at the windows
// holding start or goal and gets the same bound, as does a fresh object.
TEST(PoseSpaceBound, KeptWindowsGiveTheSameBound)
{
  const VehicleModel v = test::roverModel();
  common::OccupancyGrid g = test::freeGrid(8.0, 4.0, 0.05);
  test::fillRect(g, 3.0, 1.2, 5.0, 2.8);
  const FootprintChecker checker(g, v);
  const Pose2 start{0.8, 2.0, 0.0}, goal{7.2, 2.0, 0.0};
  PoseSpaceBound kept(checker, v);
  const double first = kept.bound(start, goal).length_m;
  const int windows = kept.windowsAnalysed();
  EXPECT_DOUBLE_EQ(kept.bound(start, goal).length_m, first);
  const int again = kept.windowsAnalysed() - windows;
  EXPECT_GT(again, 0);  // the start's and the goal's windows
  EXPECT_LT(again, windows);
  PoseSpaceBound fresh(checker, v);
  EXPECT_DOUBLE_EQ(fresh.bound(start, goal).length_m, first);
  EXPECT_GT(first, 6.4);  // around the block
}
}  // namespace
}  // namespace rover_turn_assist::maneuvers
