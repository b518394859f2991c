// The sweep action of urg_tilt_scan_node in continuous mode against rover_sim (urg_sim_sweep_action.test):
// progress, result, cancel, a second goal while one runs, bad goals, a stalled simulator. The tests
// run in order on one node, which must keep serving after every refusal and cancel.
#include <actionlib/client/simple_action_client.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rover_turn_assist/SweepAction.h>
#include <rover_turn_assist/SweepInfo.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "c167_test_helpers.h"
#include "wait_for.h"

namespace
{
using Client = actionlib::SimpleActionClient<rover_turn_assist::SweepAction>;
using State = actionlib::SimpleClientGoalState;

class UrgSweepAction : public ::testing::Test
{
protected:
  void SetUp() override
  {
    scan_sub_ = nh_.subscribe("scan", 500, &UrgSweepAction::onScan, this);
    sweep_sub_ = nh_.subscribe("sweep", 10, &UrgSweepAction::onSweep, this);
    joint_sub_ = nh_.subscribe("joint_states", 2000, &UrgSweepAction::onJoint, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 10, &UrgSweepAction::onDiagnostics, this);
    spinner_.start();
    client_ = std::make_unique<Client>(nh_, "sweep", false);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(60.0)));
  }
  // The callbacks write to the members declared after the spinner, which go first: stop them
  // before (a failed ASSERT returns while a sweep may still stream scans).
  void TearDown() override
  {
    spinner_.stop();
    client_.reset();
    for (ros::Subscriber* s : {&scan_sub_, &sweep_sub_, &joint_sub_, &diag_sub_})
      s->shutdown();
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    scans_.push_back(*m);
  }
  void onSweep(const rover_turn_assist::SweepInfo::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    sweeps_.push_back(*m);
  }
  void onJoint(const sensor_msgs::JointState::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    joints_.push_back(*m);
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    for (const auto& st : m->status)
      if (st.name.find("C167 link") != std::string::npos)
        for (const auto& kv : st.values)
          link_[kv.key] = kv.value;
  }
  void onFeedback(const rover_turn_assist::SweepFeedbackConstPtr& f)
  {
    std::lock_guard<std::mutex> l(mutex_);
    feedback_.push_back(*f);
  }
  void send(const rover_turn_assist::SweepGoal& goal)
  {
    client_->sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                      [this](const rover_turn_assist::SweepFeedbackConstPtr& f) { onFeedback(f); });
  }
  template <typename Pred>
  bool waitFor(double timeout_s, Pred pred)
  {
    return rover_turn_assist::test::waitFor(mutex_, timeout_s, pred);
  }
  double latestTilt()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return joints_.empty() ? NAN : joints_.back().position.at(0);
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  ros::Subscriber scan_sub_, sweep_sub_, joint_sub_, diag_sub_;
  std::unique_ptr<Client> client_;
  std::mutex mutex_;
  std::vector<sensor_msgs::LaserScan> scans_;
  std::vector<rover_turn_assist::SweepInfo> sweeps_;
  std::vector<sensor_msgs::JointState> joints_;
  std::vector<rover_turn_assist::SweepFeedback> feedback_;
  std::map<std::string, std::string> link_;  ///< c167_bridge's "C167 link" diagnostics
};

TEST_F(UrgSweepAction, ContinuousSweepReportsProgressAndEveryScanSeesItsOwnTilt)
{
  send(rover_turn_assist::SweepGoal());  // the driver's parameters: -0.2 .. 0.1 rad, 0.01 rad per scan
  ASSERT_TRUE(client_->waitForResult(ros::Duration(60.0)));
  ASSERT_EQ(client_->getState(), State::SUCCEEDED) << client_->getState().getText();
  const auto result = client_->getResult();
  ASSERT_TRUE(result->success);
  std::lock_guard<std::mutex> l(mutex_);
  ASSERT_EQ(sweeps_.size(), 1u);
  EXPECT_EQ(result->info.sweep_id, sweeps_[0].sweep_id);
  EXPECT_EQ(result->info.scan_count, sweeps_[0].scan_count);
  // Feedback arrived while the sweep ran, counting up to the expected scans.
  ASSERT_GE(feedback_.size(), 2u);
  EXPECT_TRUE(std::any_of(feedback_.begin(), feedback_.end(),
                          [](const auto& f) { return f.scans_done > 0 && f.scans_done < f.scans_expected; }));
  EXPECT_TRUE(std::is_sorted(feedback_.begin(), feedback_.end(),
                             [](const auto& a, const auto& b) { return a.scans_done < b.scans_done; }));
  // The sweep's scans are the ones published in [start, end); the servo moved through the whole
  // range while they were measured, not in steps between them.
  std::vector<sensor_msgs::LaserScan> in;
  for (const auto& s : scans_)
    if (s.header.stamp >= result->info.start_stamp && s.header.stamp < result->info.end_stamp)
      in.push_back(s);
  EXPECT_EQ(in.size(), result->info.scan_count);
  ASSERT_GE(in.size(), 10u);  // 0.3 rad at 0.01 rad per 0.1 s scan: about 30
  int moving_scans = 0;
  double lo = 1e9, hi = -1e9;
  for (const auto& s : in)
  {
    const ros::Time first = s.header.stamp, last = first + ros::Duration(s.time_increment * (s.ranges.size() - 1));
    double a = NAN, b = NAN;
    for (const auto& js : joints_)
    {
      if (js.header.stamp <= first)
        a = js.position.at(0);
      if (std::isnan(b) && js.header.stamp >= last)
        b = js.position.at(0);
    }
    if (std::isnan(a) || std::isnan(b))
      continue;
    moving_scans += std::fabs(b - a) > 0.002;  // 0.0066 rad of motion per 66 ms of rays
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
  EXPECT_GE(moving_scans, static_cast<int>(in.size()) - 4) << "the servo stood still during most scans";
  EXPECT_NEAR(lo, -0.2, 0.02);
  EXPECT_NEAR(hi, 0.1, 0.02);
}

TEST_F(UrgSweepAction, ASecondGoalWhileOneRunsIsRejectedAndCancelStopsTheServo)
{
  rover_turn_assist::SweepGoal slow;
  slow.spacing_rad = 0.002;  // 150 scans, 15 s: long enough to be interrupted
  send(slow);
  ASSERT_TRUE(waitFor(30.0, [&] { return !feedback_.empty() && feedback_.back().scans_done >= 3; }));
  std::size_t sweeps_before;
  {
    std::lock_guard<std::mutex> l(mutex_);
    sweeps_before = sweeps_.size();
  }
  Client second(nh_, "sweep", true);
  ASSERT_TRUE(second.waitForServer(ros::Duration(10.0)));
  second.sendGoal(rover_turn_assist::SweepGoal());
  ASSERT_TRUE(second.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(second.getState(), State::REJECTED);
  EXPECT_NE(second.getResult()->message.find("already running"), std::string::npos) << second.getResult()->message;
  EXPECT_EQ(client_->getState(), State::ACTIVE) << "the rejected goal must not end the running one";

  client_->cancelGoal();
  ASSERT_TRUE(client_->waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client_->getState(), State::PREEMPTED) << client_->getState().getText();
  EXPECT_FALSE(client_->getResult()->success);
  // The servo stops where it was: the tilt no longer changes.
  ros::WallDuration(0.5).sleep();
  const double t1 = latestTilt();
  ros::WallDuration(1.0).sleep();
  EXPECT_NEAR(latestTilt(), t1, 0.002);
  EXPECT_GT(t1, -0.2 + 0.002) << "cancelled before the sweep moved";
  EXPECT_LT(t1, 0.1 - 0.002) << "the sweep was not interrupted";
  std::lock_guard<std::mutex> l(mutex_);
  EXPECT_EQ(sweeps_.size(), sweeps_before) << "a cancelled sweep publishes no sweep message";
}

TEST_F(UrgSweepAction, BadGoalsAreRejectedWithOneClearReasonAndTheNodeKeepsServing)
{
  auto reject = [&](rover_turn_assist::SweepGoal g, const std::string& word) {
    client_->sendGoal(g);
    ASSERT_TRUE(client_->waitForResult(ros::Duration(10.0)));
    EXPECT_EQ(client_->getState(), State::REJECTED) << word;
    const std::string msg = client_->getResult()->message;
    EXPECT_NE(msg.find(word), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  };
  rover_turn_assist::SweepGoal g;
  g.tilt_min_rad = -1.0;  // URDF: -40 deg
  g.tilt_max_rad = 0.0;
  reject(g, "limits");
  g = rover_turn_assist::SweepGoal();
  g.spacing_rad = -0.01;
  reject(g, "spacing_rad");
  g = rover_turn_assist::SweepGoal();
  g.mode = "nodding";
  reject(g, "stop_and_scan or continuous");
  // Still serving: a short stop-and-scan sweep.
  g = rover_turn_assist::SweepGoal();
  g.mode = "stop_and_scan";
  g.tilt_min_rad = -0.05;
  g.tilt_max_rad = 0.05;
  g.spacing_rad = 0.05;
  client_->sendGoal(g);
  ASSERT_TRUE(client_->waitForResult(ros::Duration(60.0)));
  EXPECT_EQ(client_->getState(), State::SUCCEEDED) << client_->getState().getText();
  EXPECT_EQ(client_->getResult()->info.scan_count, 3u);
}

TEST_F(UrgSweepAction, ASweepRidesOutAStalledSimulatorWithTheC167LinkUp)
{
  // The 10-minute soak's one failed mission: rover_sim stood still for 0.31 s on a loaded machine,
  // the ACK of a SERVO set-point came after command_timeout_s (0.2 s), the bridge dropped the link
  // and the sweep aborted at 72 %. A stall shorter than telemetry_timeout_s (0.5 s) must cost
  // neither.
  std::string fifo;
  ASSERT_TRUE(ros::param::get("~control_fifo", fifo));
  send(rover_turn_assist::SweepGoal());
  ASSERT_TRUE(waitFor(30.0, [&] { return !feedback_.empty() && feedback_.back().scans_done >= 3; }));
  ASSERT_TRUE(c167_test::control(fifo, "stall 0.35"));
  ASSERT_TRUE(client_->waitForResult(ros::Duration(60.0)));
  EXPECT_EQ(client_->getState(), State::SUCCEEDED) << client_->getState().getText();
  EXPECT_GE(client_->getResult()->info.scan_count, 10u);  // about 30, less the scans of the stall
  // The stall did delay a set-point's reply (the case this test is about), and the link stayed up.
  ASSERT_TRUE(waitFor(10.0, [&] { return link_.count("SERVO without reply") && link_["SERVO without reply"] != "0"; }))
      << "no SERVO reply was late: the stall did not hit a set-point";
  std::lock_guard<std::mutex> l(mutex_);
  EXPECT_EQ(link_["link losses"], "0") << link_["last error"];
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "urg_sweep_action_rostest");
  return RUN_ALL_TESTS();
}
