#include "rover_turn_assist/nodes/operator_script.h"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2/utils.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/PlanManeuver.h"
#include "rover_turn_assist/SweepInfo.h"
#include "rover_turn_assist/ros_io/geometry.h"
#include "rover_turn_assist/teleop/console_logic.h"

namespace rover_turn_assist::nodes
{
namespace
{
nlohmann::json poseJson(const teleop::Pose2D& p) { return {{"x_m", p.x_m}, {"y_m", p.y_m}, {"yaw_rad", p.yaw_rad}}; }

nlohmann::json pose2DJson(const geometry_msgs::Pose2D& p) { return {{"x_m", p.x}, {"y_m", p.y}, {"yaw_rad", p.theta}}; }
}  // namespace

nlohmann::json maneuverToJson(const rover_turn_assist::Maneuver& m)
{
  nlohmann::json j;
  j["id"] = m.id;
  j["method"] = m.method;
  j["frame_id"] = m.header.frame_id;
  j["start"] = pose2DJson(m.start);
  j["goal"] = pose2DJson(m.goal);
  j["segments"] = nlohmann::json::array();
  for (const auto& s : m.segments)
    j["segments"].push_back({{"type", s.type == s.ARC ? "arc" : "straight"},
                             {"direction", static_cast<int>(s.direction)},
                             {"steering_rad", s.steering_rad},
                             {"curvature_1pm", s.curvature_1pm},
                             {"length_m", s.length_m},
                             {"start_pose", pose2DJson(s.start_pose)}});
  j["metrics"] = {{"length_m", m.metrics.length_m},
                  {"cusps", m.metrics.cusps},
                  {"max_curvature_1pm", m.metrics.max_curvature_1pm},
                  {"min_clearance_m", m.metrics.min_clearance_m},
                  {"planning_time_s", m.metrics.planning_time_s}};
  return j;
}

nlohmann::json statusToJson(const rover_turn_assist::OperatorStatus& s)
{
  return {{"state", s.state_name},
          {"auto_execute", static_cast<bool>(s.auto_execute)},
          {"preview_id", s.preview_id},
          {"executing_id", s.executing_id},
          {"finished_id", s.finished_id},
          {"method", s.method},
          {"segment_index", s.segment_index},
          {"segment_count", s.segment_count},
          {"progress", s.progress},
          {"remaining_s", s.remaining_s},
          {"outcome", s.outcome_name},
          {"outcome_message", s.outcome_message},
          {"final_position_error_m", s.final_position_error_m},
          {"final_heading_error_rad", s.final_heading_error_rad},
          {"executor_connected", static_cast<bool>(s.executor_connected)},
          {"refusal_code", s.refusal_code},
          {"refusal_reason", s.refusal_reason},
          {"sweep_state", s.sweep_state},
          {"sweep_id", s.sweep_id},
          {"sweep_progress", s.sweep_progress},
          {"message", s.message}};
}

std::string refusalText(const rover_turn_assist::ManeuverRefusal& r)
{
  return "goal refused by " + r.refused_by_name + " (" + r.error_name + "): " + r.reason +
         (r.detail.empty() || r.detail == r.reason ? "" : " [" + r.detail + "]");
}

nlohmann::json MissionReport::toJson() const
{
  nlohmann::json j;
  j["success"] = success;
  j["stages"] = nlohmann::json::array();
  for (const auto& s : stages)
    j["stages"].push_back(
        {{"name", s.name}, {"ok", s.ok}, {"message", s.message}, {"start_s", s.start_s}, {"duration_s", s.duration_s}});
  j["start"] = poseJson(start);
  j["goal"] = poseJson(goal);
  j["end"] = poseJson(end);
  j["maneuver"] = maneuver;
  j["console_status"] = status;
  return j;
}

OperatorScript::OperatorScript(ros::NodeHandle nh, teleop::MissionOptions options)
  : nh_(nh),
    options_(std::move(options)),
    tf_listener_(tf_buffer_)
{
  goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1);
  command_pub_ = nh_.advertise<std_msgs::String>("operator_command", 10);
  const auto stamp = [this](ros::Time& slot) {
    return [this, &slot](const ros::Time& t) {
      std::lock_guard<std::mutex> lock(mutex_);
      slot = std::max(slot, t);
    };
  };
  const auto sweep = stamp(last_sweep_);
  const auto cloud = stamp(last_cloud_);
  const auto map = stamp(last_map_);
  const auto grid = stamp(last_traversability_);
  // The sweep stages watch the cloud (about 1 MB) and the elevation map (18 MB at 1 cm) arrive.
  // A mission without a sweep does not subscribe to them: every subscriber makes the publishers
  // serialize and send each one, which costs the mapper a held message and the link its bandwidth.
  if (options_.sweep || options_.second_sweep)
  {
    subs_.push_back(nh_.subscribe<rover_turn_assist::SweepInfo>(
        "sweep", 5, [sweep](const rover_turn_assist::SweepInfoConstPtr& m) { sweep(m->header.stamp); }));
    subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>(
        "sweep_cloud", 1, [cloud](const sensor_msgs::PointCloud2ConstPtr& m) { cloud(m->header.stamp); }));
    subs_.push_back(nh_.subscribe<rover_turn_assist::ElevationMap>(
        "elevation_map", 1, [map](const rover_turn_assist::ElevationMapConstPtr& m) { map(m->header.stamp); }));
  }
  subs_.push_back(nh_.subscribe<nav_msgs::OccupancyGrid>(
      "traversability", 1, [grid](const nav_msgs::OccupancyGridConstPtr& m) { grid(m->header.stamp); }));
  subs_.push_back(nh_.subscribe<rover_turn_assist::Maneuver>("maneuver_preview", 5,
                                                             [this](const rover_turn_assist::ManeuverConstPtr& m) {
                                                               std::lock_guard<std::mutex> lock(mutex_);
                                                               last_preview_ = *m;
                                                             }));
  subs_.push_back(nh_.subscribe<rover_turn_assist::ManeuverRefusal>(
      "maneuver_refusal", 5, [this](const rover_turn_assist::ManeuverRefusalConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        refusals_.push_back(*m);
      }));
  subs_.push_back(nh_.subscribe<rover_turn_assist::OperatorStatus>(
      "operator_status", 50, [this](const rover_turn_assist::OperatorStatusConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        status_ = *m;
        have_status_ = true;
        if (teleop::isSweepFailure(m->message))
          last_sweep_failure_ = {m->header.stamp, m->message};
      }));
}

template <typename Pred>
bool OperatorScript::waitFor(Pred pred) const
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(options_.stage_timeout_s);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pred())
        return true;
    }
    ros::WallDuration(0.02).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return pred();
}

std::optional<teleop::Pose2D> OperatorScript::pose() const
{
  try
  {
    const auto t = tf_buffer_.lookupTransform(options_.frame, "base_link", ros::Time(0));
    return teleop::Pose2D{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation)};
  }
  catch (const tf2::TransformException&)
  {
    return std::nullopt;
  }
}

void OperatorScript::command(const std::string& line)
{
  std_msgs::String m;
  m.data = line;
  command_pub_.publish(m);
}

bool OperatorScript::stage(MissionReport& report, const std::string& name, const std::function<std::string()>& body)
{
  StageResult result;
  result.name = name;
  result.start_s = (ros::WallTime::now() - mission_start_).toSec();
  std::printf("[operator_script] %-14s ...\n", name.c_str());
  std::fflush(stdout);
  try
  {
    result.message = body();
    result.ok = true;
  }
  catch (const std::runtime_error& e)
  {
    result.message = e.what();
  }
  result.duration_s = (ros::WallTime::now() - mission_start_).toSec() - result.start_s;
  std::printf("[operator_script] %-14s %s (%.1f s): %s\n", name.c_str(), result.ok ? "ok" : "FAILED", result.duration_s,
              result.message.c_str());
  std::fflush(stdout);
  report.stages.push_back(result);
  return result.ok;
}

std::string OperatorScript::whyNoPreview(const geometry_msgs::PoseStamped& goal)
{
  // The customiser only logs why a topic goal failed; its service answers with the reason (the
  // service does not cross the delay relay, so behind one this stays a plain timeout).
  ros::ServiceClient client = nh_.serviceClient<rover_turn_assist::PlanManeuver>("plan_maneuver");
  if (!client.waitForExistence(ros::Duration(1.0)))
    return " (ackermann_path_customiser_node's plan_maneuver is not reachable to ask why)";
  rover_turn_assist::PlanManeuver srv;
  srv.request.goal = goal;
  srv.request.goal.header.stamp = ros::Time(0);
  srv.request.method = "auto";
  if (!client.call(srv))
    return " (plan_maneuver call failed)";
  return srv.response.error_code == srv.response.OK ? " (plan_maneuver now finds one: the topic goal was lost)"
                                                    : "; plan_maneuver says: " + srv.response.message;
}

MissionReport OperatorScript::run()
{
  MissionReport report;
  mission_start_ = ros::WallTime::now();
  const auto fail = [](const std::string& why) -> std::string { throw std::runtime_error(why); };

  const auto wait_new = [this](const ros::Time& slot, const ros::Time& after) {
    return waitFor([&slot, &after] { return slot > after; });
  };
  const auto sweep_stages = [&](const std::string& prefix) {
    ros::Time requested;
    if (!stage(report, prefix + "sweep", [&] {
          // The console may not be connected yet right after start-up; wait for its subscription.
          if (!waitFor([this] { return command_pub_.getNumSubscribers() > 0; }))
            return fail("operator_console_node does not listen on " + command_pub_.getTopic());
          requested = ros::Time::now();
          command("sweep");
          // The console's report of a failed sweep ends the stage at once, with its reason.
          const bool ended = waitFor([&] { return last_sweep_ > requested || last_sweep_failure_.first >= requested; });
          std::lock_guard<std::mutex> lock(mutex_);
          if (last_sweep_ > requested)
            return std::string("sweep done");
          if (ended)
            return fail("console: " + last_sweep_failure_.second);
          return fail("no sweep finished (urg_tilt_scan_node / c167_bridge_node)");
        }))
      return false;
    if (!stage(report, prefix + "cloud", [&] {
          return wait_new(last_cloud_, requested) ? std::string("sweep_cloud received")
                                                  : fail("no sweep_cloud (cloud_assembler_node)");
        }))
      return false;
    if (!stage(report, prefix + "map", [&] {
          return wait_new(last_map_, requested) ? std::string("elevation_map received")
                                                : fail("no elevation_map (elevation_mapper_node)");
        }))
      return false;
    return stage(report, prefix + "traversability", [&] {
      return wait_new(last_traversability_, requested) ? std::string("traversability received")
                                                       : fail("no traversability grid (elevation_mapper_node)");
    });
  };

  const bool ok = [&] {
    if (!stage(report, "pose", [&] {
          if (!waitFor([this] {
                // pose() locks nothing of ours; it is safe under mutex_.
                return pose().has_value();
              }))
            return fail("no transform " + options_.frame + " -> base_link (c167_bridge_node, map_to_odom)");
          report.start = *pose();
          return std::string("rover at ") + std::to_string(report.start.x_m) + ", " + std::to_string(report.start.y_m);
        }))
      return false;
    if (options_.sweep && !sweep_stages(""))
      return false;

    std::uint32_t known_preview = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      known_preview = last_preview_ ? last_preview_->id : 0;
    }
    geometry_msgs::PoseStamped goal_msg;
    if (!stage(report, "goal", [&] {
          report.goal = options_.goal ? *options_.goal
                                      : teleop::compose(report.start, options_.relative_goal_set
                                                                          ? options_.goal_relative
                                                                          : teleop::Pose2D{0.0, 0.0, M_PI});
          if (!waitFor([this] { return goal_pub_.getNumSubscribers() > 0; }))
            return fail("nobody subscribes " + goal_pub_.getTopic() + " (ackermann_path_customiser_node)");
          geometry_msgs::PoseStamped goal;
          goal.header.frame_id = options_.frame;
          goal.header.stamp = ros::Time::now();
          goal.pose.position.x = report.goal.x_m;
          goal.pose.position.y = report.goal.y_m;
          goal.pose.orientation = ros_io::yawToQuaternionMsg(report.goal.yaw_rad);
          goal_pub_.publish(goal);
          goal_msg = goal;
          char text[128];
          std::snprintf(text, sizeof(text), "goal %.2f, %.2f, %.1f deg", report.goal.x_m, report.goal.y_m,
                        report.goal.yaw_rad * 180.0 / M_PI);
          return std::string(text);
        }))
      return false;

    rover_turn_assist::Maneuver preview;
    // A preview made before the goal was sent answers an earlier goal (a latched one can arrive
    // after known_preview was read).
    const auto new_preview = [&](std::uint32_t not_id) {
      return last_preview_ && last_preview_->id != not_id && last_preview_->header.stamp >= goal_msg.header.stamp;
    };
    const auto wait_preview = [&](std::uint32_t not_id) {
      if (!waitFor([&] { return new_preview(not_id); }))
        return false;
      std::lock_guard<std::mutex> lock(mutex_);
      preview = *last_preview_;
      report.maneuver = maneuverToJson(preview);
      return true;
    };
    // The customiser answers the goal with a preview or a refusal; the refusal carries the goal
    // as sent, so its header says it answers this goal and not an earlier one.
    const auto refusal_of_goal = [&]() -> const rover_turn_assist::ManeuverRefusal* {
      for (auto it = refusals_.rbegin(); it != refusals_.rend(); ++it)
        if (it->goal.header.stamp == goal_msg.header.stamp && it->goal.header.frame_id == goal_msg.header.frame_id)
          return &*it;
      return nullptr;
    };
    if (!stage(report, "preview", [&] {
          const bool answered = waitFor([&] { return new_preview(known_preview) || refusal_of_goal(); });
          {
            std::lock_guard<std::mutex> lock(mutex_);
            if (const auto* refusal = refusal_of_goal())
              return fail(refusalText(*refusal));
          }
          if (!answered || !wait_preview(known_preview))
            return fail("no maneuver_preview" + whyNoPreview(goal_msg));
          return "maneuver " + std::to_string(preview.id) + ": " + preview.method + ", " +
                 std::to_string(preview.metrics.length_m) + " m, " + std::to_string(preview.metrics.cusps) + " cusps";
        }))
      return false;
    if (!options_.method.empty() && options_.method != preview.method && !stage(report, "replan", [&] {
          const std::uint32_t before = preview.id;
          command("replan " + options_.method);
          if (!wait_preview(before))
            return fail("no replanned preview with method " + options_.method);
          return "maneuver " + std::to_string(preview.id) + ": " + preview.method;
        }))
      return false;
    if (!options_.execute)
      return true;

    if (!stage(report, "execute", [&] {
          const std::uint32_t id = preview.id;
          bool auto_execute = false;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            auto_execute = have_status_ && status_.auto_execute;
          }
          if (!auto_execute)
            command("execute " + std::to_string(id));
          if (!waitFor([&] { return have_status_ && status_.finished_id == id; }))
            return fail("maneuver " + std::to_string(id) + " did not finish (c167_bridge_node execute_maneuver)");
          std::lock_guard<std::mutex> lock(mutex_);
          if (status_.outcome != rover_turn_assist::OperatorStatus::OUTCOME_SUCCEEDED)
            return fail("maneuver " + std::to_string(id) + " " + status_.outcome_name + ": " + status_.outcome_message);
          return "maneuver " + std::to_string(id) + " succeeded, bridge's final error " +
                 std::to_string(status_.final_position_error_m) + " m";
        }))
      return false;
    return !options_.second_sweep || sweep_stages("second_");
  }();

  if (const auto end = pose())
    report.end = *end;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (have_status_)
      report.status = statusToJson(status_);
  }
  report.success = ok;
  if (!options_.report_path.empty())
    std::ofstream(options_.report_path) << report.toJson().dump(2) << "\n";
  if (!options_.maneuver_path.empty() && !report.maneuver.is_null())
    std::ofstream(options_.maneuver_path) << report.maneuver.dump(2) << "\n";
  return report;
}
}  // namespace rover_turn_assist::nodes
