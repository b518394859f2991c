#pragma once
/// @file The scripted operator: drives one mission (sweep -> map -> goal -> preview -> execute ->
/// second sweep) through operator_console_node's topics, the way an operator does in rviz. Used by
/// scripts/demo, scripts/soak and the end-to-end rostests. Only topics are used, so it also works
/// on the far side of delay_relay_node (give it the operator namespace).
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/OperatorStatus.h"
#include "rover_turn_assist/teleop/mission_options.h"

namespace rover_turn_assist::nodes
{
/// One stage of a mission and how it went.
struct StageResult
{
  std::string name;
  bool ok = false;
  std::string message;
  double start_s = 0.0;  ///< wall time since the mission started [s]
  double duration_s = 0.0;
};

struct MissionReport
{
  bool success = false;
  std::vector<StageResult> stages;
  teleop::Pose2D start;     ///< rover pose in options.frame when the mission started (odometry)
  teleop::Pose2D goal;      ///< goal sent, in options.frame
  teleop::Pose2D end;       ///< rover pose after the mission (odometry)
  nlohmann::json maneuver;  ///< the executed (or last previewed) maneuver, empty if none
  nlohmann::json status;    ///< operator_console_node's last status (statusToJson), null if none came
  nlohmann::json toJson() const;
};

/// Maneuver message as JSON (id, method, frame, start, goal, segments, metrics).
nlohmann::json maneuverToJson(const rover_turn_assist::Maneuver& maneuver);
/// OperatorStatus as JSON, every field by its message name (state and outcome by name).
nlohmann::json statusToJson(const rover_turn_assist::OperatorStatus& status);
/// The operator's line for a refusal: "goal refused by goal_footprint (GOAL_UNKNOWN): reason [detail]".
std::string refusalText(const rover_turn_assist::ManeuverRefusal& refusal);

class OperatorScript
{
public:
  /// @param nh topics are relative to it (the operator namespace behind a delay relay).
  /// Callbacks must be served by a spinner thread while run() blocks.
  OperatorScript(ros::NodeHandle nh, teleop::MissionOptions options);
  OperatorScript(const OperatorScript&) = delete;
  OperatorScript& operator=(const OperatorScript&) = delete;

  /// Runs the mission, printing each stage as it finishes; stops at the first failed stage.
  MissionReport run();

private:
  bool stage(MissionReport& report, const std::string& name, const std::function<std::string()>& body);
  template <typename Pred>
  bool waitFor(Pred pred) const;
  std::optional<teleop::Pose2D> pose() const;
  void command(const std::string& line);
  /// Why no preview came for goal, asked of the customiser's plan_maneuver service.
  std::string whyNoPreview(const geometry_msgs::PoseStamped& goal);

  ros::NodeHandle nh_;
  teleop::MissionOptions options_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher goal_pub_;
  ros::Publisher command_pub_;

  mutable std::mutex mutex_;
  ros::Time last_sweep_;
  ros::Time last_cloud_;
  ros::Time last_map_;
  ros::Time last_traversability_;
  std::optional<rover_turn_assist::Maneuver> last_preview_;
  std::vector<rover_turn_assist::ManeuverRefusal> refusals_;  ///< since start, oldest first
  rover_turn_assist::OperatorStatus status_;
  bool have_status_ = false;
  std::pair<ros::Time, std::string> last_sweep_failure_;  ///< the console's last "sweep <failed>" status
  ros::WallTime mission_start_;
  // Last, so they go first: unsubscribing waits for a callback in flight, which still finds the
  // state above (the spinner outlives the script).
  std::vector<ros::Subscriber> subs_;
};
}  // namespace rover_turn_assist::nodes
