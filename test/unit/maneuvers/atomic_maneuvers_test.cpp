#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "path_invariants.h"
#include "rover_turn_assist/maneuvers/atomic_maneuvers.h"

using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;

TEST(TurnManeuver, ReturnsToTheStartWithTheHeadingChangedByDelta)
{
  const VehicleModel v = t::roverModel();
  const double rho = v.min_radius_m;
  const Pose2 start{0.3, -1.2, 2.0};
  auto open = t::freeGrid(8.0, 8.0, 0.1);
  open.origin_x_m = start.x_m - 4.0;
  open.origin_y_m = start.y_m - 4.0;
  for (double deg : {-180.0, -135.0, -90.0, -10.0, 1.0, 30.0, 45.0, 90.0, 179.0, 180.0})
    for (int pieces : {1, 2, 5, 16})
      for (bool reverse_arcs : {false, true})
      {
        const double delta = deg * M_PI / 180.0;
        const Path p = turnManeuver(v, start, delta, pieces, reverse_arcs);
        const Pose2 e = p.endPose();
        EXPECT_NEAR(e.x_m, start.x_m, 1e-9) << deg << " " << pieces;
        EXPECT_NEAR(e.y_m, start.y_m, 1e-9);
        EXPECT_NEAR(wrapAngle(e.yaw_rad - start.yaw_rad - delta), 0.0, 1e-9);
        // planning.md 2.1: L = rho |delta| + 2 rho sin(|delta| / 2) per piece, 2 cusps per piece.
        const double piece = std::abs(delta) / pieces;
        EXPECT_NEAR(p.lengthM(), rho * std::abs(delta) + pieces * 2 * rho * std::sin(piece / 2), 1e-9);
        EXPECT_EQ(p.cusps(), 2 * pieces);
        EXPECT_NEAR(p.maxAbsCurvature1pm(), 1.0 / rho, 1e-12);
        EXPECT_EQ(t::pathViolation(p, start, {start.x_m, start.y_m, start.yaw_rad + delta}, open, v), "");
        // The straights are driven in the opposite gear to the arcs.
        for (const auto& s : p.segments)
          EXPECT_EQ(s.direction, (s.type == SegmentType::Arc) == !reverse_arcs ? 1 : -1);
      }
  EXPECT_THROW(turnManeuver(v, start, 0.5, 0, false), std::invalid_argument);
  EXPECT_THROW(turnManeuver(v, start, 4.0, 1, false), std::invalid_argument);
}

TEST(TurnManeuver, ThesisTurnOf90DegreesHasTheReferenceLength)
{
  const VehicleModel v = t::roverModel();
  // planning.md 2.3: 2.9850 rho at 90 degrees.
  EXPECT_NEAR(turnManeuver(v, {}, M_PI / 2, 1, false).lengthM(), 2.9850 * v.min_radius_m, 1e-4 * v.min_radius_m);
}

TEST(ShiftManeuver, EndsAtTheOffsetWithTheHeadingUnchanged)
{
  const VehicleModel v = t::roverModel();
  const double rho = v.min_radius_m;
  const Pose2 start{-2.0, 1.0, -0.7};
  for (double forward : {-1.0, 0.0, 0.4})
    for (double left : {-0.8, -0.1, 0.0, 0.05, 0.6})
      for (bool reverse_arcs : {false, true})
        for (bool straight_first : {false, true})
        {
          const Path p = shiftManeuver(v, start, forward, left, reverse_arcs, straight_first);
          const Pose2 e = p.empty() ? start : p.endPose();
          const double c = std::cos(start.yaw_rad), s = std::sin(start.yaw_rad);
          EXPECT_NEAR(e.x_m, start.x_m + forward * c - left * s, 1e-9) << forward << " " << left << " " << reverse_arcs;
          EXPECT_NEAR(e.y_m, start.y_m + forward * s + left * c, 1e-9);
          EXPECT_NEAR(wrapAngle(e.yaw_rad - start.yaw_rad), 0.0, 1e-9);
          if (left != 0.0)
          {
            // planning.md 2.4: d = 2 rho (1 / cos dtheta - 1), length 2 rho dtheta + 2 rho tan dtheta.
            const double dtheta = std::acos(2 * rho / (2 * rho + std::abs(left)));
            EXPECT_NEAR(p.lengthM(), 2 * rho * dtheta + 2 * rho * std::tan(dtheta) + std::abs(forward), 1e-9);
            EXPECT_LE(p.maxAbsCurvature1pm(), 1 / rho + 1e-12);
          }
        }
}

TEST(ShiftManeuver, ReferenceTableAt30Degrees)
{
  const VehicleModel v = t::roverModel();
  const double rho = v.min_radius_m;
  // planning.md 2.4: dtheta = 30 deg gives d = 0.3094 rho, length 2.2019 rho, 2 cusps.
  const Path p = shiftManeuver(v, {}, 0.0, -0.309401 * rho, false, false);
  EXPECT_NEAR(p.lengthM(), 2.2019 * rho, 1e-3 * rho);
  EXPECT_EQ(p.cusps(), 2);
  EXPECT_LT(p.endPose().y_m, 0.0);
  EXPECT_GT(p.segments.front().curvature_1pm, 0.0);  // forward-left first shifts to the right
}

TEST(SevenAtomicManeuver, TurnsDrivesTheLegAndTurnsToTheTargetHeading)
{
  const VehicleModel v = t::roverModel();
  auto open = t::freeGrid(10.0, 10.0, 0.05);
  open.origin_x_m = open.origin_y_m = -5.0;
  const FootprintChecker checker(open, v);
  const ManeuverFit fit{v, checker, 4};
  const Pose2 start{0.0, 0.0, 0.0}, target{2.0, 1.5, M_PI / 2};
  const auto p = sevenAtomicManeuver(fit, start, target);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(t::pathViolation(*p, start, target, open, v), "");
  // The leg itself is one straight from the start position to the target position.
  double longest = 0.0;
  for (const auto& s : p->segments)
    if (s.type == SegmentType::Straight)
      longest = std::max(longest, s.length_m);
  EXPECT_NEAR(longest, std::hypot(2.0, 1.5), 1e-9);

  // A wall across the map blocks the leg in either gear.
  t::fillRect(open, 0.9, -5.0, 1.1, 5.0);
  const FootprintChecker walled(open, v);
  EXPECT_FALSE(sevenAtomicManeuver({v, walled, 4}, start, target).has_value());
}

TEST(SixAtomicManeuver, ShiftsToTheTargetAndTurnsToItsHeading)
{
  const VehicleModel v = t::roverModel();
  auto open = t::freeGrid(10.0, 10.0, 0.05);
  open.origin_x_m = open.origin_y_m = -5.0;
  const FootprintChecker checker(open, v);
  const Pose2 start{0.0, 0.0, 0.0}, target{1.0, -0.4, 1.0};
  const auto p = sixAtomicManeuver({v, checker, 4}, start, target);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(t::pathViolation(*p, start, target, open, v), "");
  // The shift keeps the heading: the path reaches the target position before its last turn.
  bool at_target_position = false;
  for (const auto& s : p->segments)
    at_target_position |= std::hypot(s.start.x_m - target.x_m, s.start.y_m - target.y_m) < 1e-9;
  EXPECT_TRUE(at_target_position);
}
