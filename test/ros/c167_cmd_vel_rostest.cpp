// c167_cmd_vel.test: geometry_msgs/Twist teleop by ground truth: straight, an arc of the asked
// curvature, the command timeout stops the rover, a turn in place is refused.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>

#include <atomic>
#include <cmath>

#include "c167_test_helpers.h"

using namespace c167_test;

namespace
{
constexpr double PERIOD_S = 0.05;  // a joystick's 20 Hz

std::string truthFile()
{
  std::string p;
  ros::NodeHandle("~").getParam("truth_file", p);
  return p;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

class CmdVel : public ::testing::Test
{
protected:
  void SetUp() override
  {
    pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    odom_sub_ = nh_.subscribe<nav_msgs::Odometry>("odom", 10, [this](const nav_msgs::Odometry::ConstPtr&) { ++odom_; });
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
          for (const auto& status : a->status)
            for (const auto& kv : status.values)
              if (kv.key == "refused commands")
                refused_ = std::stoi(kv.value);
        });
    ASSERT_TRUE(waitFor([this] { return odom_ > 10 && pub_.getNumSubscribers() > 0; }, 30.0))
        << "no odometry from the bridge or it does not subscribe to cmd_vel";
    ASSERT_TRUE(atRest()) << "the rover did not come to rest before the test";
  }

  void drive(double v_mps, double omega_rad_s, double duration_s)
  {
    geometry_msgs::Twist t;
    t.linear.x = v_mps;
    t.angular.z = omega_rad_s;
    for (int i = 0; i < static_cast<int>(duration_s / PERIOD_S); ++i)
    {
      pub_.publish(t);
      ros::WallDuration(PERIOD_S).sleep();
    }
  }

  // Two truth samples a second apart at the same pose, within a bounded wait.
  bool atRest()
  {
    return waitFor(
        [this] {
          const Truth a = lastTruth(truthFile());
          ros::WallDuration(1.0).sleep();
          const Truth b = lastTruth(truthFile());
          return a.pose.x_m == b.pose.x_m && a.pose.y_m == b.pose.y_m && a.pose.yaw_rad == b.pose.yaw_rad;
        },
        20.0);
  }

  ros::NodeHandle nh_;
  ros::Publisher pub_;
  ros::Subscriber odom_sub_, diag_sub_;
  std::atomic<int> odom_{0};
  std::atomic<int> refused_{-1};  ///< the bridge's "refused commands" diagnostic
};
}  // namespace

TEST_F(CmdVel, ForwardDrivesStraightAndAZeroTwistStops)
{
  const Truth before = lastTruth(truthFile());
  drive(0.2, 0.0, 2.0);
  drive(0.0, 0.0, 0.5);
  ASSERT_TRUE(atRest());
  const Truth after = lastTruth(truthFile());
  const double dx = after.pose.x_m - before.pose.x_m, dy = after.pose.y_m - before.pose.y_m;
  const double c = std::cos(before.pose.yaw_rad), s = std::sin(before.pose.yaw_rad);
  EXPECT_GT(c * dx + s * dy, 0.2);              // forward, most of 2 s at 0.2 m/s
  EXPECT_LT(std::abs(-s * dx + c * dy), 0.02);  // no drift sideways
  EXPECT_LT(std::abs(wrap(after.pose.yaw_rad - before.pose.yaw_rad)), 1.0 * M_PI / 180.0);
}

TEST_F(CmdVel, AnArcHasTheAskedCurvature)
{
  const double radius_m = 1.2;
  const Truth before = lastTruth(truthFile());
  drive(0.2, 0.2 / radius_m, 4.0);
  drive(0.0, 0.0, 0.5);
  ASSERT_TRUE(atRest());
  const Truth after = lastTruth(truthFile());
  const double turned = wrap(after.pose.yaw_rad - before.pose.yaw_rad);
  ASSERT_GT(turned, 0.2) << "the rover did not turn left";
  // base_link (rear axle) moves on the circle: chord = 2 R sin(turned / 2).
  const double chord = std::hypot(after.pose.x_m - before.pose.x_m, after.pose.y_m - before.pose.y_m);
  EXPECT_NEAR(chord / (2.0 * std::sin(turned / 2.0)), radius_m, 0.1 * radius_m);
}

TEST_F(CmdVel, WhenCommandsStopComingTheRoverStops)
{
  drive(0.2, 0.0, 1.0);  // then silence: the bridge's cmd_timeout_s stops the rover
  EXPECT_TRUE(atRest()) << "the rover kept moving without commands";
}

TEST_F(CmdVel, ATurnInPlaceIsRefused)
{
  ASSERT_TRUE(waitFor([this] { return refused_ >= 0; }, 10.0)) << "no refused-commands diagnostic";
  const int refused_before = refused_;
  const Truth before = lastTruth(truthFile());
  drive(0.0, 0.5, 1.5);
  EXPECT_TRUE(waitFor([&] { return refused_ > refused_before; }, 10.0)) << "the bridge did not count a refusal";
  ASSERT_TRUE(atRest());
  const Truth after = lastTruth(truthFile());
  EXPECT_EQ(after.pose.x_m, before.pose.x_m);
  EXPECT_EQ(after.pose.y_m, before.pose.y_m);
  EXPECT_EQ(after.pose.yaw_rad, before.pose.yaw_rad);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "c167_cmd_vel_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
