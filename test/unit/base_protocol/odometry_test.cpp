#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/base_protocol/maneuver_plan.h"
#include "rover_turn_assist/base_protocol/odometry.h"
#include "rover_turn_assist/common/errors.h"

using namespace rover_turn_assist::base_protocol;

namespace
{
Telemetry sample(std::uint32_t time_ms, double left_m, double right_m, double ticks_per_m = 1000.0)
{
  Telemetry t;
  t.time_ms = time_ms;
  t.ticks_left = static_cast<std::int32_t>(std::lround(left_m * ticks_per_m));
  t.ticks_right = static_cast<std::int32_t>(std::lround(right_m * ticks_per_m));
  return t;
}
}  // namespace

TEST(PlanarPose, ComposeAndRelativeAreInverse)
{
  const PlanarPose a{1.0, 2.0, 0.7};
  const PlanarPose b{-0.3, 0.4, -2.9};
  const PlanarPose back = relativePose(a, composePose(a, b));
  EXPECT_NEAR(back.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(back.y_m, b.y_m, 1e-12);
  EXPECT_NEAR(back.yaw_rad, b.yaw_rad, 1e-12);
}

TEST(PlanarPose, QuarterCircleArc)
{
  const PlanarPose p = driveArc(PlanarPose{}, M_PI / 2, 1.0);  // radius 1 m, left
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 1.0, 1e-12);
  EXPECT_NEAR(p.yaw_rad, M_PI / 2, 1e-12);
  const PlanarPose r = driveArc(PlanarPose{}, -1.0, 0.0);
  EXPECT_NEAR(r.x_m, -1.0, 1e-12);
}

TEST(FrontWheelAngles, InnerWheelTurnsMore)
{
  double l = 0.0, r = 0.0;
  frontWheelAngles(0.3, 0.4, 0.36, l, r);
  EXPECT_GT(l, 0.3);
  EXPECT_LT(r, 0.3);
  // Both wheels point at the same centre of rotation on the rear axle line.
  const double R = 0.4 / std::tan(0.3);
  EXPECT_NEAR(0.4 / std::tan(l), R - 0.18, 1e-9);
  EXPECT_NEAR(0.4 / std::tan(r), R + 0.18, 1e-9);
  frontWheelAngles(0.0, 0.4, 0.36, l, r);
  EXPECT_EQ(l, 0.0);
  EXPECT_EQ(r, 0.0);
}

TEST(WheelOdometry, FirstSampleIsOnlyAReference)
{
  WheelOdometry odo(0.36, 0.4, 1000.0);
  EXPECT_FALSE(odo.update(sample(0, 5.0, 5.0)));
  EXPECT_EQ(odo.state().pose.x_m, 0.0);
  EXPECT_TRUE(odo.update(sample(20, 5.01, 5.01)));
  EXPECT_NEAR(odo.state().pose.x_m, 0.01, 1e-12);
  EXPECT_NEAR(odo.state().speed_mps, 0.5, 1e-9);
}

TEST(WheelOdometry, CircleFromWheelDifference)
{
  const double track = 0.36;
  WheelOdometry odo(track, 0.4, 1000.0);
  const double R = 1.0;  // rear-axle midpoint radius
  const double angle = M_PI / 2;
  odo.update(sample(0, 0.0, 0.0, 1e5));
  odo.setTicksPerM(1e5);
  const int steps = 400;
  for (int i = 1; i <= steps; ++i)
  {
    const double a = angle * i / steps;
    odo.update(sample(20 * i, a * (R - track / 2), a * (R + track / 2), 1e5));
  }
  EXPECT_NEAR(odo.state().pose.x_m, 1.0, 1e-4);
  EXPECT_NEAR(odo.state().pose.y_m, 1.0, 1e-4);
  EXPECT_NEAR(odo.state().pose.yaw_rad, M_PI / 2, 1e-4);
  EXPECT_NEAR(odo.state().distance_m, angle * R, 1e-4);
}

TEST(WheelOdometry, CounterWrapIsAStepNotAJump)
{
  WheelOdometry odo(0.36, 0.4, 1000.0);
  Telemetry a;
  a.ticks_left = a.ticks_right = 2147483640;
  Telemetry b = a;
  b.time_ms = 20;
  b.ticks_left = b.ticks_right = static_cast<std::int32_t>(-2147483646);  // +10 ticks, wrapped
  odo.update(a);
  EXPECT_TRUE(odo.update(b));
  EXPECT_NEAR(odo.state().pose.x_m, 0.010, 1e-12);
}

TEST(WheelOdometry, GlitchAndSessionRestartDoNotMoveThePose)
{
  WheelOdometry odo(0.36, 0.4, 1000.0);
  odo.update(sample(0, 0.0, 0.0));
  odo.update(sample(20, 0.1, 0.1));
  EXPECT_FALSE(odo.update(sample(40, 50.0, 50.0)));  // 49.9 m in 20 ms
  EXPECT_EQ(odo.glitches(), 1u);
  EXPECT_NEAR(odo.state().pose.x_m, 0.1, 1e-12);
  odo.restartSession();
  EXPECT_FALSE(odo.update(sample(0, 3.0, 3.0)));
  EXPECT_NEAR(odo.state().pose.x_m, 0.1, 1e-12);
  EXPECT_TRUE(odo.update(sample(20, 3.05, 3.05)));
  EXPECT_NEAR(odo.state().pose.x_m, 0.15, 1e-12);
}

TEST(WheelOdometry, InvalidConfigurationIsRefused)
{
  EXPECT_THROW(WheelOdometry(0.0, 0.4, 1000.0), rover_turn_assist::ConfigError);
  EXPECT_THROW(WheelOdometry(0.36, 0.4, std::nan("")), rover_turn_assist::ConfigError);
  WheelOdometry odo(0.36, 0.4, 1000.0);
  EXPECT_THROW(odo.setTicksPerM(-1.0), rover_turn_assist::ConfigError);
}

namespace
{
ManeuverSegmentSpec arc(double steering, double length, int direction = 1, double wheelbase = 0.4)
{
  ManeuverSegmentSpec s;
  s.type = 0;
  s.direction = static_cast<std::int8_t>(direction);
  s.steering_rad = steering;
  s.curvature_1pm = std::tan(steering) / wheelbase;
  s.length_m = length;
  return s;
}
}  // namespace

TEST(ManeuverPlan, ValidManeuverIsConvertedWithSignedDistances)
{
  ManeuverLimits limits;
  ManeuverSegmentSpec straight;
  straight.type = 1;
  straight.length_m = 0.3;
  const auto plan = planManeuver({arc(0.3, 0.5), arc(-0.45, 0.2, -1), straight, arc(0.1, 0.0)}, limits);
  ASSERT_EQ(plan.size(), 3u) << "the zero-length segment is dropped";
  EXPECT_DOUBLE_EQ(plan[1].distance_m, -0.2);
  EXPECT_DOUBLE_EQ(plan[1].steering_rad, -0.45);
  EXPECT_DOUBLE_EQ(plan[2].steering_rad, 0.0);
  EXPECT_NEAR(planLength(plan), 1.0, 1e-12);
}

TEST(ManeuverPlan, CurvatureAboveTheLimitIsRejectedNamingTheSegment)
{
  ManeuverLimits limits;
  auto tight = arc(0.3, 0.5);
  tight.curvature_1pm = std::tan(0.5) / 0.4;
  tight.steering_rad = 0.5;
  try
  {
    planManeuver({arc(0.2, 0.3), tight}, limits);
    FAIL() << "accepted a curvature above the limit";
  }
  catch (const rover_turn_assist::DataError& e)
  {
    EXPECT_NE(std::string(e.what()).find("segment 1"), std::string::npos) << e.what();
  }
  auto curvature_only = arc(0.3, 0.5);
  curvature_only.curvature_1pm = 2.0;  // beyond tan(0.45)/0.4 = 1.21
  EXPECT_THROW(planManeuver({curvature_only}, limits), rover_turn_assist::DataError);
}

TEST(ManeuverPlan, MalformedSegmentsAreRejected)
{
  ManeuverLimits limits;
  auto nan = arc(0.1, 0.2);
  nan.length_m = std::nan("");
  EXPECT_THROW(planManeuver({nan}, limits), rover_turn_assist::DataError);
  auto negative = arc(0.1, -0.2);
  EXPECT_THROW(planManeuver({negative}, limits), rover_turn_assist::DataError);
  auto direction = arc(0.1, 0.2);
  direction.direction = 0;
  EXPECT_THROW(planManeuver({direction}, limits), rover_turn_assist::DataError);
  auto inconsistent = arc(0.1, 0.2);
  inconsistent.curvature_1pm = -inconsistent.curvature_1pm;
  EXPECT_THROW(planManeuver({inconsistent}, limits), rover_turn_assist::DataError);
  auto bent_straight = arc(0.1, 0.2);
  bent_straight.type = 1;
  EXPECT_THROW(planManeuver({bent_straight}, limits), rover_turn_assist::DataError);
  EXPECT_THROW(planManeuver({}, limits), rover_turn_assist::DataError);
}

TEST(ManeuverPlan, PlannedPoseFollowsTheSegments)
{
  ManeuverLimits limits;
  const auto plan = planManeuver({arc(0.0, 0.5), arc(0.3, 0.4, -1)}, limits);
  const PlanarPose mid = plannedPoseAt(plan, 0.25);
  EXPECT_NEAR(mid.x_m, 0.25, 1e-12);
  const PlanarPose end = plannedPoseAt(plan, 10.0);
  const PlanarPose expected = driveArc(PlanarPose{0.5, 0.0, 0.0}, -0.4, std::tan(0.3) / 0.4);
  EXPECT_NEAR(end.x_m, expected.x_m, 1e-12);
  EXPECT_NEAR(end.y_m, expected.y_m, 1e-12);
  EXPECT_NEAR(end.yaw_rad, expected.yaw_rad, 1e-12);
  EXPECT_EQ(plannedPoseAt(plan, -1.0).x_m, 0.0);
}
