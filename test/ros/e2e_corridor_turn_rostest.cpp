// End to end in rover_sim's corridor_turn: the scripted operator sweeps, sends the goal "1 m
// ahead, heading reversed" (the reversed rover must stand on ground the sweep saw: behind the
// rover nothing has been seen), waits for the preview and has it executed (confirmed, or by
// auto_execute behind the delay relay). Ground truth from rover_sim's truth file decides.
// Other scenes (e2e_t_junction.test, e2e_boulder_ground.test) set the goal with the private
// parameters goal_dx_m, goal_dy_m, goal_dyaw_deg.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rover_turn_assist/nodes/operator_script.h"
#include "truth_file.h"

using rover_turn_assist::test::readTruth;

TEST(EndToEnd, CorridorTurnReachesTheReversedHeadingWithoutCollision)
{
  ros::NodeHandle pnh("~");
  std::string truth_path;
  ASSERT_TRUE(pnh.getParam("truth_file", truth_path));

  rover_turn_assist::teleop::MissionOptions options;
  options.sweep = true;
  double dx = 1.0, dy = 0.0, dyaw_deg = 180.0;
  pnh.getParam("goal_dx_m", dx);
  pnh.getParam("goal_dy_m", dy);
  pnh.getParam("goal_dyaw_deg", dyaw_deg);
  options.goal_relative = {dx, dy, dyaw_deg * M_PI / 180.0};
  options.relative_goal_set = true;
  options.execute = true;
  options.stage_timeout_s = 120.0;
  rover_turn_assist::nodes::OperatorScript script(ros::NodeHandle(), options);
  auto report = script.run();
  // Where a sweep's map leaves no maneuver, the operator takes a new sweep and sends the goal
  // again (once); nothing has moved the rover yet.
  const bool no_preview = std::any_of(report.stages.begin(), report.stages.end(),
                                      [](const auto& s) { return s.name == "preview" && !s.ok; });
  if (no_preview)
  {
    for (const auto& stage : report.stages)
      std::printf("first mission: %s %s: %s\n", stage.name.c_str(), stage.ok ? "ok" : "FAILED", stage.message.c_str());
    rover_turn_assist::nodes::OperatorScript retry(ros::NodeHandle(), options);
    report = retry.run();
  }
  for (const auto& stage : report.stages)
    EXPECT_TRUE(stage.ok) << stage.name << ": " << stage.message;
  ASSERT_TRUE(report.success);

  const auto truth = readTruth(truth_path);
  ASSERT_GE(truth.size(), 2u) << "no ground truth in " << truth_path;
  // map = odom = the rover's start pose in the scene (identity map -> odom, odometry from zero).
  const auto& start = truth.front().pose;
  const auto goal_world = rover_turn_assist::teleop::compose(start, report.goal);
  const auto& end = truth.back();
  const double position_error_m = std::hypot(end.pose.x_m - goal_world.x_m, end.pose.y_m - goal_world.y_m);
  const double heading_error_rad = std::abs(rover_turn_assist::teleop::angleDiff(end.pose.yaw_rad, goal_world.yaw_rad));
  EXPECT_LE(position_error_m, 0.10);
  EXPECT_LE(heading_error_rad, 5.0 * M_PI / 180.0);
  EXPECT_EQ(end.collisions, 0);
  // The maneuver must really have moved the rover, not ended where it began.
  EXPECT_GT(std::hypot(end.pose.x_m - start.x_m, end.pose.y_m - start.y_m) +
                std::abs(rover_turn_assist::teleop::angleDiff(end.pose.yaw_rad, start.yaw_rad)),
            0.5 * (std::hypot(dx, dy) + std::abs(dyaw_deg) * M_PI / 180.0));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "e2e_corridor_turn_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
