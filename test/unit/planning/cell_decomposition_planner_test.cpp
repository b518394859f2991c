#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "test_helpers.h"

using namespace rover_turn_assist::planning;
using rover_turn_assist::ConfigError;
using rover_turn_assist::DataError;
using rover_turn_assist::common::OccupancyGrid;

namespace
{
// Map from text rows, top row first: '#' lethal, '?' unknown, '.' free.
OccupancyGrid fromRows(const std::vector<std::string>& rows, double res = 0.1)
{
  OccupancyGrid g;
  g.resolution_m = res;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  g.data.resize(static_cast<std::size_t>(g.width) * g.height);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      g.at(c, g.height - 1 - r) = rows[r][c] == '#' ? 100 : rows[r][c] == '?' ? -1 : 0;
  return g;
}

PlannerConfig pointRobot(bool unknown_is_obstacle = true)
{
  PlannerConfig c;
  c.robot_radius_m = 0.0;
  c.unknown_is_obstacle = unknown_is_obstacle;
  return c;
}

const std::vector<std::string> RING = {
    "..........", "..........", "...####...", "...####...", "...####...", "..........", "..........",
};
}  // namespace

TEST(PlannerConfig, RejectsBadValues)
{
  PlannerConfig c;
  c.robot_radius_m = -0.1;
  EXPECT_THROW(validate(c), ConfigError);
  c.robot_radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CellDecompositionPlanner{c}, ConfigError);
  c = PlannerConfig();
  c.lethal_threshold = 0;
  EXPECT_THROW(validate(c), ConfigError);
  c.lethal_threshold = 101;
  EXPECT_THROW(validate(c), ConfigError);
  c.lethal_threshold = 100;
  EXPECT_NO_THROW(validate(c));
}

TEST(Planner, ErrorNamesMatchTheService)
{
  EXPECT_STREQ(toString(PlanError::Ok), "OK");
  EXPECT_STREQ(toString(PlanError::StartInObstacle), "START_IN_OBSTACLE");
  EXPECT_STREQ(toString(PlanError::NoMap), "NO_MAP");
}

TEST(Planner, WithoutMapSaysNoMap)
{
  CellDecompositionPlanner p(pointRobot());
  EXPECT_FALSE(p.hasMap());
  const auto r = p.plan({0, 0}, {1, 1}, 0);
  EXPECT_EQ(r.error, PlanError::NoMap);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.paths.empty());
}

TEST(Planner, RejectsInconsistentMapsAndForgetsTheOldOne)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(RING));
  ASSERT_TRUE(p.hasMap());
  OccupancyGrid zero;
  EXPECT_THROW(p.setMap(zero), DataError);
  EXPECT_FALSE(p.hasMap());
  EXPECT_EQ(p.plan({0.05, 0.05}, {0.15, 0.05}, 0).error, PlanError::NoMap);
  EXPECT_TRUE(p.cells().empty());

  OccupancyGrid short_data = fromRows(RING);
  short_data.data.pop_back();
  EXPECT_THROW(p.setMap(short_data), DataError);
  OccupancyGrid bad_res = fromRows(RING);
  bad_res.resolution_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(p.setMap(bad_res), DataError);
  bad_res.resolution_m = 0.0;
  EXPECT_THROW(p.setMap(bad_res), DataError);
  OccupancyGrid bad_origin = fromRows(RING);
  bad_origin.origin_x_m = std::numeric_limits<double>::infinity();
  EXPECT_THROW(p.setMap(bad_origin), DataError);
  OccupancyGrid negative = fromRows(RING);
  negative.width = -3;
  EXPECT_THROW(p.setMap(negative), DataError);
  EXPECT_FALSE(p.hasMap());
}

TEST(Planner, FreeMapIsOneCellAndAStraightPath)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows({"....", "....", "...."}));
  ASSERT_EQ(p.cells().size(), 1u);
  EXPECT_TRUE(p.portals().empty());
  const auto r = p.plan({0.05, 0.05}, {0.35, 0.25}, 0);
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  ASSERT_EQ(r.paths.size(), 1u);
  ASSERT_EQ(r.paths[0].waypoints.size(), 2u);
  EXPECT_NEAR(r.paths[0].length_m, std::hypot(0.3, 0.2), 1e-12);
  EXPECT_EQ(r.paths[0].cells, std::vector<int>{0});
}

TEST(Planner, DecomposesAroundAnObstacle)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(RING));
  // Rows 0-1 (bottom), the two side pieces of rows 2-4, rows 5-6 (top).
  ASSERT_EQ(p.cells().size(), 4u);
  EXPECT_EQ(p.portals().size(), 4u);
  for (const auto& portal : p.portals())
    EXPECT_TRUE(std::abs(portal.y_m - 0.2) < 1e-12 || std::abs(portal.y_m - 0.5) < 1e-12);
}

TEST(Planner, ReportsBadStartAndGoal)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(RING));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Point2 free_a{0.05, 0.05}, free_b{0.95, 0.65};
  EXPECT_EQ(p.plan({nan, 0.1}, free_b, 0).error, PlanError::StartInvalid);
  EXPECT_EQ(p.plan({std::numeric_limits<double>::infinity(), 0.1}, free_b, 0).error, PlanError::StartInvalid);
  EXPECT_EQ(p.plan(free_a, {0.1, nan}, 0).error, PlanError::GoalInvalid);
  const auto outside = p.plan({-0.01, 0.1}, free_b, 0);
  EXPECT_EQ(outside.error, PlanError::StartInvalid);
  EXPECT_NE(outside.message.find("outside the map"), std::string::npos) << outside.message;
  EXPECT_EQ(p.plan(free_a, {1.0, 0.1}, 0).error, PlanError::GoalInvalid);  // x = width: just outside
  EXPECT_EQ(p.plan(free_a, {0.5, 1e12}, 0).error, PlanError::GoalInvalid);
  const auto blocked = p.plan({0.45, 0.35}, free_b, 0);
  EXPECT_EQ(blocked.error, PlanError::StartInObstacle);
  EXPECT_NE(blocked.message.find("obstacle"), std::string::npos) << blocked.message;
  EXPECT_EQ(p.plan(free_a, {0.45, 0.35}, 0).error, PlanError::GoalInObstacle);
  EXPECT_TRUE(p.plan(free_a, {0.45, 0.35}, 0).paths.empty());
}

TEST(Planner, RobotRadiusAndUnknownPolicy)
{
  const std::vector<std::string> rows = {
      "?.........", "..........", "..........", "....#.....", "..........", "..........",
  };
  PlannerConfig c;
  c.robot_radius_m = 0.1;  // one cell: the 4-neighbours of the obstacle and of the outside are blocked
  CellDecompositionPlanner grown(c);
  grown.setMap(fromRows(rows));
  const auto near = grown.plan({0.35, 0.25}, {0.75, 0.15}, 0);  // (3, 2): left of the obstacle
  EXPECT_EQ(near.error, PlanError::StartInObstacle);
  EXPECT_NE(near.message.find("robot radius"), std::string::npos) << near.message;
  EXPECT_EQ(grown.plan({0.75, 0.15}, {0.05, 0.55}, 0).error, PlanError::GoalInObstacle);  // the unknown cell
  EXPECT_NE(grown.plan({0.75, 0.15}, {0.05, 0.55}, 0).message.find("unknown"), std::string::npos);
  EXPECT_EQ(grown.plan({0.75, 0.15}, {0.25, 0.45}, 0).error, PlanError::Ok);  // (2, 4): clear of everything

  c.unknown_is_obstacle = false;
  CellDecompositionPlanner lenient(c);
  lenient.setMap(fromRows(rows));
  EXPECT_EQ(lenient.plan({0.05, 0.55}, {0.95, 0.05}, 0).error, PlanError::Ok);
}

TEST(Planner, NoPathAcrossAWall)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows({"..#..", "..#..", "..#.."}));
  const auto r = p.plan({0.05, 0.05}, {0.45, 0.25}, 2);
  EXPECT_EQ(r.error, PlanError::NoPath);
  EXPECT_TRUE(r.paths.empty());
  EXPECT_NE(r.message.find("different free regions"), std::string::npos) << r.message;
}

TEST(Planner, DiagonalContactIsNotAPassage)
{
  // Free cells that only touch at a corner are not connected: no collision-free leg joins them.
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows({"#.", ".#"}));
  EXPECT_EQ(p.plan({0.05, 0.05}, {0.15, 0.15}, 0).error, PlanError::NoPath);
}

TEST(Planner, AlternativesGoRoundTheOtherSide)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(RING));
  const Point2 start{0.05, 0.35}, goal{0.95, 0.35};
  const auto r = p.plan(start, goal, 5);
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  // Only two loopless cell sequences exist: below and above the block.
  ASSERT_EQ(r.paths.size(), 2u);
  EXPECT_NE(r.paths[0].cells, r.paths[1].cells);
  EXPECT_LE(r.paths[0].length_m, r.paths[1].length_m + 1e-12);
  for (const auto& path : r.paths)
  {
    EXPECT_EQ(rta_test::collidingLegs(p.configurationSpace(), path), 0);
    EXPECT_EQ(std::set<int>(path.cells.begin(), path.cells.end()).size(), path.cells.size());
    EXPECT_EQ(path.cells.size(), 3u);
  }
  EXPECT_EQ(p.plan(start, goal, 0).paths.size(), 1u);
  EXPECT_EQ(p.plan(start, goal, -4).paths.size(), 1u);  // negative: clamped to none
}

TEST(Planner, HugeAlternativeCountsAreCapped)
{
  std::vector<std::string> rows(9, std::string(21, '.'));
  for (int r = 1; r < 9; r += 2)
    for (int c = 1; c < 21; c += 2)
      rows[r][c] = '#';
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(rows));
  const auto r = p.plan({0.05, 0.05}, {2.05, 0.85}, 1000000);
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  EXPECT_EQ(static_cast<int>(r.paths.size()), 1 + MAX_ALTERNATIVES);
  std::set<std::vector<int>> sequences;
  for (std::size_t i = 0; i < r.paths.size(); ++i)
  {
    EXPECT_TRUE(sequences.insert(r.paths[i].cells).second) << i;
    EXPECT_EQ(rta_test::collidingLegs(p.configurationSpace(), r.paths[i]), 0) << i;
    if (i > 0)
    {
      EXPECT_LE(r.paths[i - 1].length_m, r.paths[i].length_m + 1e-12);
    }
  }
}

TEST(Planner, ReusesTheDecompositionForNewQueries)
{
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(RING));
  const auto* cells_before = p.cells().data();
  const auto a = p.plan({0.05, 0.35}, {0.95, 0.35}, 0);
  const auto b = p.plan({0.95, 0.05}, {0.05, 0.65}, 0);
  ASSERT_EQ(a.error, PlanError::Ok);
  ASSERT_EQ(b.error, PlanError::Ok);
  EXPECT_EQ(p.cells().data(), cells_before);
  const auto again = p.plan({0.05, 0.35}, {0.95, 0.35}, 0);
  EXPECT_DOUBLE_EQ(again.paths[0].length_m, a.paths[0].length_m);
}

TEST(Planner, LegsAlongACellBorderBendInsideTheCell)
{
  // From the left pocket into the bottom cell and up into the right pocket: both portals lie on the
  // top edge of the bottom cell, so the leg between them would graze the block; it bends below it.
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows({".#.", "..."}));
  const auto r = p.plan({0.05, 0.15}, {0.25, 0.15}, 0);
  ASSERT_EQ(r.error, PlanError::Ok);
  ASSERT_EQ(r.paths[0].waypoints.size(), 5u);
  EXPECT_NEAR(r.paths[0].waypoints[2].x_m, 0.15, 1e-12);
  EXPECT_NEAR(r.paths[0].waypoints[2].y_m, 0.05, 1e-12);
  EXPECT_EQ(rta_test::collidingLegs(p.configurationSpace(), r.paths[0]), 0);
}

TEST(Planner, PathsAreShortenedWithinTheirCellSequence)
{
  // A wall with a gap at x in [1.5, 2.0] m: the path hugs the gap's near corner (kept half a grid
  // cell away from it) instead of visiting portal midpoints.
  std::vector<std::string> rows(10, std::string(20, '.'));
  for (int c = 0; c < 15; ++c)
    rows[4][c] = '#';  // text row 4 from the top is grid row 5: y in [0.5, 0.6)
  CellDecompositionPlanner p(pointRobot());
  p.setMap(fromRows(rows));
  const auto r = p.plan({0.05, 0.05}, {0.05, 0.95}, 0);
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  const auto& w = r.paths[0].waypoints;
  ASSERT_EQ(w.size(), 4u);
  EXPECT_NEAR(w[1].x_m, 1.55, 1e-9);
  EXPECT_NEAR(w[1].y_m, 0.5, 1e-9);
  EXPECT_NEAR(w[2].x_m, 1.55, 1e-9);
  EXPECT_NEAR(w[2].y_m, 0.6, 1e-9);
  EXPECT_NEAR(r.paths[0].length_m, std::hypot(1.5, 0.45) + 0.1 + std::hypot(1.5, 0.35), 1e-9);
  EXPECT_EQ(rta_test::collidingLegs(p.configurationSpace(), r.paths[0]), 0);
}
