#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rover_turn_assist/base_protocol/twist_command.h"
#include "rover_turn_assist/common/errors.h"

using rover_turn_assist::DataError;
using rover_turn_assist::base_protocol::twistToAckermann;

namespace
{
constexpr double WHEELBASE_M = 0.45;
}

TEST(TwistToAckermann, StraightAndStop)
{
  auto d = twistToAckermann(0.3, 0.0, WHEELBASE_M);
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(d->steering_rad, 0.0);
  d = twistToAckermann(0.0, 0.0, WHEELBASE_M);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->speed_mps, 0.0);
  EXPECT_EQ(d->steering_rad, 0.0);
}

TEST(TwistToAckermann, ArcKeepsTheCurvatureForwardAndInReverse)
{
  // Radius 1 m to the left: omega = v / R.
  const auto fwd = twistToAckermann(0.2, 0.2, WHEELBASE_M);
  ASSERT_TRUE(fwd);
  EXPECT_NEAR(std::tan(fwd->steering_rad) / WHEELBASE_M, 1.0, 1e-12);  // curvature 1/m
  EXPECT_GT(fwd->steering_rad, 0.0);
  // Backing up while the heading turns left needs right steering: the yaw rate v tan(delta) / L.
  const auto rev = twistToAckermann(-0.2, 0.2, WHEELBASE_M);
  ASSERT_TRUE(rev);
  EXPECT_DOUBLE_EQ(rev->speed_mps, -0.2);
  EXPECT_NEAR(rev->speed_mps * std::tan(rev->steering_rad) / WHEELBASE_M, 0.2, 1e-12);
  EXPECT_LT(rev->steering_rad, 0.0);
}

TEST(TwistToAckermann, TurnInPlaceIsRefused)
{
  EXPECT_FALSE(twistToAckermann(0.0, 0.5, WHEELBASE_M));
  EXPECT_FALSE(twistToAckermann(1e-4, -0.5, WHEELBASE_M));
}

TEST(TwistToAckermann, NonFiniteOrBadWheelbaseIsADataError)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(twistToAckermann(nan, 0.0, WHEELBASE_M), DataError);
  EXPECT_THROW(twistToAckermann(0.1, INFINITY, WHEELBASE_M), DataError);
  EXPECT_THROW(twistToAckermann(0.1, 0.1, 0.0), DataError);
}
