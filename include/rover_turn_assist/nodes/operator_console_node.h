#pragma once
/// @file operator_console_node: the operator's decision point between the customiser's preview
/// and the bridge's execute_maneuver action. An interactive-marker menu on the preview in rviz
/// ("Execute", "Cancel", "Replan with method ...", "Request new sweep") and the same steps as a
/// topic and services for scripts.
#include <actionlib/client/simple_action_client.h>
#include <interactive_markers/interactive_marker_server.h>
#include <interactive_markers/menu_handler.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rover_turn_assist/ExecuteManeuverAction.h"
#include <geometry_msgs/PoseStamped.h>

#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/OperatorStatus.h"
#include "rover_turn_assist/SweepAction.h"
#include "rover_turn_assist/SweepInfo.h"
#include "rover_turn_assist/teleop/console_logic.h"
#include "rover_turn_assist/teleop/operator_console_config.h"

namespace rover_turn_assist::nodes
{
using teleop::OperatorConsoleConfig;

/// See docs/teleop.md for topics, services and parameters. Callbacks may run on several spinner
/// threads: the state is guarded by one mutex, which is never held across a service call, and
/// which no actionlib callback waits for (they queue their work on one thread of their own).
class OperatorConsoleNode
{
public:
  /// @throw ConfigError on an invalid parameter, before anything is advertised.
  OperatorConsoleNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  OperatorConsoleNode(const OperatorConsoleNode&) = delete;
  OperatorConsoleNode& operator=(const OperatorConsoleNode&) = delete;

private:
  using ActionClient = actionlib::SimpleActionClient<rover_turn_assist::ExecuteManeuverAction>;

  void onPreview(const rover_turn_assist::ManeuverConstPtr& maneuver);
  void onCommand(const std_msgs::StringConstPtr& command);
  void onGoal(const geometry_msgs::PoseStampedConstPtr& goal);
  void onRefusal(const rover_turn_assist::ManeuverRefusalConstPtr& refusal);
  void onSweep(const rover_turn_assist::SweepInfoConstPtr& sweep);
  void onMenu(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback);
  bool onExecuteService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onCancelService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onSweepService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  /// The operator's requests, whatever their source. @return accepted and a message.
  teleop::Decision execute(std::uint32_t id);
  teleop::Decision cancel();
  teleop::Decision replan(const std::string& method);
  teleop::Decision requestSweep();
  /// Runs a decision received as a command line: "execute [ID]", "cancel", "replan METHOD", "sweep".
  teleop::Decision dispatch(const std::string& line);

  // Require mutex_ held.
  void takePreview(const rover_turn_assist::Maneuver& maneuver);
  void startExecution();
  void showPreviewMarker();
  void showConsoleMarker();
  /// Publishes operator_status with message; log_info false logs it at DEBUG (progress feedback).
  void publishStatus(const std::string& message, bool log_info = true);
  void watchExecutor();
  void publishProgressText(const std::string& text);
  /// operator_console/execution: the executing maneuver driven (grey), its running segment
  /// (yellow), the rest (green forward, red reverse); the time left is in the progress text.
  void publishExecution();

  void onActionDone(std::uint32_t id, const actionlib::SimpleClientGoalState& state,
                    const rover_turn_assist::ExecuteManeuverResultConstPtr& result);
  void onActionFeedback(std::uint32_t id, const rover_turn_assist::ExecuteManeuverFeedbackConstPtr& feedback);
  void onSweepDone(const actionlib::SimpleClientGoalState& state, const rover_turn_assist::SweepResultConstPtr& result);
  void onSweepFeedback(const rover_turn_assist::SweepFeedbackConstPtr& feedback);
  /// Runs f on action_events_'s thread, after the work queued before it.
  void later(std::function<void()> f);

  ros::NodeHandle nh_;
  const OperatorConsoleConfig config_;
  ros::Subscriber preview_sub_;
  ros::Subscriber command_sub_;
  ros::Subscriber goal_sub_;
  ros::Subscriber refusal_sub_;
  ros::Subscriber sweep_sub_;
  ros::Publisher status_pub_;
  ros::Publisher progress_pub_;
  ros::Publisher execution_pub_;
  double shown_progress_ = -1.0;  ///< progress of the last execution view published
  ros::ServiceServer execute_srv_;
  ros::ServiceServer cancel_srv_;
  ros::ServiceServer sweep_srv_;
  ros::ServiceClient plan_client_;
  std::unique_ptr<actionlib::SimpleActionClient<rover_turn_assist::SweepAction>> sweep_client_;
  std::unique_ptr<ActionClient> action_client_;
  ros::WallTimer executor_timer_;
  std::unique_ptr<interactive_markers::InteractiveMarkerServer> markers_;
  interactive_markers::MenuHandler preview_menu_;
  interactive_markers::MenuHandler console_menu_;
  std::map<interactive_markers::MenuHandler::EntryHandle, std::string> preview_commands_;
  std::map<interactive_markers::MenuHandler::EntryHandle, std::string> console_commands_;

  std::mutex mutex_;
  teleop::ConsoleLogic logic_;
  rover_turn_assist::Maneuver preview_;    ///< the current preview (valid if logic_.previewId() != 0)
  rover_turn_assist::Maneuver executing_;  ///< the maneuver sent to execute_maneuver
  std::string shown_marker_;               ///< name of the preview marker on the server, if any
  std::uint32_t finished_id_ = 0;          ///< last maneuver whose execution ended (any outcome)
  std::uint32_t segment_index_ = 0;
  double progress_ = 0.0;
  double final_position_error_m_ = 0.0;
  double final_heading_error_rad_ = 0.0;
  std::uint8_t refusal_code_ = 0;  ///< the last goal's refusal (0: none since the last preview)
  std::string refusal_reason_;
  std::uint8_t sweep_state_ = rover_turn_assist::OperatorStatus::SWEEP_IDLE;
  std::uint32_t sweep_id_ = 0;
  std::uint32_t sweep_scans_done_ = 0, sweep_scans_total_ = 0;
  double sweep_progress_ = 0.0;
  bool executor_connected_ = false;  ///< execute_maneuver's server, as last seen by watchExecutor()
  bool executor_warned_ = false;
  ros::WallTime started_ = ros::WallTime::now();

  // actionlib calls the done and feedback callbacks with its goal list locked, and sendGoal and
  // cancelGoal, which run under mutex_, lock that list too: a callback waiting for mutex_ there
  // deadlocks the console. The callbacks only queue their work here, for one thread, in order.
  ros::CallbackQueue action_events_;
  ros::AsyncSpinner action_spinner_{1, &action_events_};
};
}  // namespace rover_turn_assist::nodes
