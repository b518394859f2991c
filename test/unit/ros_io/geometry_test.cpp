#include <gtest/gtest.h>

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include <cmath>

#include "rover_turn_assist/ros_io/geometry.h"

using namespace rover_turn_assist::ros_io;

TEST(GeometryConversion, RollPitchYawRoundTrip)
{
  const geometry_msgs::Quaternion q = toQuaternionMsg(0.1, -0.2, 2.5);
  EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-12);
  double roll, pitch, yaw;
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(roll, pitch, yaw);
  EXPECT_NEAR(roll, 0.1, 1e-12);
  EXPECT_NEAR(pitch, -0.2, 1e-12);
  EXPECT_NEAR(yaw, 2.5, 1e-12);
}

TEST(GeometryConversion, YawIsARotationAboutZ)
{
  const geometry_msgs::Quaternion q = yawToQuaternionMsg(-M_PI / 2);
  EXPECT_NEAR(q.x, 0.0, 1e-15);
  EXPECT_NEAR(q.y, 0.0, 1e-15);
  EXPECT_NEAR(q.z, -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-12);
}
