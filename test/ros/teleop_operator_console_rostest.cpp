// operator_console_node between a fake customiser (previews, plan_maneuver) and a fake bridge
// (execute_maneuver and sweep action servers): menu, command topic, services, auto_execute, a
// new goal withdrawing the preview, refusals and sweeps in the typed status.
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>
#include <visualization_msgs/InteractiveMarkerUpdate.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rover_turn_assist/ExecuteManeuverAction.h"
#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/OperatorStatus.h"
#include "rover_turn_assist/PlanManeuver.h"
#include "rover_turn_assist/SweepAction.h"
#include "rover_turn_assist/SweepInfo.h"
#include "rover_turn_assist/nodes/operator_script.h"

namespace
{
using Server = actionlib::SimpleActionServer<rover_turn_assist::ExecuteManeuverAction>;

template <typename Pred>
bool spinUntil(Pred pred, double bound_s = 20.0)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(bound_s);
  while (ros::ok() && !pred() && std::chrono::steady_clock::now() < end)
    ros::WallDuration(0.01).sleep();
  return pred();
}

rover_turn_assist::Maneuver maneuver(std::uint32_t id, const std::string& method)
{
  rover_turn_assist::Maneuver m;
  m.header.frame_id = "map";
  m.id = id;
  m.method = method;
  m.goal.x = 1.0;
  m.goal.y = 0.5;
  m.goal.theta = 3.0;
  m.segments.resize(3);
  for (std::size_t i = 0; i < m.segments.size(); ++i)  // 1 m straight each, along x
  {
    m.segments[i].type = rover_turn_assist::ManeuverSegment::STRAIGHT;
    m.segments[i].direction = rover_turn_assist::ManeuverSegment::FORWARD;
    m.segments[i].length_m = 1.0;
    m.segments[i].start_pose.x = static_cast<double>(i);
  }
  m.metrics.duration_s = 30.0;
  m.metrics.length_m = 2.5;
  m.metrics.cusps = 2;
  return m;
}

// The fake rover side for one console namespace.
class FakeRover
{
public:
  explicit FakeRover(const std::string& ns)
    : nh_(ns),
      server_(
          nh_, "execute_maneuver", [this](const auto& goal) { execute(goal); }, false)
  {
    server_.start();
    preview_pub_ = nh_.advertise<rover_turn_assist::Maneuver>("maneuver_preview", 10);
    command_pub_ = nh_.advertise<std_msgs::String>("operator_command", 10);
    feedback_pub_ = nh_.advertise<visualization_msgs::InteractiveMarkerFeedback>("operator_console/feedback", 10);
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("/move_base_simple/goal", 10);
    refusal_pub_ = nh_.advertise<rover_turn_assist::ManeuverRefusal>("maneuver_refusal", 10);
    sweep_pub_ = nh_.advertise<rover_turn_assist::SweepInfo>("sweep", 10);
    execution_sub_ = nh_.subscribe<visualization_msgs::MarkerArray>(
        "operator_console/execution", 100, [this](const visualization_msgs::MarkerArrayConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          executions_.push_back(*m);
        });
    // The typed status as JSON with the message's field names (as operator_script reports it).
    status_sub_ = nh_.subscribe<rover_turn_assist::OperatorStatus>(
        "operator_status", 100, [this](const rover_turn_assist::OperatorStatusConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          status_ = rover_turn_assist::nodes::statusToJson(*m);
          typed_ = *m;
          statuses_.push_back(status_);
        });
    plan_srv_ =
        nh_.advertiseService<rover_turn_assist::PlanManeuver::Request, rover_turn_assist::PlanManeuver::Response>(
            "plan_maneuver", [this](auto& req, auto& res) {
              std::lock_guard<std::mutex> lock(mutex_);
              plan_requests_.push_back(req);
              res.error_code = rover_turn_assist::PlanManeuver::Response::OK;
              res.maneuver = maneuver(100 + static_cast<std::uint32_t>(plan_requests_.size()), req.method);
              return true;
            });
    sweep_server_.start();
  }

  void waitConnected()
  {
    ASSERT_TRUE(spinUntil([&] {
      return preview_pub_.getNumSubscribers() > 0 && command_pub_.getNumSubscribers() > 0 &&
             feedback_pub_.getNumSubscribers() > 0 && status_sub_.getNumPublishers() > 0 && !status().is_null() &&
             status()["executor_connected"] == true;
    })) << nh_.getNamespace();
  }
  nlohmann::json status()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  bool sawStatus(const std::string& key, const nlohmann::json& value)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : statuses_)
      if (s.contains(key) && s[key] == value)
        return true;
    return false;
  }
  /// Namespaces with points of every execution view seen, in order.
  std::vector<std::vector<std::string>> executionViews()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::vector<std::string>> out;
    for (const auto& a : executions_)
    {
      out.emplace_back();
      for (const auto& m : a.markers)
        if (!m.points.empty())
          out.back().push_back(m.ns);
    }
    return out;
  }
  rover_turn_assist::OperatorStatus typed()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return typed_;
  }
  void preview(std::uint32_t id) { preview_pub_.publish(maneuver(id, "seven_atomic")); }
  void goal()
  {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = "map";
    g.header.stamp = ros::Time::now();
    g.pose.position.x = 2.0;
    g.pose.orientation.w = 1.0;
    goal_pub_.publish(g);
  }
  void refuse(const std::string& reason)
  {
    rover_turn_assist::ManeuverRefusal r;
    r.error_code = rover_turn_assist::PlanManeuver::Response::GOAL_UNKNOWN;
    r.error_name = "GOAL_UNKNOWN";
    r.refused_by = rover_turn_assist::ManeuverRefusal::GOAL_FOOTPRINT;
    r.refused_by_name = "goal_footprint";
    r.reason = reason;
    refusal_pub_.publish(r);
  }
  void sweepDone(std::uint32_t id)
  {
    rover_turn_assist::SweepInfo s;
    s.sweep_id = id;
    s.scan_count = 40;
    sweep_pub_.publish(s);
  }
  bool connectedForGoals() const
  {
    return goal_pub_.getNumSubscribers() > 0 && refusal_pub_.getNumSubscribers() > 0 &&
           sweep_pub_.getNumSubscribers() > 0;
  }
  void command(const std::string& line)
  {
    std_msgs::String m;
    m.data = line;
    command_pub_.publish(m);
  }
  void menu(const std::string& marker, std::uint32_t entry)
  {
    visualization_msgs::InteractiveMarkerFeedback f;
    f.client_id = "test";
    f.marker_name = marker;
    f.control_name = "menu";
    f.event_type = visualization_msgs::InteractiveMarkerFeedback::MENU_SELECT;
    f.menu_entry_id = entry;
    feedback_pub_.publish(f);
  }
  std::vector<std::uint32_t> executed()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return executed_;
  }
  std::vector<rover_turn_assist::PlanManeuver::Request> planRequests()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return plan_requests_;
  }
  int sweeps() const { return sweeps_; }
  std::atomic<bool> hold{false};     ///< keep the goal running until preempted
  std::atomic<bool> release{false};  ///< finish a held goal successfully

private:
  void execute(const rover_turn_assist::ExecuteManeuverGoalConstPtr& goal)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      executed_.push_back(goal->maneuver.id);
    }
    rover_turn_assist::ExecuteManeuverFeedback feedback;
    feedback.segment_index = 1;
    feedback.progress = 0.5;
    server_.publishFeedback(feedback);
    // Feedback and result travel on different topics: finish only once the console showed the
    // feedback, so the test can check it.
    spinUntil([this] { return sawStatus("progress", 0.5); }, 10.0);
    while (hold && !release && ros::ok())
    {
      if (server_.isPreemptRequested())
      {
        rover_turn_assist::ExecuteManeuverResult result;
        result.message = "stopped";
        server_.setPreempted(result);
        return;
      }
      ros::WallDuration(0.01).sleep();
    }
    rover_turn_assist::ExecuteManeuverResult result;
    result.success = true;
    result.final_position_error_m = 0.02;
    result.message = "goal reached";
    server_.setSucceeded(result);
  }

  ros::NodeHandle nh_;
  Server server_;
  ros::Publisher preview_pub_;
  ros::Publisher command_pub_;
  ros::Publisher feedback_pub_;
  ros::Publisher goal_pub_;
  ros::Publisher refusal_pub_;
  ros::Publisher sweep_pub_;
  ros::Subscriber status_sub_;
  ros::Subscriber execution_sub_;
  std::vector<visualization_msgs::MarkerArray> executions_;
  rover_turn_assist::OperatorStatus typed_;
  ros::ServiceServer plan_srv_;
  actionlib::SimpleActionServer<rover_turn_assist::SweepAction> sweep_server_{
      nh_, "sweep",
      [this](const rover_turn_assist::SweepGoalConstPtr&) {
        ++sweeps_;
        rover_turn_assist::SweepFeedback f;
        f.scans_done = 1;
        f.scans_expected = 2;
        sweep_server_.publishFeedback(f);
        rover_turn_assist::SweepResult r;
        r.success = true;
        r.message = "sweep 7";
        sweep_server_.setSucceeded(r);
      },
      false};
  std::mutex mutex_;
  nlohmann::json status_;
  std::vector<nlohmann::json> statuses_;
  std::vector<std::uint32_t> executed_;
  std::vector<rover_turn_assist::PlanManeuver::Request> plan_requests_;
  std::atomic<int> sweeps_{0};
};

// Menu entry ids of the preview menu, in the order operator_console_node inserts them with
// methods [seven_atomic, smooth]: Execute, Cancel, Replan with method > {seven_atomic, smooth}, Request new sweep.
constexpr std::uint32_t EXECUTE = 1;
constexpr std::uint32_t REPLAN_SMOOTH = 5;
}  // namespace

TEST(OperatorConsole, MenuConfirmationExecutesThePreviewAndReportsProgress)
{
  FakeRover rover("/");
  rover.waitConnected();
  rover.preview(1);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["preview_id"] == 1; }));
  EXPECT_EQ(rover.status()["state"], "previewing");
  EXPECT_TRUE(rover.executed().empty()) << "executed without confirmation";

  rover.menu("maneuver_1", EXECUTE);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["outcome"] == "succeeded"; }));
  ASSERT_EQ(rover.executed().size(), 1u);
  EXPECT_EQ(rover.executed()[0], 1u);
  EXPECT_TRUE(rover.sawStatus("progress", 0.5)) << "feedback never shown";
  EXPECT_TRUE(rover.sawStatus("remaining_s", 15.0)) << "half of 30 s left at progress 0.5";
  // In rviz: at the feedback (segment 2 of 3, half the length) the first segment is driven, the
  // second partly driven and highlighted, the third ahead; at the end all of it is driven.
  const auto contains = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  ASSERT_TRUE(spinUntil([&] { return !rover.executionViews().empty(); }));
  bool mid_seen = false;
  for (const auto& view : rover.executionViews())
    mid_seen |= contains(view, "driven") && contains(view, "current_segment") && contains(view, "ahead_forward");
  EXPECT_TRUE(mid_seen) << "no execution view at the feedback";
  ASSERT_TRUE(spinUntil([&] {
    const auto last = rover.executionViews().back();
    return contains(last, "driven") && !contains(last, "current_segment") && !contains(last, "ahead_forward");
  })) << "the finished maneuver is not shown driven";
  EXPECT_EQ(rover.status()["state"], "idle");
  EXPECT_DOUBLE_EQ(rover.status()["final_position_error_m"].get<double>(), 0.02);

  // A stale confirmation (for maneuver 2 after 3 replaced it) is refused: from a script with a
  // message, from the menu silently (the marker of maneuver 2 no longer exists).
  rover.preview(2);
  rover.preview(3);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["preview_id"] == 3; }));
  rover.command("execute 2");
  ASSERT_TRUE(spinUntil(
      [&] { return rover.status()["message"].get<std::string>().find("execute refused") != std::string::npos; }));
  rover.menu("maneuver_2", EXECUTE);
  // Replan from the menu: the preview's goal goes to plan_maneuver with the chosen method. Menu
  // feedback is handled in order, so once the replan shows, the stale Execute has been handled.
  rover.menu("maneuver_3", REPLAN_SMOOTH);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["preview_id"] == 101; }));
  EXPECT_EQ(rover.executed().size(), 1u) << "a stale confirmation was executed";
  EXPECT_EQ(rover.status()["state"], "previewing");
  ASSERT_EQ(rover.planRequests().size(), 1u);
  const auto request = rover.planRequests()[0];
  EXPECT_EQ(request.method, "smooth");
  EXPECT_FALSE(request.use_start);
  EXPECT_EQ(request.goal.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(request.goal.pose.position.x, 1.0);
  EXPECT_DOUBLE_EQ(request.goal.pose.position.y, 0.5);
  EXPECT_NEAR(2.0 * std::atan2(request.goal.pose.orientation.z, request.goal.pose.orientation.w), 3.0, 1e-9);

  // Cancel from the command topic discards the preview.
  rover.command("cancel");
  ASSERT_TRUE(spinUntil([&] { return rover.status()["state"] == "idle"; }));
  rover.command("execute");
  ASSERT_TRUE(spinUntil(
      [&] { return rover.status()["message"].get<std::string>().find("execute refused") != std::string::npos; }));
  EXPECT_EQ(rover.executed().size(), 1u);
}

TEST(OperatorConsole, CommandsAndServicesForScripts)
{
  FakeRover rover("/");
  rover.waitConnected();
  ros::NodeHandle nh;
  auto sweep = nh.serviceClient<std_srvs::Trigger>("operator_console/request_sweep");
  auto execute = nh.serviceClient<std_srvs::Trigger>("operator_console/execute");
  auto cancel = nh.serviceClient<std_srvs::Trigger>("operator_console/cancel");
  ASSERT_TRUE(sweep.waitForExistence(ros::Duration(10.0)));
  std_srvs::Trigger call;
  // The console's sweep action client connects on its own time, and may still believe in the
  // server of an earlier test's fake rover (a goal sent then is lost): ask until a goal arrives.
  ASSERT_TRUE(spinUntil([&] {
    if (rover.sweeps() > 0)
      return true;
    if (sweep.call(call) && call.response.success)
      spinUntil([&] { return rover.sweeps() > 0; }, 2.0);
    return rover.sweeps() > 0;
  })) << call.response.message;

  ASSERT_TRUE(execute.call(call));
  EXPECT_FALSE(call.response.success) << "executing without a preview";

  // A held goal is cancelled through the service and reported as cancelled.
  const std::size_t before = rover.executed().size();
  rover.hold = true;
  rover.preview(20);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["preview_id"] == 20; }));
  rover.command("execute 20");
  ASSERT_TRUE(spinUntil([&] { return rover.executed().size() == before + 1; }));
  ASSERT_TRUE(spinUntil([&] { return rover.status()["state"] == "executing"; }));
  ASSERT_TRUE(cancel.call(call));
  EXPECT_TRUE(call.response.success) << call.response.message;
  ASSERT_TRUE(spinUntil([&] { return rover.status()["outcome"] == "cancelled"; }));
  EXPECT_EQ(rover.status()["state"], "idle");
  rover.hold = false;
}

TEST(OperatorConsole, NewGoalWithdrawsThePreviewAndARefusalIsReported)
{
  FakeRover rover("/");
  rover.waitConnected();
  ASSERT_TRUE(spinUntil([&] { return rover.connectedForGoals(); }));
  rover.preview(30);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["preview_id"] == 30; }));
  rover.goal();
  ASSERT_TRUE(spinUntil([&] { return rover.status()["preview_id"] == 0; }));
  EXPECT_EQ(rover.status()["state"], "idle");
  EXPECT_NE(rover.status()["message"].get<std::string>().find("preview 30 withdrawn"), std::string::npos)
      << rover.status()["message"];
  rover.command("execute 30");
  ASSERT_TRUE(spinUntil(
      [&] { return rover.status()["message"].get<std::string>().find("execute refused") != std::string::npos; }));

  rover.refuse("goal is on ground the rover has not seen yet: request a sweep");
  ASSERT_TRUE(spinUntil([&] { return rover.typed().refusal_code != 0; }));
  EXPECT_EQ(rover.typed().refusal_code, rover_turn_assist::PlanManeuver::Response::GOAL_UNKNOWN);
  EXPECT_EQ(rover.typed().refusal_reason, "goal is on ground the rover has not seen yet: request a sweep");
  EXPECT_EQ(rover.typed().state, rover_turn_assist::OperatorStatus::IDLE);
  // The next preview answers a goal again: the refusal is cleared.
  rover.preview(31);
  ASSERT_TRUE(spinUntil([&] { return rover.typed().preview_id == 31; }));
  EXPECT_EQ(rover.typed().refusal_code, 0);
  EXPECT_EQ(rover.typed().state, rover_turn_assist::OperatorStatus::PREVIEWING);

  rover.sweepDone(12);
  ASSERT_TRUE(spinUntil([&] { return rover.typed().sweep_id == 12; }));
  EXPECT_EQ(rover.typed().sweep_state, rover_turn_assist::OperatorStatus::SWEEP_IDLE);
  EXPECT_DOUBLE_EQ(rover.typed().sweep_progress, 1.0);
  rover.command("cancel");
  ASSERT_TRUE(spinUntil([&] { return rover.status()["state"] == "idle"; }));
}

TEST(OperatorConsole, AutoExecuteRunsPreviewsWithoutConfirmation)
{
  FakeRover rover("/auto");
  rover.waitConnected();
  rover.preview(7);
  ASSERT_TRUE(spinUntil([&] { return rover.status()["outcome"] == "succeeded"; }));
  ASSERT_EQ(rover.executed().size(), 1u);
  EXPECT_EQ(rover.executed()[0], 7u);
  EXPECT_EQ(rover.status()["auto_execute"], true);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "teleop_operator_console_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(4);
  spinner.start();
  return RUN_ALL_TESTS();
}
