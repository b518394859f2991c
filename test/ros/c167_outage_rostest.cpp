// Odometry across C167 link outages (test/ros/c167_outage.test): an unplug while a maneuver runs
// keeps the motion made without the link, so a goal driven afterwards ends on its ground-truth
// pose; a power cycle starts a fresh reference with a warning; a bridge killed while driving and
// started again continues the odometry.
#include <gtest/gtest.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Log.h>
#include <signal.h>
#include <sys/wait.h>

#include <iostream>
#include <map>
#include <mutex>

#include "c167_test_helpers.h"

using namespace c167_test;

namespace
{
// Odometry against ground truth after a drive of about half a metre, fault-free or across an
// outage: the emulated floor does not slip, so what remains is encoder quantisation (0.5 mm ticks:
// 1.4 mrad of heading per tick over the track, at most two ticks between two readings) and the
// step model. Stated bound of docs/base_protocol.md.
constexpr double ODOM_BOUND_M = 0.003;
constexpr double ODOM_BOUND_RAD = 0.2 * M_PI / 180.0;
// The goal after the outage (issue 22).
constexpr double GOAL_BOUND_M = 0.01;
constexpr double GOAL_BOUND_RAD = 1.0 * M_PI / 180.0;

std::string param(const std::string& name)
{
  std::string p;
  ros::NodeHandle("~").getParam(name, p);
  return p;
}

pid_t g_bridge = -1;

void startTheBridge()
{
  g_bridge = startBridge("c167_bridge", {"_port:=" + param("c167_link"), "_maneuver_speed_mps:=0.3"});
}

void stopTheBridge(int signal)
{
  ::kill(g_bridge, signal);
  ::waitpid(g_bridge, nullptr, 0);
  g_bridge = -1;
}

struct Error
{
  double position_m;
  double heading_rad;
};

Error error(const bp::PlanarPose& a, const bp::PlanarPose& b)
{
  return {std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), std::abs(std::remainder(a.yaw_rad - b.yaw_rad, 2.0 * M_PI))};
}

// An arc then a straight from `from` to `to` (both in one frame): the arc turns the whole heading
// difference, and its radius and the straight's length follow in closed form.
rover_turn_assist::Maneuver arcThenStraight(const bp::PlanarPose& from, const bp::PlanarPose& to, std::uint32_t id)
{
  const bp::PlanarPose g = bp::relativePose(from, to);
  const double d = g.yaw_rad;
  const double det = 1.0 - std::cos(d);
  const double radius = (g.x_m * std::sin(d) - g.y_m * std::cos(d)) / det;
  const double straight = (g.y_m * std::sin(d) - g.x_m * (1.0 - std::cos(d))) / det;
  const double arc = d * radius;
  const double steering = std::atan(geometry().wheelbase_m / radius);
  return maneuver(
      {{{arc < 0 ? -1.0 : 1.0, steering, std::abs(arc)}}, {{straight < 0 ? -1.0 : 1.0, 0.0, std::abs(straight)}}}, id);
}

class C167Outage : public ::testing::Test
{
protected:
  void SetUp() override
  {
    connect();
    odom_sub_ = nh_.subscribe<nav_msgs::Odometry>("odom", 100, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto& q = m->pose.pose.orientation;
      odom_ = {m->pose.pose.position.x, m->pose.pose.position.y,
               std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))};
      odom_speed_ = m->twist.twist.linear.x;
      odom_received_ = ros::WallTime::now();
    });
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& s : msg->status)
            if (s.name.find("C167 link") != std::string::npos)
              for (const auto& kv : s.values)
                link_diag_[kv.key] = kv.value;
        });
    rosout_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (m->level == rosgraph_msgs::Log::WARN && m->name.find("c167_bridge") != std::string::npos)
        warnings_.push_back(m->msg);
    });
    ASSERT_TRUE(waitFor([this] { return received() > ros::WallTime(0); }, 30.0)) << "no odometry";
  }

  void connect()
  {
    client_ = std::make_unique<ManeuverClient>("execute_maneuver", true);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0))) << "no execute_maneuver server";
  }

  ros::WallTime received()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return odom_received_;
  }
  bp::PlanarPose odom()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return odom_;
  }
  std::string diag(const std::string& key)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = link_diag_.find(key);
    return it == link_diag_.end() ? std::string() : it->second;
  }

  /// Both the odometry and the ground truth show the rover standing.
  bool standing()
  {
    const Truth t = lastTruth(truth_);
    std::lock_guard<std::mutex> lock(mutex_);
    return t.speed_mps == 0.0 && odom_speed_ == 0.0 && (ros::WallTime::now() - odom_received_).toSec() < 0.2;
  }

  /// The FIFO command takes the link down: wait until it is back and odometry flows again.
  void cutLinkAndWait(const std::string& command)
  {
    const ros::WallTime cut = ros::WallTime::now();
    ASSERT_TRUE(control(fifo_, command));
    ASSERT_TRUE(waitFor([&] { return (received() - cut).toSec() > 1.0; }, 30.0)) << "the link did not come back";
    ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  }

  /// Odometry against ground truth: the motion since (odom0, truth0), both taken standing.
  Error odomError(const bp::PlanarPose& odom0, const Truth& truth0)
  {
    const bp::PlanarPose by_odom = bp::relativePose(odom0, odom());
    const bp::PlanarPose by_truth = bp::relativePose(truth0.pose, lastTruth(truth_).pose);
    return error(by_odom, by_truth);
  }

  ros::NodeHandle nh_;
  std::string truth_ = param("truth_file");
  std::string fifo_ = param("control_fifo");
  std::unique_ptr<ManeuverClient> client_;
  ros::Subscriber odom_sub_, diag_sub_, rosout_sub_;
  std::mutex mutex_;
  bp::PlanarPose odom_;
  double odom_speed_ = 0.0;
  ros::WallTime odom_received_;
  std::map<std::string, std::string> link_diag_;
  std::vector<std::string> warnings_;
};
}  // namespace

TEST_F(C167Outage, UnplugWhileDrivingKeepsTheMotionAndTheNextGoalIsReached)
{
  rover_turn_assist::ExecuteManeuverResult result;
  // Fault-free: a 0.5 m arc, about what the interrupted drive below covers.
  ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  bp::PlanarPose odom0 = odom();
  Truth truth0 = lastTruth(truth_);
  ASSERT_EQ(runManeuver(*client_, maneuver({{{1, 0.3, 0.5}}}, 1), 60.0, &result),
            actionlib::SimpleClientGoalState::SUCCEEDED)
      << result.message;
  ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  const Error fault_free = odomError(odom0, truth0);
  std::cout << "fault-free 0.5 m: odometry - truth " << fault_free.position_m << " m, " << fault_free.heading_rad
            << " rad\n";
  EXPECT_LE(fault_free.position_m, ODOM_BOUND_M);
  EXPECT_LE(fault_free.heading_rad, ODOM_BOUND_RAD);

  // Unplug the C167 for 2 s, 0.35 m into a 1 m arc + 0.3 m straight at 0.3 m/s: the rover runs on
  // until its watchdog and brakes, about 0.14 m without a link.
  odom0 = odom();
  truth0 = lastTruth(truth_);
  const auto interrupted = maneuver({{{1, 0.3, 1.0}}, {{1, 0.0, 0.3}}}, 2);
  const bp::PlanarPose goal_odom = bp::composePose(odom0, plannedEnd(interrupted));
  const bp::PlanarPose goal_truth = bp::composePose(truth0.pose, plannedEnd(interrupted));
  rover_turn_assist::ExecuteManeuverGoal goal;
  goal.maneuver = interrupted;
  client_->sendGoal(goal);
  ASSERT_TRUE(waitFor([&] { return error(odom0, odom()).position_m >= 0.35; }, 30.0));
  cutLinkAndWait("unplug c167 2");
  ASSERT_TRUE(client_->waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client_->getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client_->getResult()->message.find("C167 link lost"), std::string::npos) << client_->getResult()->message;
  const Error outage = odomError(odom0, truth0);
  const double driven = error(truth0.pose, lastTruth(truth_).pose).position_m;
  std::cout << "across the outage (" << driven << " m driven): odometry - truth " << outage.position_m << " m, "
            << outage.heading_rad << " rad\n";
  EXPECT_GT(driven, 0.45);  // the link was cut while driving, and the rover went on without it
  EXPECT_LE(outage.position_m, ODOM_BOUND_M);
  EXPECT_LE(outage.heading_rad, ODOM_BOUND_RAD);
  ASSERT_TRUE(waitFor([this] { return diag("odometry outages bridged") == "1"; }, 5.0))
      << diag("odometry outages bridged");
  EXPECT_EQ(diag("odometry last reconnect"), "bridged");
  EXPECT_EQ(diag("odometry fresh references"), "0");

  // The interrupted maneuver's goal, planned again from the odometry pose, by ground truth.
  ASSERT_EQ(runManeuver(*client_, arcThenStraight(odom(), goal_odom, 3), 60.0, &result),
            actionlib::SimpleClientGoalState::SUCCEEDED)
      << result.message;
  ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  const Error at_goal = error(lastTruth(truth_).pose, goal_truth);
  std::cout << "goal after the outage, by ground truth: " << at_goal.position_m << " m, " << at_goal.heading_rad
            << " rad\n";
  EXPECT_LE(at_goal.position_m, GOAL_BOUND_M);
  EXPECT_LE(at_goal.heading_rad, GOAL_BOUND_RAD);
}

TEST_F(C167Outage, PowerCycleStartsAFreshReferenceWithAWarning)
{
  ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  const bp::PlanarPose before = odom();
  cutLinkAndWait("powercycle c167 1");
  const Error jump = error(before, odom());
  EXPECT_EQ(jump.position_m, 0.0);
  EXPECT_EQ(jump.heading_rad, 0.0);
  ASSERT_TRUE(waitFor([this] { return diag("odometry fresh references") == "1"; }, 5.0))
      << diag("odometry fresh references");
  EXPECT_EQ(diag("odometry last reconnect"), "C167 power cycle");
  ASSERT_TRUE(waitFor(
      [this] {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& w : warnings_)
          if (w.find("fresh reference") != std::string::npos && w.find("C167 power cycle") != std::string::npos)
            return true;
        return false;
      },
      5.0))
      << "no warning on /rosout";

  // The new counters are the reference: odometry follows the next drive again.
  const bp::PlanarPose odom0 = odom();
  const Truth truth0 = lastTruth(truth_);
  rover_turn_assist::ExecuteManeuverResult result;
  ASSERT_EQ(runManeuver(*client_, maneuver({{{-1, -0.2, 0.3}}}, 4), 60.0, &result),
            actionlib::SimpleClientGoalState::SUCCEEDED)
      << result.message;
  ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  const Error after = odomError(odom0, truth0);
  EXPECT_LE(after.position_m, ODOM_BOUND_M);
  EXPECT_LE(after.heading_rad, ODOM_BOUND_RAD);
}

TEST_F(C167Outage, BridgeKilledWhileDrivingAndStartedAgainContinuesTheOdometry)
{
  ASSERT_TRUE(waitFor([this] { return standing(); }, 10.0));
  const bp::PlanarPose odom0 = odom();
  const Truth truth0 = lastTruth(truth_);
  rover_turn_assist::ExecuteManeuverGoal goal;
  goal.maneuver = maneuver({{{1, -0.3, 1.0}}}, 5);
  client_->sendGoal(goal);
  ASSERT_TRUE(waitFor([&] { return error(odom0, odom()).position_m >= 0.3; }, 30.0));
  // No ABORT, no last checkpoint: the C167 watchdog stops the rover.
  stopTheBridge(SIGKILL);
  const ros::WallTime killed = ros::WallTime::now();
  ASSERT_TRUE(waitFor([this] { return lastTruth(truth_).speed_mps == 0.0; }, 10.0));
  startTheBridge();
  connect();
  ASSERT_TRUE(waitFor([&] { return received() > killed && standing(); }, 30.0)) << "no odometry from the new bridge";
  const Error restart = odomError(odom0, truth0);
  const double driven = error(truth0.pose, lastTruth(truth_).pose).position_m;
  std::cout << "across the restart (" << driven << " m driven): odometry - truth " << restart.position_m << " m, "
            << restart.heading_rad << " rad\n";
  EXPECT_GT(driven, 0.35);
  EXPECT_LE(restart.position_m, ODOM_BOUND_M);
  EXPECT_LE(restart.heading_rad, ODOM_BOUND_RAD);
  ASSERT_TRUE(waitFor([this] { return diag("odometry last reconnect") == "bridged"; }, 5.0))
      << diag("odometry last reconnect");
  EXPECT_EQ(diag("odometry fresh references"), "0");  // counters of the new process
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "c167_outage_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  startTheBridge();
  const int result = RUN_ALL_TESTS();
  if (g_bridge > 0)
    stopTheBridge(SIGINT);
  return result;
}
