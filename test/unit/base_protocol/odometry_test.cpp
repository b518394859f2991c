#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/base_protocol/maneuver_plan.h"
#include "rover_turn_assist/base_protocol/odometry.h"
#include "rover_turn_assist/common/errors.h"
#include "segment_specs.h"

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

namespace
{
// Telemetry received on the host 4 ms after the C167 clock's time (a steady delivery latency).
bool feed(WheelOdometry& odo, const Telemetry& t) { return odo.update(t, t.time_ms / 1000.0 + 0.004); }

// Rear-wheel path lengths of base_link driving ds_m at curvature k_1pm.
void wheels(double ds_m, double k_1pm, double track_m, double& left_m, double& right_m)
{
  left_m += ds_m * (1.0 - 0.5 * track_m * k_1pm);
  right_m += ds_m * (1.0 + 0.5 * track_m * k_1pm);
}

double distance(const PlanarPose& a, const PlanarPose& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

OutageLimits limits()
{
  OutageLimits l;
  l.max_speed_mps = 0.4;
  l.max_curvature_1pm = std::tan(0.45) / 0.4;
  l.unknown_motion_m = 0.2;
  return l;
}

// Odometry fed by a scripted drive: arcs of (length, curvature) in 3 mm steps, one telemetry
// sample per step and 20 ms (0.15 m/s), or none while the link is down (report = false).
struct ScriptedDrive
{
  ScriptedDrive()
  {
    odo.setOutageLimits(limits());
    feed(odo, now());
  }
  Telemetry now() const { return sample(time_ms, left_m, right_m, 1e5); }
  void arc(double length_m, double k_1pm, bool report = true)
  {
    const int steps = static_cast<int>(std::lround(std::abs(length_m) / 0.003));
    for (int i = 0; i < steps; ++i)
    {
      wheels(length_m / steps, k_1pm, odo_track_m, left_m, right_m);
      truth = driveArc(truth, length_m / steps, k_1pm);
      time_ms += 20;
      if (report)
        feed(odo, now());
    }
  }
  PoseStdDev sigma() const { return poseStdDev(odo.state()); }

  static constexpr double odo_track_m = 0.36;
  WheelOdometry odo{odo_track_m, 0.4, 1e5};
  std::uint32_t time_ms = 1000;
  double left_m = 0.0, right_m = 0.0;
  PlanarPose truth;
};
}  // namespace

TEST(WheelOdometry, FirstSampleIsOnlyAReference)
{
  WheelOdometry odo(0.36, 0.4, 1000.0);
  odo.restartSession();  // the first session has nothing to join
  EXPECT_FALSE(feed(odo, sample(0, 5.0, 5.0)));
  EXPECT_FALSE(odo.lastJoin());
  EXPECT_EQ(odo.state().pose.x_m, 0.0);
  EXPECT_TRUE(feed(odo, sample(20, 5.01, 5.01)));
  EXPECT_NEAR(odo.state().pose.x_m, 0.01, 1e-12);
  EXPECT_NEAR(odo.state().speed_mps, 0.5, 1e-9);
}

TEST(WheelOdometry, CircleFromWheelDifference)
{
  const double track = 0.36;
  WheelOdometry odo(track, 0.4, 1000.0);
  const double R = 1.0;  // rear-axle midpoint radius
  const double angle = M_PI / 2;
  feed(odo, sample(0, 0.0, 0.0, 1e5));
  odo.setTicksPerM(1e5);
  const int steps = 400;
  for (int i = 1; i <= steps; ++i)
  {
    const double a = angle * i / steps;
    feed(odo, sample(20 * i, a * (R - track / 2), a * (R + track / 2), 1e5));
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
  feed(odo, a);
  EXPECT_TRUE(feed(odo, b));
  EXPECT_NEAR(odo.state().pose.x_m, 0.010, 1e-12);
}

TEST(WheelOdometry, GlitchDoesNotMoveThePose)
{
  WheelOdometry odo(0.36, 0.4, 1000.0);
  feed(odo, sample(0, 0.0, 0.0));
  feed(odo, sample(20, 0.1, 0.1));
  EXPECT_FALSE(feed(odo, sample(40, 50.0, 50.0)));  // 49.9 m in 20 ms
  EXPECT_EQ(odo.glitches(), 1u);
  EXPECT_NEAR(odo.state().pose.x_m, 0.1, 1e-12);
  EXPECT_TRUE(feed(odo, sample(60, 50.02, 50.02)));
  EXPECT_NEAR(odo.state().pose.x_m, 0.12, 1e-12);
}

TEST(WheelOdometry, ReconnectWithCountersContinuingKeepsTheOutagesMotion)
{
  ScriptedDrive d;
  WheelOdometry& odo = d.odo;
  d.arc(0.5, 0.8);
  const PoseStdDev sigma = d.sigma();
  // 2 s without a link: the rover coasts 6 cm on the same arc, then stands.
  odo.restartSession();
  d.arc(0.06, 0.8, false);
  d.time_ms += 2000;
  EXPECT_TRUE(feed(odo, d.now()));
  ASSERT_TRUE(odo.lastJoin());
  EXPECT_EQ(odo.lastJoin()->kind, OutageJoin::Kind::BRIDGED);
  EXPECT_NEAR(odo.lastJoin()->duration_s, 2.4, 1e-9);  // 0.4 s coasting, 2 s standing
  // One arc is exact on an arc, up to the ticks (10 um).
  EXPECT_LT(distance(odo.state().pose, d.truth), 1e-5);
  EXPECT_NEAR(odo.state().pose.yaw_rad, d.truth.yaw_rad, 1e-4);
  EXPECT_EQ(odo.bridgedOutages(), 1u);
  EXPECT_EQ(odo.freshReferences(), 0u);
  // The covariance grows by the distance (2 %) and by the model's bound on top.
  EXPECT_GT(d.sigma().xy_m, sigma.xy_m + 0.02 * 0.06 + 1e-6);
  EXPECT_GT(d.sigma().yaw_rad, sigma.yaw_rad);
  // The next sample is an ordinary step again.
  d.arc(0.03, 0.8);
  EXPECT_FALSE(odo.lastJoin());
  EXPECT_LT(distance(odo.state().pose, d.truth), 1e-5);
}

TEST(WheelOdometry, AnOutageOverTwoArcsEndsWithinTheModelErrorBound)
{
  ScriptedDrive d;
  WheelOdometry& odo = d.odo;
  const double k = limits().max_curvature_1pm;
  d.arc(0.2, 0.0);
  const PoseStdDev sigma = d.sigma();
  odo.restartSession();
  // Worst case for one arc: full left, then full right (a segment boundary inside the outage).
  d.arc(0.1, k, false);
  d.arc(0.1, -k, false);
  d.time_ms += 1000;
  EXPECT_TRUE(feed(odo, d.now()));
  ASSERT_TRUE(odo.lastJoin());
  const double bound = odo.lastJoin()->model_error_m;
  EXPECT_NEAR(bound, k * 0.2 * 0.2 / 4.0, 1e-6);
  // The worst case of the documented bound: the model misses by nearly all of it, not more.
  const double error = distance(odo.state().pose, d.truth);
  EXPECT_LE(error, bound);
  EXPECT_GT(error, 0.99 * bound);
  EXPECT_NEAR(odo.state().pose.yaw_rad, d.truth.yaw_rad, 1e-9);  // the heading change is exact
  EXPECT_NEAR(std::pow(d.sigma().xy_m, 2) - std::pow(sigma.xy_m + 0.02 * 0.2, 2), bound * bound, 1e-12);
}

TEST(WheelOdometry, PowerCycleStartsAFreshReference)
{
  ScriptedDrive d;
  WheelOdometry& odo = d.odo;
  d.arc(0.5, 0.3);
  const PlanarPose before = odo.state().pose;
  const PoseStdDev sigma = d.sigma();
  // The C167 restarted 3 s later: clock and counters from 0 (a small count, like a short drive).
  odo.restartSession();
  const double host_s = d.time_ms / 1000.0 + 3.0;
  EXPECT_FALSE(odo.update(sample(250, 0.01, 0.01, 1e5), host_s));
  ASSERT_TRUE(odo.lastJoin());
  EXPECT_EQ(odo.lastJoin()->kind, OutageJoin::Kind::POWER_CYCLE);
  EXPECT_EQ(odo.state().pose.x_m, before.x_m);
  EXPECT_EQ(odo.state().pose.y_m, before.y_m);
  EXPECT_EQ(odo.freshReferences(), 1u);
  const double u = limits().unknown_motion_m;
  EXPECT_NEAR(std::pow(d.sigma().xy_m, 2) - std::pow(sigma.xy_m, 2), u * u, 1e-12);
  EXPECT_NEAR(std::pow(d.sigma().yaw_rad, 2) - std::pow(sigma.yaw_rad, 2), std::pow(limits().max_curvature_1pm * u, 2),
              1e-12);
  // The new counters are the reference: the next step integrates from them.
  EXPECT_TRUE(odo.update(sample(270, 0.013, 0.013, 1e5), host_s + 0.02));
  EXPECT_NEAR(distance(odo.state().pose, before), 0.003, 1e-9);
}

TEST(WheelOdometry, PowerCycleIsSeenWhenTheNewClockIsAheadOfTheOld)
{
  // The C167 had run 1 s before the loss and 9 s after its restart: its clock moved 8 s forward,
  // the host's 20 s.
  WheelOdometry odo(0.36, 0.4, 1000.0);
  odo.setOutageLimits(limits());
  EXPECT_FALSE(odo.update(sample(1000, 0.2, 0.2), 100.0));
  odo.restartSession();
  EXPECT_FALSE(odo.update(sample(9000, 0.0, 0.0), 120.0));
  ASSERT_TRUE(odo.lastJoin());
  EXPECT_EQ(odo.lastJoin()->kind, OutageJoin::Kind::POWER_CYCLE);
  EXPECT_EQ(odo.state().pose.x_m, 0.0);
}

TEST(WheelOdometry, ImplausibleJumpStartsAFreshReference)
{
  ScriptedDrive d;
  WheelOdometry& odo = d.odo;
  d.arc(0.3, 0.0);
  odo.restartSession();
  // 2 s at 0.4 m/s is 0.8 m (0.97 m for the outer wheel at full lock); the counters say 1.5 m.
  d.arc(1.5, 0.0, false);
  d.time_ms += 2000 - 20 * 500;
  EXPECT_FALSE(feed(odo, d.now()));
  ASSERT_TRUE(odo.lastJoin());
  EXPECT_EQ(odo.lastJoin()->kind, OutageJoin::Kind::IMPLAUSIBLE);
  EXPECT_NEAR(odo.state().pose.x_m, 0.3, 1e-9);
  EXPECT_EQ(odo.freshReferences(), 1u);
  // Just within the bound, it is motion.
  odo.restartSession();
  d.arc(0.75, 0.0, false);
  d.time_ms += 2000 - 20 * 250;
  EXPECT_TRUE(feed(odo, d.now()));
  EXPECT_EQ(odo.lastJoin()->kind, OutageJoin::Kind::BRIDGED);
  EXPECT_NEAR(odo.state().pose.x_m, 1.05, 1e-9);
}

TEST(WheelOdometry, CounterAndClockWrapAcrossAnOutageAreBridged)
{
  WheelOdometry odo(0.36, 0.4, 1000.0);
  odo.setOutageLimits(limits());
  Telemetry a;
  a.time_ms = 4294966296u;  // 1 s before the C167 clock wraps (49.7 days)
  a.ticks_left = a.ticks_right = 2147483600;
  EXPECT_FALSE(odo.update(a, 50.0));
  odo.restartSession();
  Telemetry b = a;
  b.time_ms = 1000;                                                       // 2 s later
  b.ticks_left = b.ticks_right = static_cast<std::int32_t>(-2147483646);  // +50 ticks, wrapped
  EXPECT_TRUE(odo.update(b, 52.0));
  ASSERT_TRUE(odo.lastJoin());
  EXPECT_EQ(odo.lastJoin()->kind, OutageJoin::Kind::BRIDGED);
  EXPECT_NEAR(odo.lastJoin()->duration_s, 2.0, 1e-9);
  EXPECT_NEAR(odo.state().pose.x_m, 0.050, 1e-12);
}

TEST(WheelOdometry, ARestartedProcessContinuesFromTheCheckpoint)
{
  ScriptedDrive d;
  EXPECT_FALSE(WheelOdometry(0.36, 0.4, 1e5).checkpoint());  // nothing before the first sample
  d.arc(0.4, -0.6);
  const auto checkpoint = d.odo.checkpoint();
  ASSERT_TRUE(checkpoint);
  // The process dies; the rover goes on 10 cm, stands; 3 s later a new process starts.
  d.arc(0.1, -0.6, false);
  d.time_ms += 3000;
  WheelOdometry restarted(0.36, 0.4, 1e5);
  restarted.setOutageLimits(limits());
  restarted.resume(decodeCheckpoint(encodeCheckpoint(*checkpoint)));
  restarted.restartSession();  // the new process's first connect
  EXPECT_TRUE(restarted.update(d.now(), d.time_ms / 1000.0 + 0.004));
  ASSERT_TRUE(restarted.lastJoin());
  EXPECT_EQ(restarted.lastJoin()->kind, OutageJoin::Kind::BRIDGED);
  EXPECT_LT(distance(restarted.state().pose, d.truth), 1e-5);
  EXPECT_NEAR(restarted.state().distance_m, 0.5, 1e-4);
  EXPECT_NEAR(restarted.state().rear_left_m, d.left_m, 1e-4);

  // A checkpoint from before a C167 power cycle: a fresh reference at the checkpoint's pose.
  WheelOdometry after_power_cycle(0.36, 0.4, 1e5);
  after_power_cycle.setOutageLimits(limits());
  after_power_cycle.resume(*checkpoint);
  EXPECT_FALSE(after_power_cycle.update(sample(300, 0.0, 0.0, 1e5), d.time_ms / 1000.0));
  EXPECT_EQ(after_power_cycle.lastJoin()->kind, OutageJoin::Kind::POWER_CYCLE);
  EXPECT_EQ(after_power_cycle.state().pose.x_m, checkpoint->state.pose.x_m);
}

TEST(OdometryCheckpoint, RoundTripAndBadInputs)
{
  OdometryCheckpoint c;
  c.state.pose = {1.5, -2.25, 3.0};
  c.state.distance_m = 7.0;
  c.state.outage_variance_xy_m2 = 1e-4;
  c.state.front_right_m = -0.5;
  c.ticks_left = -2147483647 - 1;
  c.ticks_right = 2147483647;
  c.time_ms = 4294967295u;
  c.host_time_s = 12345.678;
  const OdometryCheckpoint back = decodeCheckpoint(encodeCheckpoint(c));
  EXPECT_EQ(back.state.pose.y_m, -2.25);
  EXPECT_EQ(back.state.pose.yaw_rad, 3.0);
  EXPECT_EQ(back.state.distance_m, 7.0);
  EXPECT_EQ(back.state.outage_variance_xy_m2, 1e-4);
  EXPECT_EQ(back.state.front_right_m, -0.5);
  EXPECT_EQ(back.ticks_left, c.ticks_left);
  EXPECT_EQ(back.ticks_right, c.ticks_right);
  EXPECT_EQ(back.time_ms, c.time_ms);
  EXPECT_EQ(back.host_time_s, c.host_time_s);

  std::vector<double> v = encodeCheckpoint(c);
  EXPECT_THROW(decodeCheckpoint(std::vector<double>(v.begin(), v.end() - 1)), rover_turn_assist::DataError);
  for (const auto& [index, bad] : std::vector<std::pair<std::size_t, double>>{
           {0, std::nan("")}, {3, -1.0}, {4, -1e-9}, {10, 0.5}, {11, 2147483648.0}, {12, -1.0}})
  {
    std::vector<double> w = v;
    w[index] = bad;
    EXPECT_THROW(decodeCheckpoint(w), rover_turn_assist::DataError) << index;
  }
}

TEST(WheelOdometry, InvalidConfigurationIsRefused)
{
  EXPECT_THROW(WheelOdometry(0.0, 0.4, 1000.0), rover_turn_assist::ConfigError);
  EXPECT_THROW(WheelOdometry(0.36, 0.4, std::nan("")), rover_turn_assist::ConfigError);
  WheelOdometry odo(0.36, 0.4, 1000.0);
  EXPECT_THROW(odo.setTicksPerM(-1.0), rover_turn_assist::ConfigError);
  OutageLimits l = limits();
  l.max_speed_mps = 0.0;
  EXPECT_THROW(odo.setOutageLimits(l), rover_turn_assist::ConfigError);
  l = limits();
  l.unknown_motion_m = std::nan("");
  EXPECT_THROW(odo.setOutageLimits(l), rover_turn_assist::ConfigError);
}

using test::arc;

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
