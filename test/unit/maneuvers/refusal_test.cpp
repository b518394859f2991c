// Why a goal is refused: the planner tells unseen ground from an obstacle at the goal, the
// checker says what a footprint overlaps, and explainRefusal names the part and the reason.
#include <gtest/gtest.h>

#include "path_invariants.h"
#include "rover_turn_assist/maneuvers/footprint_checker.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/refusal.h"

using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;
using rover_turn_assist::common::OccupancyGrid;

namespace
{
// 6 m x 6 m free, unknown for x >= 4 m, an obstacle block at (1.5..2, 4..4.5) m.
OccupancyGrid testGrid()
{
  OccupancyGrid g = t::freeGrid(6.0, 6.0, 0.05);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 80; cx < g.width; ++cx)
      g.data[static_cast<std::size_t>(cy) * g.width + cx] = OccupancyGrid::UNKNOWN;
  t::fillRect(g, 1.5, 4.0, 2.0, 4.5);
  return g;
}
}  // namespace

TEST(FootprintContact, NamesEveryKindOfCellTheFootprintOverlaps)
{
  const OccupancyGrid g = testGrid();
  const FootprintChecker checker(g, t::roverModel());
  const auto free = checker.contact({1.0, 1.0, 0.0});
  EXPECT_FALSE(free.lethal || free.unknown || free.outside);
  const auto unknown = checker.contact({4.5, 1.0, 0.0});
  EXPECT_TRUE(unknown.unknown);
  EXPECT_FALSE(unknown.lethal || unknown.outside);
  const auto edge = checker.contact({3.8, 1.0, 0.0});  // half on seen, half on unseen ground
  EXPECT_TRUE(edge.unknown);
  EXPECT_FALSE(edge.lethal);
  const auto wall = checker.contact({1.6, 4.2, 0.0});
  EXPECT_TRUE(wall.lethal);
  EXPECT_FALSE(wall.unknown);
  EXPECT_TRUE(checker.contact({5.9, 1.0, 0.0}).outside);
  // contact() agrees with collides() on every kind.
  for (const Pose2 p : {Pose2{1.0, 1.0, 0.0}, Pose2{4.5, 1.0, 0.0}, Pose2{1.6, 4.2, 0.0}, Pose2{5.9, 1.0, 0.0}})
  {
    const auto c = checker.contact(p);
    EXPECT_EQ(checker.collides(p), c.lethal || c.unknown || c.outside) << p.x_m << ", " << p.y_m;
  }
}

TEST(Refusal, GoalOnUnseenGroundIsNotAnObstacle)
{
  ManeuverPlanner planner(t::roverModel(), ManeuverPlannerConfig{});
  planner.setMap(testGrid());
  const Pose2 start{1.0, 1.0, 0.0};
  EXPECT_EQ(planner.plan(Method::Auto, start, {4.5, 1.0, 0.0}, {}).error, PlanError::GoalUnknown);
  EXPECT_EQ(planner.plan(Method::Auto, start, {3.8, 1.0, 0.0}, {}).error, PlanError::GoalUnknown);
  EXPECT_EQ(planner.plan(Method::Auto, start, {1.6, 4.2, 0.0}, {}).error, PlanError::GoalInObstacle);
  // Next to the wall and on unseen ground at once: the obstacle decides.
  OccupancyGrid g = testGrid();
  t::fillRect(g, 3.9, 0.0, 4.1, 6.0);
  planner.setMap(g);
  EXPECT_EQ(planner.plan(Method::Auto, start, {3.8, 1.0, 0.0}, {}).error, PlanError::GoalInObstacle);
  // Where unknown ground is not an obstacle, the goal there can be planned.
  ManeuverPlannerConfig optimistic;
  optimistic.checker.unknown_is_obstacle = false;
  ManeuverPlanner open(t::roverModel(), optimistic);
  open.setMap(testGrid());
  EXPECT_NE(open.plan(Method::Auto, start, {4.5, 1.0, 0.0}, {}).error, PlanError::GoalUnknown);
}

TEST(Refusal, EachErrorNamesThePartAndAReasonInPlainWords)
{
  auto check = [](PlanError e, const std::string& holonomic, RefusedBy part, const std::string& words) {
    const Refusal r = explainRefusal(e, "planner message", holonomic);
    EXPECT_EQ(r.refused_by, part) << toString(e);
    EXPECT_NE(r.reason.find(words), std::string::npos) << r.reason;
    EXPECT_EQ(r.reason.find('\n'), std::string::npos) << "one line";
  };
  check(PlanError::GoalUnknown, "", RefusedBy::GoalFootprint, "not seen yet: request a sweep");
  check(PlanError::GoalInObstacle, "", RefusedBy::GoalFootprint, "obstacle");
  check(PlanError::StartInObstacle, "", RefusedBy::StartFootprint, "where it stands");
  check(PlanError::NoPath, "plan_holonomic: no path", RefusedBy::HolonomicPlanner, "narrower than the rover");
  check(PlanError::NoPath, "", RefusedBy::Customiser, "too tight for every maneuver method");
  check(PlanError::NoMap, "", RefusedBy::Input, "request a sweep");
  check(PlanError::GoalInvalid, "", RefusedBy::Input, "planner message");
  EXPECT_STREQ(toString(RefusedBy::HolonomicPlanner), "holonomic_planner");
}
