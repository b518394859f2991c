#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/teleop/mission_options.h"

using rover_turn_assist::ConfigError;
using namespace rover_turn_assist::teleop;

TEST(MissionOptions, DefaultsRunTheWholeMission)
{
  const MissionOptions o = parseMissionArgs({});
  EXPECT_TRUE(o.sweep);
  EXPECT_TRUE(o.execute);
  EXPECT_FALSE(o.second_sweep);
  EXPECT_FALSE(o.goal.has_value());
  EXPECT_FALSE(o.relative_goal_set);
  EXPECT_EQ(o.frame, "map");
}

TEST(MissionOptions, ParsesGoalsInDegrees)
{
  const MissionOptions a = parseMissionArgs({"--goal", "1.5,-2,90", "--second-sweep", "--report", "r.json"});
  ASSERT_TRUE(a.goal.has_value());
  EXPECT_DOUBLE_EQ(a.goal->x_m, 1.5);
  EXPECT_DOUBLE_EQ(a.goal->y_m, -2.0);
  EXPECT_NEAR(a.goal->yaw_rad, M_PI / 2.0, 1e-12);
  EXPECT_TRUE(a.second_sweep);
  EXPECT_EQ(a.report_path, "r.json");
  const MissionOptions b = parseMissionArgs({"--goal-relative", "0,0,180", "--no-execute", "--no-sweep"});
  EXPECT_TRUE(b.relative_goal_set);
  EXPECT_NEAR(b.goal_relative.yaw_rad, M_PI, 1e-12);
  EXPECT_FALSE(b.execute);
  EXPECT_FALSE(b.sweep);
}

TEST(MissionOptions, RejectsBadInput)
{
  EXPECT_THROW(parseMissionArgs({"--goal"}), ConfigError);
  EXPECT_THROW(parseMissionArgs({"--goal", "1,2"}), ConfigError);
  EXPECT_THROW(parseMissionArgs({"--goal", "1,x,3"}), ConfigError);
  EXPECT_THROW(parseMissionArgs({"--goal", "1,2,nan"}), ConfigError);
  EXPECT_THROW(parseMissionArgs({"--stage-timeout-s", "0"}), ConfigError);
  EXPECT_THROW(parseMissionArgs({"--goal", "1,2,3", "--goal-relative", "0,0,180"}), ConfigError);
  EXPECT_THROW(parseMissionArgs({"--fly"}), ConfigError);
}

TEST(MissionOptions, ComposeAppliesTheRelativePoseInTheBaseFrame)
{
  const Pose2D p = compose({1.0, 2.0, M_PI / 2.0}, {0.5, 0.0, M_PI});
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 2.5, 1e-12);
  EXPECT_NEAR(p.yaw_rad, -M_PI / 2.0, 1e-12);
}

TEST(MissionOptions, AngleDiffWraps)
{
  EXPECT_NEAR(angleDiff(3.1, -3.1), 6.2 - 2.0 * M_PI, 1e-12);
  EXPECT_NEAR(angleDiff(0.5, 0.2), 0.3, 1e-12);
  EXPECT_NEAR(angleDiff(M_PI, -M_PI), 0.0, 1e-12);
  EXPECT_NEAR(angleDiff(-M_PI / 2.0, M_PI / 2.0), M_PI, 1e-12);
}
