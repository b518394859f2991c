#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/ros_io/laser_scan.h"

using namespace rover_turn_assist;

TEST(LaserScanConversion, EveryFieldAndTheRangesAsTheyAre)
{
  sensor_msgs::LaserScan s;
  s.angle_min = -2.0f;
  s.angle_increment = 0.0061f;
  s.time_increment = 9.77e-5f;
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  // REP-117: -inf too close, +inf no return, NaN an error; all kept for the projection to judge.
  s.ranges = {1.0f, -INFINITY, INFINITY, NAN, 0.01f, 7.0f};
  const cloud::ScanRays r = ros_io::toScanRays(s);
  EXPECT_EQ(r.angle_min_rad, s.angle_min);
  EXPECT_EQ(r.angle_increment_rad, s.angle_increment);
  EXPECT_EQ(r.time_increment_s, s.time_increment);
  EXPECT_EQ(r.range_min_m, s.range_min);
  EXPECT_EQ(r.range_max_m, s.range_max);
  ASSERT_EQ(r.ranges_m.size(), s.ranges.size());
  EXPECT_EQ(r.ranges_m[0], 1.0f);
  EXPECT_TRUE(std::isinf(r.ranges_m[1]) && r.ranges_m[1] < 0);
  EXPECT_TRUE(std::isinf(r.ranges_m[2]) && r.ranges_m[2] > 0);
  EXPECT_TRUE(std::isnan(r.ranges_m[3]));
  EXPECT_EQ(r.ranges_m[4], 0.01f);
  EXPECT_EQ(r.ranges_m[5], 7.0f);
}
