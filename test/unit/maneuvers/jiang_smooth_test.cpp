#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "path_invariants.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/jiang_smooth.h"

using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;
using rover_turn_assist::common::OccupancyGrid;
using rover_turn_assist::maneuvers::test::fillRect;

namespace
{
std::vector<TransferKind> kinds(const JiangResult& r)
{
  std::vector<TransferKind> k;
  for (const auto& tr : r.report.transfers)
    k.push_back(tr.kind);
  return k;
}

// The report in words, for failure messages.
std::string describe(const JiangResult& r)
{
  std::ostringstream d;
  d << r.message << "\n";
  for (const auto& c : r.report.configurations)
    d << "  q (" << c.pose.x_m << ", " << c.pose.y_m << ", " << c.pose.yaw_rad << ") s " << c.path_s_m << " D "
      << c.d_min_m << " steering " << c.steering_rad << "\n";
  for (const auto& tr : r.report.transfers)
    d << "  " << tr.from << " -> " << tr.to << " " << toString(tr.kind) << " steering " << tr.steering_rad << " length "
      << tr.length_m << " cusps " << tr.cusps << "\n";
  return d.str();
}

int countKind(const JiangResult& r, TransferKind kind)
{
  int n = 0;
  for (const auto& tr : r.report.transfers)
    n += tr.kind == kind;
  return n;
}

// Runs the method and checks every invariant of a returned path and of its report.
JiangResult smoothChecked(const OccupancyGrid& g, const Pose2& start, const Pose2& goal,
                          const std::vector<Waypoints>& paths)
{
  const VehicleModel v = t::roverModel();
  const FootprintChecker checker(g, v);
  JiangResult r = jiangSmoothAlternatives(v, checker, start, goal, paths);
  if (!r.ok)
    return r;
  EXPECT_EQ(t::pathViolation(r.path, start, goal, g, v), "") << r.message;
  const auto& q = r.report.configurations;
  EXPECT_EQ(r.report.transfers.size() + 1, q.size());
  double length = 0.0;
  for (std::size_t i = 0; i < r.report.transfers.size(); ++i)
  {
    const auto& tr = r.report.transfers[i];
    EXPECT_EQ(tr.from, i);
    EXPECT_EQ(tr.to, i + 1);
    EXPECT_GT(tr.steering_rad, 0.0);
    EXPECT_LE(tr.steering_rad, v.max_steering_rad + 1e-12);
    if (tr.cusps > 0)
    {
      EXPECT_EQ(tr.kind, TransferKind::Reversal);
    }
    length += tr.length_m;
  }
  EXPECT_NEAR(length, r.path.lengthM(), 1e-9);
  for (const auto& c : q)
  {
    EXPECT_LE(c.steering_rad, v.max_steering_rad + 1e-12);
    EXPECT_FALSE(checker.collides(c.pose));
  }
  EXPECT_NEAR(q.front().pose.x_m, start.x_m, 1e-12);
  EXPECT_NEAR(q.back().pose.x_m, goal.x_m, 1e-12);
  return r;
}

// The rover's footprint on a rectangle's boundary, turning about (0, R): outer and inner radius.
double sampledSweptWidth(const VehicleModel& v, double steering)
{
  const double r = v.wheelbase_m / std::tan(steering);
  double outer = 0.0, inner = 1e9;
  const int n = 2000;
  for (int i = 0; i <= n; ++i)
  {
    const double x = v.footprint_min_x_m + (v.footprint_max_x_m - v.footprint_min_x_m) * i / n;
    for (double y : {-v.footprint_half_width_m, v.footprint_half_width_m})
    {
      outer = std::max(outer, std::hypot(x, r - y));
      inner = std::min(inner, std::hypot(x, r - y));
    }
  }
  return outer - inner;
}
}  // namespace

TEST(JiangSmooth, TransferKindNames)
{
  EXPECT_STREQ(toString(TransferKind::Direct), "direct");
  EXPECT_STREQ(toString(TransferKind::Indirect), "indirect");
  EXPECT_STREQ(toString(TransferKind::Reversal), "reversal");
}

TEST(JiangSmooth, SweptWidthIsTheAnnulusTheFootprintSweeps)
{
  const VehicleModel v = t::roverModel();
  EXPECT_DOUBLE_EQ(sweptWidthM(v, 0.0), 2.0 * v.footprint_half_width_m);
  for (double a = 0.05; a <= v.max_steering_rad; a += 0.05)
    EXPECT_NEAR(sweptWidthM(v, a), sampledSweptWidth(v, a), 1e-4) << a;
  // The thesis' form (eq. 4.4 as corrected in docs/maneuvers.md): a body of half-length a_h centred
  // on the wheelbase's midpoint.
  VehicleModel c = v;
  const double a_h = 0.6;
  c.footprint_min_x_m = 0.5 * v.wheelbase_m - a_h;
  c.footprint_max_x_m = 0.5 * v.wheelbase_m + a_h;
  const double b = c.footprint_half_width_m, l = c.wheelbase_m;
  for (double a = 0.1; a <= c.max_steering_rad; a += 0.1)
  {
    const double thesis = std::hypot(a_h + l / 2.0, b + l / std::tan(a)) - (l / std::tan(a) - b);
    EXPECT_NEAR(sweptWidthM(c, a), thesis, 1e-12);
  }
}

TEST(JiangSmooth, LargestSteeringIsTheBoundOfTheInequality)
{
  const VehicleModel v = t::roverModel();
  const double b2 = 2.0 * v.footprint_half_width_m;
  EXPECT_LT(largestSteeringRad(v, b2), 0.0);
  EXPECT_LT(largestSteeringRad(v, b2 - 0.1), 0.0);
  EXPECT_DOUBLE_EQ(largestSteeringRad(v, sweptWidthM(v, v.max_steering_rad) + 0.01), v.max_steering_rad);
  int limited = 0;
  for (double d = b2 + 0.01; d < sweptWidthM(v, v.max_steering_rad) + 0.2; d += 0.01)
  {
    const double a = largestSteeringRad(v, d);
    ASSERT_GT(a, 0.0) << d;
    ASSERT_LE(a, v.max_steering_rad);
    EXPECT_LT(sweptWidthM(v, a), d) << d;  // D_min - w_s(alpha) > 0 holds ...
    if (a < v.max_steering_rad)
    {
      ++limited;
      EXPECT_GE(sweptWidthM(v, a * (1.0 + 1e-6)), d) << d;  // ... and a larger angle breaks it
    }
  }
  EXPECT_GT(limited, 5);
}

TEST(JiangSmooth, FreeWidthIsTheGapAcrossThePath)
{
  OccupancyGrid g = t::freeGrid(6.0, 4.0, 0.05);
  fillRect(g, 0.0, 0.0, 6.0, 1.0);  // walls: faces at y = 1.0 (cell edge) and y = 2.5
  fillRect(g, 0.0, 2.5, 6.0, 4.0);
  const FootprintChecker checker(g, t::roverModel());
  EXPECT_NEAR(freeWidthM(checker, 3.0, 1.8, 0.0, 1.0, 10.0, 0.025), 1.5, 0.05);
  EXPECT_NEAR(freeWidthM(checker, 3.0, 1.8, 0.0, 1.0, 0.4, 0.025), 0.8, 1e-12);  // capped on each side
}

TEST(JiangSmooth, ForwardTransfersAreTheShortestDubinsWords)
{
  const VehicleModel v = t::roverModel();
  const OccupancyGrid g = t::freeGrid(40.0, 40.0, 0.1);
  const FootprintChecker checker(g, v);
  auto space = std::make_shared<ompl::base::DubinsStateSpace>(v.min_radius_m);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> pos(17.0, 23.0), yaw(-M_PI, M_PI);
  for (int i = 0; i < 200; ++i)
  {
    const Pose2 a{pos(rng), pos(rng), yaw(rng)}, b{pos(rng), pos(rng), yaw(rng)};
    const Path p = forwardTransfer(v, checker, a, b, v.min_radius_m);
    ASSERT_FALSE(p.empty());
    ompl::base::ScopedState<ompl::base::DubinsStateSpace> sa(space), sb(space);
    sa->setXY(a.x_m, a.y_m);
    sa->setYaw(a.yaw_rad);
    sb->setXY(b.x_m, b.y_m);
    sb->setYaw(b.yaw_rad);
    EXPECT_NEAR(p.lengthM(), space->distance(sa.get(), sb.get()), 1e-6) << i;
    EXPECT_EQ(p.cusps(), 0);
    EXPECT_LE(p.maxAbsCurvature1pm(), v.maxCurvature1pm() + 1e-12);
    EXPECT_NEAR(p.endPose().x_m, b.x_m, 1e-6);
    EXPECT_NEAR(p.endPose().y_m, b.y_m, 1e-6);
    EXPECT_NEAR(wrapAngle(p.endPose().yaw_rad - b.yaw_rad), 0.0, 1e-6);
  }
}

TEST(JiangSmooth, GentleBendIsDirect)
{
  const OccupancyGrid g = t::freeGrid(10.0, 6.0, 0.05);
  const double bend = std::atan2(1.5, 4.0);
  const Pose2 start{1.0, 2.0, 0.0}, goal{9.0, 3.5, bend};
  const auto r = smoothChecked(g, start, goal, {{{1.0, 2.0}, {5.0, 2.0}, {9.0, 3.5}}});
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_GE(r.report.transfers.size(), 1u);
  for (TransferKind k : kinds(r))
    EXPECT_EQ(k, TransferKind::Direct);
  EXPECT_EQ(r.path.cusps(), 0);
}

TEST(JiangSmooth, SBendIsIndirect)
{
  // A lane change: start and goal face along x, the holonomic leg runs diagonally between them.
  const OccupancyGrid g = t::freeGrid(8.0, 5.0, 0.05);
  const Pose2 start{1.0, 2.0, 0.0}, goal{5.0, 2.8, 0.0};
  const auto r = smoothChecked(g, start, goal, {{{1.0, 2.0}, {5.0, 2.8}}});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(kinds(r), std::vector<TransferKind>{TransferKind::Indirect});
  EXPECT_EQ(r.path.cusps(), 0);
}

TEST(JiangSmooth, DeadEndIsReversal)
{
  // rover_sim's corridor_turn: 1.3 m wide, closed ahead of the rover; turn round where it stands.
  const OccupancyGrid g = t::corridorGrid();
  const Pose2 start = t::corridorStart();
  const Pose2 goal{start.x_m, start.y_m, start.yaw_rad + M_PI};
  const auto r = smoothChecked(g, start, goal, {{{start.x_m, start.y_m}, {goal.x_m, goal.y_m}}});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(kinds(r), std::vector<TransferKind>{TransferKind::Reversal}) << describe(r);
  EXPECT_GT(r.path.cusps(), 0);

  // Facing the closed end 0.8 m before it, goal 1.5 m back down the corridor facing out: a
  // reversal to turn round, then forward along the corridor.
  const Pose2 deep{2.2, 0.0, 0.0}, out{0.0, 0.0, M_PI};
  const auto d = smoothChecked(g, deep, out, {{{deep.x_m, deep.y_m}, {out.x_m, out.y_m}}});
  ASSERT_TRUE(d.ok) << d.message;
  ASSERT_FALSE(d.report.transfers.empty());
  EXPECT_EQ(d.report.transfers.front().kind, TransferKind::Reversal);
  EXPECT_EQ(countKind(d, TransferKind::Reversal), 1);
  EXPECT_EQ(d.path.segments.back().direction, 1);
}

TEST(JiangSmooth, ClearanceLimitsTheSteering)
{
  // A passage a little wider than the rover but narrower than its swept width at full lock: D_min
  // limits the steering of the configurations and transfers in it, not of those before it.
  const VehicleModel v = t::roverModel();
  const double gap = 0.5 * (2.0 * v.footprint_half_width_m + sweptWidthM(v, v.max_steering_rad));
  OccupancyGrid g = t::freeGrid(8.0, 2.0, 0.01);
  fillRect(g, 3.0, 0.0, 8.0, 1.0 - 0.5 * gap);
  fillRect(g, 3.0, 1.0 + 0.5 * gap, 8.0, 2.0);
  const Pose2 start{1.0, 1.3, 0.0}, goal{7.0, 1.0, 0.0};
  const auto r = smoothChecked(g, start, goal, {{{1.0, 1.3}, {2.0, 1.0}, {7.0, 1.0}}});
  ASSERT_TRUE(r.ok) << r.message;
  const auto& goal_config = r.report.configurations.back();
  EXPECT_NEAR(goal_config.d_min_m, gap, 0.02);
  EXPECT_NEAR(goal_config.steering_rad, largestSteeringRad(v, goal_config.d_min_m), 1e-12);
  EXPECT_LT(goal_config.steering_rad, v.max_steering_rad - 0.05);
  EXPECT_DOUBLE_EQ(r.report.configurations.front().steering_rad, v.max_steering_rad);
  const auto& last = r.report.transfers.back();
  EXPECT_LE(last.steering_rad, goal_config.steering_rad) << describe(r);
  EXPECT_EQ(countKind(r, TransferKind::Reversal), 0) << describe(r);
  // Every forward transfer keeps to its limit: the path's curvature inside the passage does.
  for (const auto& s : r.path.segments)
    if (s.start.x_m > 3.0)
    {
      EXPECT_LE(std::abs(s.curvature_1pm), std::tan(last.steering_rad) / v.wheelbase_m + 1e-9) << describe(r);
    }
}

TEST(JiangSmooth, FallsBackToTheNextShortestPath)
{
  OccupancyGrid g = t::freeGrid(10.0, 6.0, 0.05);
  fillRect(g, 4.0, 0.0, 6.0, 2.8);  // a block with a 0.3 m slit above it
  fillRect(g, 4.0, 3.1, 6.0, 4.2);  // and a wide passage above that
  const Pose2 start{1.5, 3.0, 0.0}, goal{8.5, 3.0, 0.0};
  const Waypoints through_slit{{1.5, 3.0}, {4.0, 2.95}, {6.0, 2.95}, {8.5, 3.0}};
  const Waypoints around{{1.5, 3.0}, {3.8, 5.1}, {6.2, 5.1}, {8.5, 3.0}};
  const auto r = smoothChecked(g, start, goal, {through_slit, around});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.holonomic_index, 1u);
  EXPECT_NE(r.message.find("holonomic path 2/2"), std::string::npos) << r.message;
  const auto only_slit = smoothChecked(g, start, goal, {through_slit});
  EXPECT_FALSE(only_slit.ok);
  EXPECT_NE(only_slit.message.find("local free space"), std::string::npos) << only_slit.message;
  EXPECT_FALSE(smoothChecked(g, start, goal, {}).ok);
}

TEST(JiangSmooth, RejectsBadInput)
{
  const VehicleModel v = t::roverModel();
  const OccupancyGrid g = t::freeGrid(6.0, 6.0, 0.05);
  const FootprintChecker checker(g, v);
  const Pose2 a{2, 2, 0}, b{4, 2, 0};
  EXPECT_THROW(jiangSmooth(v, checker, a, b, {{2, 2}}), rover_turn_assist::DataError);
  EXPECT_THROW(jiangSmooth(v, checker, {NAN, 2, 0}, b, {{2, 2}, {4, 2}}), rover_turn_assist::DataError);
  EXPECT_THROW(jiangSmooth(v, checker, a, b, {{2, 2}, {INFINITY, 2}}), rover_turn_assist::DataError);
  JiangConfig bad;
  bad.max_subdivision_depth = 9;
  EXPECT_THROW(jiangSmooth(v, checker, a, b, {{2, 2}, {4, 2}}, bad), rover_turn_assist::ConfigError);
  bad = {};
  bad.max_reversal_swings = 0;
  EXPECT_THROW(validate(bad), rover_turn_assist::ConfigError);
  // A goal off the grid is a failure, not an exception.
  EXPECT_FALSE(jiangSmooth(v, checker, a, {5.9, 2, 0}, {{2, 2}, {5.9, 2}}).ok);
}

TEST(JiangSmooth, PropertiesOnSeededRandomMapsAndDeterministic)
{
  const VehicleModel v = t::roverModel();
  std::mt19937 rng(2121);
  int solved = 0, queries = 0;
  for (int map = 0; map < 10; ++map)
  {
    OccupancyGrid g = t::freeGrid(8.0, 8.0, 0.05);
    std::uniform_real_distribution<double> pos(0.0, 8.0), size(0.2, 1.2);
    for (int k = 0; k < 8; ++k)
    {
      const double x = pos(rng), y = pos(rng);
      fillRect(g, x, y, x + size(rng), y + size(rng));
    }
    const FootprintChecker checker(g, v);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (int q = 0; q < 4; ++q)
    {
      Pose2 start, goal;
      do
        start = {pos(rng), pos(rng), yaw(rng)};
      while (checker.collides(start));
      do
        goal = {pos(rng), pos(rng), yaw(rng)};
      while (checker.collides(goal));
      const std::vector<Waypoints> holonomic{{{start.x_m, start.y_m}, {goal.x_m, goal.y_m}}};
      const auto r = smoothChecked(g, start, goal, holonomic);
      ++queries;
      if (!r.ok)
        continue;
      ++solved;
      const auto again = jiangSmoothAlternatives(v, checker, start, goal, holonomic);
      ASSERT_EQ(again.path.segments.size(), r.path.segments.size());
      for (std::size_t i = 0; i < r.path.segments.size(); ++i)
      {
        EXPECT_EQ(again.path.segments[i].length_m, r.path.segments[i].length_m);
        EXPECT_EQ(again.path.segments[i].curvature_1pm, r.path.segments[i].curvature_1pm);
      }
    }
  }
  EXPECT_GT(solved, queries / 3);  // enough solve that the invariants were exercised
}

TEST(JiangSmooth, GoalStraightBehindIsAReversalWithoutCusp)
{
  // Facing away from the goal, which has the same heading: backing straight there (a reversal by
  // the definition: reverse motion) costs less than any forward transfer, which must loop.
  const OccupancyGrid g = t::freeGrid(10.0, 6.0, 0.05);
  const Pose2 start{3.0, 3.0, M_PI}, goal{7.0, 3.0, M_PI};
  const auto r = smoothChecked(g, start, goal, {{{3.0, 3.0}, {7.0, 3.0}}});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(kinds(r), std::vector<TransferKind>{TransferKind::Reversal}) << describe(r);
  EXPECT_EQ(r.path.cusps(), 0);
  EXPECT_NEAR(r.path.lengthM(), 4.0, 1e-6);
}

TEST(JiangSmooth, UTurnRoundAWallTipWhereTheGridPathHugsIt)
{
  // bench_maneuvers' U-turn at 2 cm: the holonomic path rounds the wall's tip a few centimetres at
  // a time at the planner's clearance (the rover's half width), where the footprint centred on it
  // touches the wall. The steps are merged into one turn and the configurations moved off the wall:
  // forward only.
  const VehicleModel v = t::roverModel();
  OccupancyGrid g = t::freeGrid(8.0, 8.0, 0.02);
  fillRect(g, 3.8, 0.0, 4.2, 5.2);
  const double c = v.footprint_half_width_m + 0.005;
  Waypoints around{{2.0, 1.5}};
  for (int k = 0; k <= 10; ++k)  // quarter circles of radius c about the tip's corners
  {
    const double a = M_PI - 0.5 * M_PI * k / 10.0;
    around.push_back({3.8 + c * std::cos(a), 5.2 + c * std::sin(a)});
  }
  for (int k = 0; k <= 10; ++k)
  {
    const double a = 0.5 * M_PI - 0.5 * M_PI * k / 10.0;
    around.push_back({4.2 + c * std::cos(a), 5.2 + c * std::sin(a)});
  }
  around.push_back({6.0, 1.5});
  const Pose2 start{2.0, 1.5, M_PI / 2}, goal{6.0, 1.5, -M_PI / 2};
  const auto r = smoothChecked(g, start, goal, {around});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.path.cusps(), 0) << describe(r);
  EXPECT_EQ(countKind(r, TransferKind::Reversal), 0) << describe(r);
}

TEST(JiangSmooth, GoalApproachedAlongItsHeadingFromItsClearance)
{
  // bench_maneuvers' U-turn at 1 cm with the planner's holonomic path (it hugs the tip in 1 cm
  // steps). The configurations on the path alone give 11.1 m (the bend off the tip meets the goal
  // itself); one laid 2 m behind the goal along its heading takes the bend into the goal's line
  // and a straight in: 10.1 m, still forward only.
  OccupancyGrid g = t::freeGrid(8.0, 8.0, 0.01);
  fillRect(g, 3.8, 0.0, 4.2, 5.2);
  const Waypoints holonomic{{2, 1.5},      {3.595, 5.29}, {3.605, 5.31}, {3.635, 5.35}, {3.645, 5.36},
                            {3.685, 5.39}, {3.705, 5.4},  {3.735, 5.41}, {3.795, 5.42}, {4, 5.425},
                            {4.205, 5.42}, {4.265, 5.41}, {4.295, 5.4},  {4.315, 5.39}, {4.355, 5.36},
                            {4.365, 5.35}, {4.395, 5.31}, {4.405, 5.29}, {6, 1.5}};
  const Pose2 start{2.0, 1.5, M_PI / 2}, goal{6.0, 1.5, -M_PI / 2};
  const auto r = smoothChecked(g, start, goal, {holonomic});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.path.cusps(), 0) << describe(r);
  EXPECT_LT(r.path.lengthM(), 10.5) << describe(r);
  const auto& q = r.report.configurations;
  ASSERT_GE(q.size(), 3u);
  const Pose2& before = q[q.size() - 2].pose;
  EXPECT_NEAR(before.x_m, goal.x_m, 1e-9) << describe(r);
  EXPECT_GT(before.y_m, goal.y_m + 0.2) << describe(r);
  EXPECT_NEAR(wrapAngle(before.yaw_rad - goal.yaw_rad), 0.0, 1e-9) << describe(r);
  EXPECT_EQ(r.report.transfers.back().kind, TransferKind::Direct) << describe(r);
}
