// Killing c167_bridge_node (SIGKILL, so it cannot send ABORT) while the rover drives: the C167
// watchdog stops the rover (test/ros/c167_watchdog.test).
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <iostream>
#include <thread>

#include "c167_test_helpers.h"
#include "rover_turn_assist/DriveCommand.h"

using namespace c167_test;

TEST(C167Watchdog, KillingTheBridgeStopsTheRover)
{
  ros::NodeHandle nh, pnh("~");
  std::string truth, link;
  ASSERT_TRUE(pnh.getParam("truth_file", truth));
  ASSERT_TRUE(pnh.getParam("c167_link", link));
  const pid_t bridge = startBridge("c167_bridge_victim", {"_port:=" + link});
  ASSERT_GT(bridge, 0);

  std::atomic<int> odom_count{0};
  ros::Subscriber odom =
      nh.subscribe<nav_msgs::Odometry>("odom", 10, [&](const nav_msgs::Odometry::ConstPtr&) { ++odom_count; });
  ASSERT_TRUE(waitFor([&] { return odom_count > 10; }, 30.0)) << "the bridge did not come up";

  // Keep commanding 0.15 m/s, as a teleoperator would, also after the bridge is gone.
  ros::Publisher drive = nh.advertise<rover_turn_assist::DriveCommand>("cmd_drive", 1);
  std::atomic<bool> publishing{true};
  std::thread teleop([&] {
    rover_turn_assist::DriveCommand cmd;
    cmd.speed_mps = 0.15;
    while (publishing && ros::ok())
    {
      drive.publish(cmd);
      ros::WallDuration(0.05).sleep();
    }
  });
  // Cruising, so that any slower sample after the kill is braking.
  const bool moving = waitFor([&] { return lastTruth(truth).speed_mps > 0.1495; }, 20.0);
  ASSERT_TRUE(moving) << "the rover did not start driving";

  const double t_kill = lastTruth(truth).t_s;
  ::kill(bridge, SIGKILL);
  ::waitpid(bridge, nullptr, 0);
  ros::WallDuration(1.5).sleep();
  publishing = false;
  teleop.join();

  double t_brake = -1.0, t_stop = -1.0;
  for (const Truth& t : readTruth(truth))
  {
    if (t.t_s < t_kill)
      continue;
    if (t_brake < 0.0 && t.speed_mps < 0.149)
      t_brake = t.t_s;
    if (t.speed_mps == 0.0)
    {
      t_stop = t.t_s;
      break;
    }
  }
  ASSERT_GE(t_stop, 0.0) << "the rover never stopped";
  // How soon is the emulator's watchdog's business, tested on its own clock in c167_emulator_test
  // (0.3 s plus braking); here, on a shared machine, only that the rover stops is asserted.
  std::cout << "watchdog: braking " << t_brake - t_kill << " s, standing " << t_stop - t_kill << " s after the kill\n";
  const Truth a = lastTruth(truth);
  ros::WallDuration(0.3).sleep();
  const Truth b = lastTruth(truth);
  EXPECT_EQ(a.pose.x_m, b.pose.x_m) << "the rover moved again";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "c167_watchdog_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
