#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "path_invariants.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;
using rover_turn_assist::common::OccupancyGrid;
using rover_turn_assist::maneuvers::test::fillRect;

namespace
{
const Method ALL_METHODS[] = {Method::Turn,   Method::Shift,   Method::SixAtomic,  Method::SevenAtomic,
                              Method::Smooth, Method::Lattice, Method::ReedsShepp, Method::Auto};

ManeuverPlanner makePlanner(const OccupancyGrid& grid)
{
  ManeuverPlanner p(t::roverModel(), ManeuverPlannerConfig{});
  p.setMap(grid);
  return p;
}

// Plans and checks the invariants of every successful result.
ManeuverResult planChecked(const ManeuverPlanner& planner, const OccupancyGrid& grid, Method m, const Pose2& start,
                           const Pose2& goal, const std::vector<Waypoints>& paths)
{
  ManeuverResult r = planner.plan(m, start, goal, paths);
  if (r.error == PlanError::Ok)
  {
    EXPECT_NE(r.method, Method::Auto);
    EXPECT_EQ(t::pathViolation(r.path, start, goal, grid, planner.vehicle()), "") << toString(m) << ": " << r.message;
    EXPECT_NEAR(r.metrics.length_m, r.path.lengthM(), 1e-12);
    EXPECT_EQ(r.metrics.cusps, r.path.cusps());
    EXPECT_GE(r.metrics.min_clearance_m, 0.0);
  }
  else
  {
    EXPECT_FALSE(r.message.empty());
  }
  return r;
}
}  // namespace

TEST(ManeuverPlanner, MethodNamesRoundTrip)
{
  for (Method m : ALL_METHODS)
  {
    Method parsed;
    ASSERT_TRUE(parseMethod(toString(m), parsed));
    EXPECT_EQ(parsed, m);
  }
  Method m;
  EXPECT_FALSE(parseMethod("dubins", m));
}

TEST(ManeuverPlanner, RejectsBadConfiguration)
{
  ManeuverPlannerConfig c;
  c.max_turn_pieces = 0;
  EXPECT_THROW(ManeuverPlanner(t::roverModel(), c), rover_turn_assist::ConfigError);
  EXPECT_THROW(ManeuverPlanner(VehicleModel{}, ManeuverPlannerConfig{}), rover_turn_assist::ConfigError);
}

TEST(ManeuverPlanner, BadInputNamesTheReason)
{
  ManeuverPlanner none(t::roverModel(), ManeuverPlannerConfig{});
  EXPECT_EQ(none.plan(Method::Auto, {1, 1, 0}, {2, 2, 0}, {}).error, PlanError::NoMap);

  OccupancyGrid g = t::freeGrid(6.0, 6.0, 0.05);
  fillRect(g, 4.0, 4.0, 4.5, 4.5);
  const auto planner = makePlanner(g);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner.plan(Method::Auto, {nan, 1, 0}, {2, 2, 0}, {}).error, PlanError::StartInvalid);
  EXPECT_EQ(planner.plan(Method::Auto, {2, 2, 0}, {2, 2, nan}, {}).error, PlanError::GoalInvalid);
  const auto outside = planner.plan(Method::Auto, {2, 2, 0}, {9, 2, 0}, {});
  EXPECT_EQ(outside.error, PlanError::GoalInvalid);
  EXPECT_NE(outside.message.find("outside"), std::string::npos);
  EXPECT_EQ(planner.plan(Method::Auto, {4.2, 4.2, 0}, {2, 2, 0}, {}).error, PlanError::StartInObstacle);
  EXPECT_EQ(planner.plan(Method::Smooth, {2, 2, 0}, {4.0, 3.8, 0}, {}).error, PlanError::GoalInObstacle);
  const auto no_wp = planner.plan(Method::SevenAtomic, {2, 2, 0}, {3, 2, 0}, {});
  EXPECT_EQ(no_wp.error, PlanError::NoPath);
  EXPECT_NE(no_wp.message.find("holonomic"), std::string::npos);
  const auto turn_far = planner.plan(Method::Turn, {2, 2, 0}, {3, 2, 0}, {});
  EXPECT_EQ(turn_far.error, PlanError::NoPath);
  EXPECT_NE(turn_far.message.find("start position"), std::string::npos);
}

TEST(ManeuverPlanner, UnreachableGoalIsNoPath)
{
  OccupancyGrid g = t::freeGrid(8.0, 4.0, 0.05);
  fillRect(g, 3.9, 0.0, 4.1, 4.0);  // a wall across the map
  const auto planner = makePlanner(g);
  for (Method m : ALL_METHODS)
  {
    const auto r = planChecked(planner, g, m, {2, 2, 0}, {6, 2, 0}, {{{2, 2}, {6, 2}}});
    EXPECT_EQ(r.error, PlanError::NoPath) << toString(m);
  }
}

TEST(ManeuverPlanner, TurnAndShiftOnOpenGround)
{
  const OccupancyGrid g = t::freeGrid(6.0, 6.0, 0.05);
  const auto planner = makePlanner(g);
  const Pose2 start{3, 3, 0.4};
  const auto turn = planChecked(planner, g, Method::Turn, start, {3, 3, 0.4 + 2.0}, {});
  ASSERT_EQ(turn.error, PlanError::Ok);
  EXPECT_EQ(turn.path.cusps(), 2);  // room for the single 3-segment maneuver
  const auto shift =
      planChecked(planner, g, Method::Shift, start, {3.0 - 0.4 * std::sin(0.4), 3.0 + 0.4 * std::cos(0.4), 0.4}, {});
  ASSERT_EQ(shift.error, PlanError::Ok);
  EXPECT_EQ(shift.path.cusps(), 2);
  EXPECT_EQ(planner.plan(Method::Shift, start, {3.5, 3, 1.0}, {}).error, PlanError::NoPath);
}

TEST(ManeuverPlanner, SevenAtomicAndLatticeReverseTheHeadingInTheCorridor)
{
  const OccupancyGrid g = t::corridorGrid();
  const auto planner = makePlanner(g);
  const Pose2 start = t::corridorStart();
  const Pose2 goal{start.x_m, start.y_m, start.yaw_rad + M_PI};
  const std::vector<Waypoints> holonomic{{{start.x_m, start.y_m}, {goal.x_m, goal.y_m}}};
  // The direct Reeds-Shepp curve needs about 2 rho of width: it must not fit.
  EXPECT_FALSE(
      planner.checker().pathFree(reedsSheppPath(planner.vehicle(), start, goal, planner.vehicle().min_radius_m)));
  for (Method m : {Method::SevenAtomic, Method::Lattice, Method::Auto})
  {
    const auto r = planChecked(planner, g, m, start, goal, holonomic);
    EXPECT_EQ(r.error, PlanError::Ok) << toString(m) << ": " << r.message;
    EXPECT_GT(r.path.cusps(), 2) << toString(m);  // a multi-point turn
  }
}

TEST(ManeuverPlanner, EveryMethodFollowsAnLShapedRoute)
{
  OccupancyGrid g = t::freeGrid(8.0, 8.0, 0.05);
  fillRect(g, 0.0, 2.5, 5.5, 8.0);  // free: the bottom band and the right column
  const auto planner = makePlanner(g);
  const Pose2 start{1.0, 1.2, 0.0}, goal{6.8, 6.5, M_PI / 2};
  const std::vector<Waypoints> holonomic{{{1.0, 1.2}, {6.7, 1.2}, {6.8, 6.5}}};
  for (Method m :
       {Method::SixAtomic, Method::SevenAtomic, Method::Smooth, Method::Lattice, Method::ReedsShepp, Method::Auto})
  {
    const auto r = planChecked(planner, g, m, start, goal, holonomic);
    EXPECT_EQ(r.error, PlanError::Ok) << toString(m) << ": " << r.message;
  }
  // auto is never worse than a method it could have picked.
  const double penalty = planner.vehicle().limits.cusp_penalty_m;
  const auto best = planner.plan(Method::Auto, start, goal, holonomic);
  for (Method m : {Method::SixAtomic, Method::SevenAtomic, Method::Lattice, Method::ReedsShepp})
  {
    const auto r = planner.plan(m, start, goal, holonomic);
    if (r.error == PlanError::Ok)
    {
      EXPECT_LE(best.path.lengthM() + penalty * best.path.cusps(), r.path.lengthM() + penalty * r.path.cusps() + 1e-9);
    }
  }
}

TEST(ManeuverPlanner, AtomicMethodsTurnWhereThereIsRoom)
{
  // 1 m streets (too narrow to turn on the spot) meeting at a 2 x 2 m square. The first leg needs a
  // turn the street has no room for at the start: the rover must drive into the square to turn.
  OccupancyGrid g = t::freeGrid(8.0, 8.0, 0.05);
  fillRect(g, 0.0, 0.0, 4.5, 1.0);
  fillRect(g, 0.0, 2.0, 4.5, 8.0);
  fillRect(g, 4.5, 0.0, 6.5, 0.5);
  fillRect(g, 4.5, 2.5, 5.0, 8.0);
  fillRect(g, 6.0, 2.5, 8.0, 8.0);
  fillRect(g, 6.5, 0.0, 8.0, 2.5);
  const auto planner = makePlanner(g);
  const Pose2 start{3.8, 1.25, 0.0}, goal{5.5, 7.0, M_PI / 2};
  const std::vector<Waypoints> holonomic{{{3.8, 1.25}, {4.6, 1.78}, {5.22, 2.28}, {5.5, 7.0}}};
  const auto r = planChecked(planner, g, Method::SevenAtomic, start, goal, holonomic);
  EXPECT_EQ(r.error, PlanError::Ok) << r.message;
  // A U-turn in the street: both methods turn in the square, on the goal's line, then drive to the goal.
  const Pose2 from{1.5, 1.5, 0.0}, back{4.0, 1.5, M_PI};
  for (Method m : {Method::SixAtomic, Method::SevenAtomic})
  {
    const auto u = planChecked(planner, g, m, from, back, {{{1.5, 1.5}, {4.0, 1.5}}});
    EXPECT_EQ(u.error, PlanError::Ok) << toString(m) << ": " << u.message;
  }
}

TEST(ManeuverPlanner, LatticeRetriesOnTheNextShortestPath)
{
  OccupancyGrid g = t::freeGrid(10.0, 6.0, 0.05);
  fillRect(g, 4.0, 0.0, 6.0, 2.8);  // a block with a 0.3 m slit above it
  fillRect(g, 4.0, 3.1, 6.0, 4.2);  // and a wide passage above that
  const auto planner = makePlanner(g);
  const Pose2 start{1.5, 3.0, 0.0}, goal{8.5, 3.0, 0.0};
  const Waypoints through_slit{{1.5, 3.0}, {4.0, 2.95}, {6.0, 2.95}, {8.5, 3.0}};
  const Waypoints around{{1.5, 3.0}, {3.8, 5.1}, {6.2, 5.1}, {8.5, 3.0}};
  const auto r = planChecked(planner, g, Method::Lattice, start, goal, {through_slit, around});
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  EXPECT_NE(r.message.find("holonomic path 2/2"), std::string::npos) << r.message;
  ASSERT_EQ(r.holonomic.size(), around.size());
  const auto only_slit = planner.plan(Method::Lattice, start, goal, {through_slit});
  EXPECT_EQ(only_slit.error, PlanError::NoPath);
  EXPECT_EQ(only_slit.message.rfind("lattice: local free space", 0), 0u) << only_slit.message;
}

TEST(ManeuverPlanner, PropertiesOnSeededRandomMaps)
{
  std::mt19937 rng(2026);
  int solved = 0;
  for (int map = 0; map < 12; ++map)
  {
    OccupancyGrid g = t::freeGrid(8.0, 8.0, 0.05);
    std::uniform_real_distribution<double> pos(0.0, 8.0), size(0.2, 1.2);
    for (int k = 0; k < 8; ++k)
    {
      const double x = pos(rng), y = pos(rng);
      fillRect(g, x, y, x + size(rng), y + size(rng));
    }
    const auto planner = makePlanner(g);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (int q = 0; q < 4; ++q)
    {
      Pose2 start, goal;
      do
        start = {pos(rng), pos(rng), yaw(rng)};
      while (planner.checker().collides(start));
      do
        goal = {pos(rng), pos(rng), yaw(rng)};
      while (planner.checker().collides(goal));
      const std::vector<Waypoints> holonomic{{{start.x_m, start.y_m}, {goal.x_m, goal.y_m}}};
      for (Method m :
           {Method::SixAtomic, Method::SevenAtomic, Method::Smooth, Method::Lattice, Method::ReedsShepp, Method::Auto})
        solved += planChecked(planner, g, m, start, goal, holonomic).error == PlanError::Ok;
    }
  }
  EXPECT_GT(solved, 40);  // most queries solve, so the invariants were exercised
}

TEST(HolonomicPoint, IsTheFootprintCentreAndTheWaypointsEndAtBaseLink)
{
  const VehicleModel v = t::roverModel();
  const double ahead = 0.5 * (v.footprint_min_x_m + v.footprint_max_x_m);
  ASSERT_GT(ahead, 0.1);  // Outdoor Merlin's body lies ahead of its rear axle
  const Point2 p = holonomicPoint(v, {1.0, 2.0, M_PI / 2});
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 2.0 + ahead, 1e-12);

  const Pose2 start{0.0, 0.0, 0.0}, goal{1.0, 0.0, M_PI};
  const Waypoints w = toBaseLinkWaypoints({holonomicPoint(v, start), {0.6, 0.3}, holonomicPoint(v, goal)}, start, goal);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w.front().x_m, 0.0);
  EXPECT_DOUBLE_EQ(w[1].y_m, 0.3);
  EXPECT_DOUBLE_EQ(w.back().x_m, 1.0);
  EXPECT_THROW(toBaseLinkWaypoints({{0.0, 0.0}}, start, goal), rover_turn_assist::DataError);
}
