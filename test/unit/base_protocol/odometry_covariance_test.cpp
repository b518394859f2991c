// The bridge's covariance model and outage limits, and its link counters across sessions.
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/base_protocol/link_statistics.h"
#include "rover_turn_assist/base_protocol/odometry_covariance.h"

using namespace rover_turn_assist::base_protocol;

TEST(OdometryCovariance, PoseFromTheDistanceDrivenAndTheOutagesUnobservedAxesLarge)
{
  OdometryState s;
  s.distance_m = 2.0;
  s.outage_variance_xy_m2 = 1e-4;
  const auto c = poseCovariance(s);
  const double xy = 0.01 + 0.02 * 2.0, yaw = 0.01 + 0.05 * 2.0;
  EXPECT_NEAR(c[0], xy * xy + 1e-4, 1e-12);
  EXPECT_NEAR(c[7], xy * xy + 1e-4, 1e-12);
  EXPECT_NEAR(c[35], yaw * yaw, 1e-12);
  for (int i : {14, 21, 28})
    EXPECT_EQ(c[i], UNOBSERVED_VARIANCE);
  for (int i = 0; i < 36; ++i)
  {
    if (i % 7 != 0)
    {
      EXPECT_EQ(c[i], 0.0) << "off-diagonal " << i;
    }
  }

  const auto o = imuOrientationCovariance(s);
  EXPECT_EQ(o[0], 1e-4);
  EXPECT_EQ(o[4], 1e-4);
  EXPECT_NEAR(o[8], c[35], 1e-15);  // yaw from the odometry
}

TEST(OdometryCovariance, TwistAndRateMeasuredAxesOnly)
{
  const auto t = twistCovariance();
  EXPECT_EQ(t[0], 1e-4);
  EXPECT_EQ(t[7], 1e-4);
  EXPECT_EQ(t[35], 1e-4);
  for (int i : {14, 21, 28})
    EXPECT_EQ(t[i], UNOBSERVED_VARIANCE);
  const auto r = imuAngularVelocityCovariance();
  EXPECT_EQ(r[0], UNOBSERVED_VARIANCE);
  EXPECT_EQ(r[4], UNOBSERVED_VARIANCE);
  EXPECT_EQ(r[8], 1e-4);
}

TEST(OutageLimits, TheDocumentedDefaults)
{
  // docs/base_protocol.md: u = v (telemetry timeout + watchdog) + v^2 / 2 = 0.40 m at 0.4 m/s.
  const OutageLimits l = outageLimits({0.4, 0.25, 0.45, 0.4, 0.5, 0.3});
  EXPECT_DOUBLE_EQ(l.max_speed_mps, 0.4);
  EXPECT_NEAR(l.max_curvature_1pm, std::tan(0.45) / 0.4, 1e-12);
  EXPECT_NEAR(l.unknown_motion_m, 0.4 * 0.8 + 0.08, 1e-12);
  // The faster direction counts.
  EXPECT_DOUBLE_EQ(outageLimits({0.2, 0.3, 0.45, 0.4, 0.5, 0.3}).max_speed_mps, 0.3);
}

TEST(LinkStatistics, ClosedSessionsAddUpWithTheCurrentOne)
{
  LinkStatistics s;
  LinkStats a;
  a.frames_ok = 10;
  a.crc_errors = 1;
  a.nacks = 2;
  a.telemetry_frames = 8;
  s.connected();
  s.update(a);
  EXPECT_EQ(s.total().frames_ok, 10u);
  s.lost(a);
  EXPECT_EQ(s.total().frames_ok, 10u);  // the session's counters are not counted twice
  s.connected();
  LinkStats b;
  b.frames_ok = 5;
  b.garbage_bytes = 3;
  b.sequence_gaps = 1;
  b.length_errors = 4;
  b.unknown_ids = 6;
  s.update(b);
  const LinkStats t = s.total();
  EXPECT_EQ(t.frames_ok, 15u);
  EXPECT_EQ(t.crc_errors, 1u);
  EXPECT_EQ(t.nacks, 2u);
  EXPECT_EQ(t.telemetry_frames, 8u);
  EXPECT_EQ(t.garbage_bytes, 3u);
  EXPECT_EQ(t.sequence_gaps, 1u);
  EXPECT_EQ(t.length_errors, 4u);
  EXPECT_EQ(t.unknown_ids, 6u);
  EXPECT_EQ(s.connects(), 2u);
  EXPECT_EQ(s.losses(), 1u);
}
