#pragma once
/// @file c167_bridge_node: the only node that moves the rover. Talks docs/c167_protocol.md to the
/// C167 (odometry, tf, joint states, IMU, battery, tilt servo, teleop drive, maneuver execution,
/// emergency stop) and fails safe: heartbeats feed the C167 watchdog only while this node runs.
/// Topics, services, actions and parameters: docs/base_protocol.md.
#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rover_turn_assist/DriveCommand.h"
#include "rover_turn_assist/ExecuteManeuverAction.h"
#include "rover_turn_assist/SetTilt.h"
#include "rover_turn_assist/base_protocol/device.h"
#include "rover_turn_assist/base_protocol/c167_bridge_config.h"
#include "rover_turn_assist/base_protocol/link_statistics.h"
#include "rover_turn_assist/base_protocol/maneuver_executor.h"
#include "rover_turn_assist/base_protocol/odometry.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::nodes
{
using base_protocol::C167BridgeConfig;

/// Read the private parameters (max_steering_rad 0 becomes the URDF limit), then validate().
/// @throw ConfigError naming the first invalid parameter.
C167BridgeConfig readConfig(const ros::NodeHandle& pnh, const common::VehicleGeometry& geometry);

/// The ROS node. Construct, spin(), destroy to stop (the destructor sends ABORT).
/// One I/O thread owns the C167Device; callbacks hand it commands and read the shared state.
class C167BridgeNode
{
public:
  /// Reads robot_description (on nh) and the parameters (on pnh), then advertises, subscribes and
  /// starts the I/O thread, which connects and reconnects by itself.
  /// @throw ConfigError on a missing robot_description or an invalid parameter, before anything
  /// is advertised or the port is opened.
  C167BridgeNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~C167BridgeNode();
  C167BridgeNode(const C167BridgeNode&) = delete;
  C167BridgeNode& operator=(const C167BridgeNode&) = delete;

  /// Serve callbacks on several threads until ROS shuts down (set_tilt_angle with wait and
  /// clear_emergency_stop block their thread while the C167 answers).
  void spin();

private:
  using ActionServer = actionlib::SimpleActionServer<rover_turn_assist::ExecuteManeuverAction>;
  /// A command for the I/O thread; called with nullptr when the link is down.
  using Command = std::function<void(base_protocol::C167Device*)>;

  // I/O thread.
  void ioLoop();
  void tryConnect();
  void linkLost(const std::string& why);
  void runCommands();
  void onTelemetry(const base_protocol::Telemetry& t);
  void serviceDrive();
  void serviceManeuver();
  void publishState(const base_protocol::Telemetry& t);
  /// Continue the odometry from ~odometry_checkpoint if an earlier process left one.
  void restoreOdometry();
  /// Leave the odometry's checkpoint in ~odometry_checkpoint (timer, not the I/O thread: the
  /// parameter server may be slow to answer).
  void saveOdometry();
  /// Log how the odometry joined a new session (caller holds mutex_).
  void reportJoinLocked(const base_protocol::OutageJoin& join);
  void post(Command command, bool urgent = false);

  // ROS callbacks.
  void onDrive(const rover_turn_assist::DriveCommand::ConstPtr& msg);
  /// geometry_msgs/Twist teleop (joystick, keyboard tools): the Ackermann command of the same
  /// speed and curvature, then as cmd_drive; a turn in place is refused.
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  /// cmd_drive and cmd_vel: clamp to the limits, refuse during an e-stop or a maneuver, queue.
  void applyDrive(double speed_mps, double steering_rad, const char* source);
  bool onSetTilt(rover_turn_assist::SetTilt::Request& req, rover_turn_assist::SetTilt::Response& res);
  bool onEmergencyStop(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onClearEmergencyStop(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void onGoal(const rover_turn_assist::ExecuteManeuverGoalConstPtr& goal);
  void onPreempt();
  void diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  common::VehicleGeometry geometry_;
  C167BridgeConfig config_;

  ros::Publisher odom_pub_;
  ros::Publisher joint_pub_;
  ros::Publisher imu_pub_;
  ros::Publisher battery_pub_;
  ros::Subscriber drive_sub_;
  ros::Subscriber cmd_vel_sub_;
  ros::ServiceServer tilt_srv_;
  ros::ServiceServer estop_srv_;
  ros::ServiceServer clear_estop_srv_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  diagnostic_updater::Updater updater_;
  double telemetry_rate_min_hz_ = 45.0;
  double telemetry_rate_max_hz_ = 55.0;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> telemetry_freq_;
  ros::Timer diag_timer_;
  ros::WallTimer checkpoint_timer_;
  double saved_checkpoint_s_ = -1.0;  ///< host time of the sample last saved (timer thread only)

  // Owned by the I/O thread only.
  std::unique_ptr<base_protocol::C167Device> device_;
  double next_connect_s_ = 0.0;
  double last_heartbeat_s_ = 0.0;
  double last_telemetry_s_ = 0.0;
  bool first_telemetry_ = true;
  bool drive_moving_ = false;  ///< the last DRIVE sent had a non-zero speed

  // Shared, guarded by mutex_.
  mutable std::mutex mutex_;
  std::deque<Command> commands_;
  bool connected_ = false;
  bool estop_ = false;
  bool have_telemetry_ = false;
  base_protocol::Telemetry latest_;
  std::uint64_t telemetry_count_ = 0;
  base_protocol::WheelOdometry odometry_;
  base_protocol::LinkStatistics link_stats_;
  std::uint64_t refused_commands_ = 0;
  std::uint64_t unanswered_servo_ = 0;  ///< SERVO requests whose ACK came too late (link kept)
  std::string last_join_;               ///< how the odometry joined the latest reconnect (outageJoinName)
  std::string last_error_;
  bool drive_pending_ = false;
  base_protocol::Drive drive_cmd_;
  double drive_stamp_s_ = 0.0;
  base_protocol::ManeuverExecutor executor_;

  std::atomic<bool> running_{true};
  std::unique_ptr<ActionServer> action_server_;
  std::thread io_thread_;
};
}  // namespace rover_turn_assist::nodes
