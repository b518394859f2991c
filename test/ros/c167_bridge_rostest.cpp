// c167_bridge_node against rover_sim (test/ros/c167_bridge.test): maneuver accuracy by ground truth,
// cancel, emergency stop, unplug/replug of the C167 link.
#include <gtest/gtest.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>

#include <algorithm>

#include <deque>
#include <iostream>
#include <mutex>

#include "c167_test_helpers.h"
#include "rover_turn_assist/DriveCommand.h"
#include "rover_turn_assist/SetTilt.h"

using namespace c167_test;

namespace
{
std::string truthFile()
{
  std::string p;
  ros::NodeHandle("~").getParam("truth_file", p);
  return p;
}

struct OdomSample
{
  ros::WallTime received;
  double x, y;
};

class C167Bridge : public ::testing::Test
{
protected:
  void SetUp() override
  {
    client_ = std::make_unique<ManeuverClient>("execute_maneuver", true);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0))) << "no execute_maneuver server";
    odom_sub_ = nh_.subscribe<nav_msgs::Odometry>("odom", 100, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      odom_.push_back({ros::WallTime::now(), m->pose.pose.position.x, m->pose.pose.position.y});
      if (odom_.size() > 5000)
        odom_.pop_front();
    });
    ASSERT_TRUE(waitFor([this] { return odomCount() > 10; }, 30.0)) << "no odometry from the bridge";
  }

  std::size_t odomCount()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return odom_.size();
  }

  bool trigger(const std::string& service, std::string* message = nullptr)
  {
    std_srvs::Trigger srv;
    if (!ros::service::waitForService(service, 5000) || !ros::service::call(service, srv))
      return false;
    if (message)
      *message = srv.response.message;
    return srv.response.success;
  }

  actionlib::SimpleClientGoalState run(const rover_turn_assist::Maneuver& m, double timeout_s,
                                       rover_turn_assist::ExecuteManeuverResult* result = nullptr)
  {
    return runManeuver(*client_, m, timeout_s, result);
  }

  ros::NodeHandle nh_;
  std::unique_ptr<ManeuverClient> client_;
  ros::Subscriber odom_sub_;
  std::mutex mutex_;
  std::deque<OdomSample> odom_;
};

// A hand-written seven-segment turn (forward/reverse arcs and straights) in free space.
rover_turn_assist::Maneuver sevenAtomic()
{
  return maneuver({{{1, 0.40, 0.35}},
                   {{1, 0.0, 0.15}},
                   {{-1, -0.42, 0.40}},
                   {{-1, 0.0, 0.10}},
                   {{1, 0.45, 0.30}},
                   {{1, 0.0, 0.20}},
                   {{-1, -0.20, 0.25}}},
                  7);
}
}  // namespace

TEST_F(C167Bridge, SevenSegmentManeuverEndsOnItsGoalByGroundTruth)
{
  const std::string truth = truthFile();
  const Truth start = lastTruth(truth);
  const auto m = sevenAtomic();
  rover_turn_assist::ExecuteManeuverResult result;
  EXPECT_EQ(run(m, 120.0, &result), actionlib::SimpleClientGoalState::SUCCEEDED) << result.message;
  EXPECT_TRUE(result.success);
  ros::WallDuration(0.1).sleep();  // a few more truth lines
  const Truth end = lastTruth(truth);
  const bp::PlanarPose actual = bp::relativePose(start.pose, end.pose);
  const bp::PlanarPose planned = plannedEnd(m);
  const double position_error = std::hypot(actual.x_m - planned.x_m, actual.y_m - planned.y_m);
  const double heading_error = std::abs(std::remainder(actual.yaw_rad - planned.yaw_rad, 2 * M_PI));
  std::cout << "maneuver end error by ground truth: " << position_error << " m, " << heading_error << " rad\n";
  EXPECT_LE(position_error, 0.05);
  EXPECT_LE(heading_error, 3.0 * M_PI / 180.0);
  EXPECT_EQ(end.collisions, 0.0);
  EXPECT_EQ(end.speed_mps, 0.0);
  // The bridge's own odometry agrees with the ground truth as well (no slip on a flat floor).
  EXPECT_LE(result.final_position_error_m, 0.05);
}

TEST_F(C167Bridge, CancelStopsTheRoverWithinAThirdOfASecond)
{
  const std::string truth = truthFile();
  rover_turn_assist::ExecuteManeuverGoal goal;
  goal.maneuver = maneuver({{{1, 0.0, 2.0}}}, 8);
  client_->sendGoal(goal);
  ASSERT_TRUE(waitFor([&] { return lastTruth(truth).speed_mps > 0.1; }, 20.0)) << "the rover did not start";
  const double t_cancel = lastTruth(truth).t_s;
  client_->cancelGoal();
  ASSERT_TRUE(client_->waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client_->getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  ros::WallDuration(0.2).sleep();
  double t_stop = -1.0;
  for (const Truth& t : readTruth(truth))
    if (t.t_s >= t_cancel && t.speed_mps == 0.0)
    {
      t_stop = t.t_s;
      break;
    }
  ASSERT_GE(t_stop, 0.0) << "the rover never stopped";
  std::cout << "cancel: standing " << t_stop - t_cancel << " s after the cancel\n";
  EXPECT_LE(t_stop - t_cancel, 0.3);
}

TEST_F(C167Bridge, EmergencyStopBlocksTheNextManeuverUntilCleared)
{
  const std::string truth = truthFile();
  ASSERT_TRUE(trigger("emergency_stop"));
  const Truth before = lastTruth(truth);
  rover_turn_assist::ExecuteManeuverResult result;
  EXPECT_EQ(run(maneuver({{{1, 0.0, 0.1}}}, 9), 10.0, &result), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(result.message.find("emergency"), std::string::npos) << result.message;
  // Teleop is refused as well.
  ros::Publisher drive = nh_.advertise<rover_turn_assist::DriveCommand>("cmd_drive", 1);
  rover_turn_assist::DriveCommand cmd;
  cmd.speed_mps = 0.2;
  for (int i = 0; i < 10; ++i)
  {
    drive.publish(cmd);
    ros::WallDuration(0.05).sleep();
  }
  const Truth after = lastTruth(truth);
  EXPECT_EQ(after.pose.x_m, before.pose.x_m);
  EXPECT_EQ(after.pose.y_m, before.pose.y_m);

  std::string message;
  ASSERT_TRUE(trigger("clear_emergency_stop", &message)) << message;
  EXPECT_EQ(run(maneuver({{{1, 0.0, 0.1}}}, 10), 30.0, &result), actionlib::SimpleClientGoalState::SUCCEEDED)
      << result.message;
}

TEST_F(C167Bridge, ManeuverAboveTheCurvatureLimitIsRejectedBeforeAnythingMoves)
{
  const std::string truth = truthFile();
  const Truth before = lastTruth(truth);
  auto m = maneuver({{{1, 0.2, 0.3}}, {{1, 0.6, 0.3}}}, 11);  // 0.6 rad is beyond the 0.45 rad limit
  rover_turn_assist::ExecuteManeuverResult result;
  EXPECT_EQ(run(m, 10.0, &result), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(result.message.find("segment 1"), std::string::npos) << result.message;
  ros::WallDuration(0.3).sleep();
  const Truth after = lastTruth(truth);
  EXPECT_EQ(after.pose.x_m, before.pose.x_m);
  EXPECT_EQ(after.pose.yaw_rad, before.pose.yaw_rad);
}

TEST_F(C167Bridge, SetTiltWaitsForTheServoAndTheJointFollows)
{
  const std::string truth = truthFile();
  std::mutex m;
  double tilt_joint = 1e9;
  ros::Subscriber js =
      nh_.subscribe<sensor_msgs::JointState>("joint_states", 10, [&](const sensor_msgs::JointState::ConstPtr& msg) {
        for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i)
          if (msg->name[i] == "tilt_joint")
          {
            std::lock_guard<std::mutex> lock(m);
            tilt_joint = msg->position[i];
          }
      });
  ASSERT_TRUE(ros::service::waitForService("set_tilt_angle", 5000));
  rover_turn_assist::SetTilt srv;
  srv.request.angle_rad = -0.35;
  srv.request.wait = true;
  ASSERT_TRUE(ros::service::call("set_tilt_angle", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NEAR(srv.response.reached_angle_rad, -0.35, 0.005);
  ros::WallDuration(0.1).sleep();
  EXPECT_NEAR(lastTruth(truth).tilt_rad, -0.35, 0.005);
  EXPECT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return std::abs(tilt_joint + 0.35) < 0.005;
      },
      5.0));

  srv.request.angle_rad = 0.5;  // beyond the +10 deg limit
  ASSERT_TRUE(ros::service::call("set_tilt_angle", srv));
  EXPECT_FALSE(srv.response.success);
  srv.request.angle_rad = 0.0;
  ASSERT_TRUE(ros::service::call("set_tilt_angle", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
}

TEST_F(C167Bridge, PublishesImuBatteryJointStatesAndDiagnostics)
{
  std::mutex m;
  sensor_msgs::Imu imu;
  sensor_msgs::BatteryState battery;
  sensor_msgs::JointState joints;
  int diag_level = -1;
  bool got_imu = false, got_battery = false, got_joints = false;
  ros::Subscriber a = nh_.subscribe<sensor_msgs::Imu>("imu", 5, [&](const sensor_msgs::Imu::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(m);
    imu = *msg;
    got_imu = true;
  });
  ros::Subscriber b =
      nh_.subscribe<sensor_msgs::BatteryState>("battery", 5, [&](const sensor_msgs::BatteryState::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(m);
        battery = *msg;
        got_battery = true;
      });
  ros::Subscriber c =
      nh_.subscribe<sensor_msgs::JointState>("joint_states", 5, [&](const sensor_msgs::JointState::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(m);
        joints = *msg;
        got_joints = true;
      });
  ros::Subscriber d = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 5, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(m);
        for (const auto& s : msg->status)
          if (s.name.find("C167 link") != std::string::npos)
            diag_level = s.level;
      });
  ASSERT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return got_imu && got_battery && got_joints && diag_level >= 0;
      },
      10.0));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(imu.header.frame_id, "base_link");
  EXPECT_NEAR(imu.orientation.x, 0.0, 1e-6);  // flat floor: no roll
  EXPECT_NEAR(imu.orientation.y, 0.0, 1e-6);  // no pitch
  EXPECT_GT(battery.voltage, 11.0);
  EXPECT_LT(battery.voltage, 13.0);
  for (const char* name :
       {"tilt_joint", "front_left_steering_joint", "front_right_steering_joint", "rear_left_wheel_joint",
        "rear_right_wheel_joint", "front_left_wheel_joint", "front_right_wheel_joint"})
    EXPECT_NE(std::find(joints.name.begin(), joints.name.end(), name), joints.name.end()) << name;
  EXPECT_EQ(joints.name.size(), joints.position.size());
  EXPECT_EQ(diag_level, diagnostic_msgs::DiagnosticStatus::OK);
}

TEST_F(C167Bridge, UnplugReplugResumesTelemetryAndOdometryDoesNotJump)
{
  std::string fifo;
  ros::NodeHandle("~").getParam("control_fifo", fifo);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    odom_.clear();
  }
  ASSERT_TRUE(waitFor([this] { return odomCount() > 5; }, 10.0));
  ASSERT_TRUE(control(fifo, "unplug c167 1.5"));
  // Find the gap in the odometry stream, then wait for it to be followed by steady telemetry.
  std::size_t gap_at = 0;
  const auto resumed = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 1; i < odom_.size(); ++i)
      if ((odom_[i].received - odom_[i - 1].received).toSec() > 0.5)
        gap_at = i;
    return gap_at > 0 && odom_.size() > gap_at + 50;
  };
  ASSERT_TRUE(waitFor(resumed, 30.0)) << "telemetry did not resume after the replug";
  std::lock_guard<std::mutex> lock(mutex_);
  const OdomSample& before = odom_[gap_at - 1];
  const OdomSample& after = odom_[gap_at];
  EXPECT_LE(std::hypot(after.x - before.x, after.y - before.y), 0.005);
  EXPECT_GE((after.received - before.received).toSec(), 1.0) << "the unplug was not noticed";
}

TEST_F(C167Bridge, ManeuverAfterTheReplugSucceeds)
{
  rover_turn_assist::ExecuteManeuverResult result;
  EXPECT_EQ(run(maneuver({{{-1, 0.3, 0.2}}}, 12), 30.0, &result), actionlib::SimpleClientGoalState::SUCCEEDED)
      << result.message;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "c167_bridge_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
