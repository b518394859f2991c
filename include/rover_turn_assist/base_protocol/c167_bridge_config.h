#pragma once
/// @file c167_bridge_node's parameters, checked without ROS (docs/base_protocol.md); the node
/// reads them in readConfig().
#include <string>

namespace rover_turn_assist::base_protocol
{
/// Parameters of c167_bridge_node (private namespace; units in the names).
struct C167BridgeConfig
{
  std::string port = "/dev/ttyUSB0";
  int baud = 115200;
  double max_speed_mps = 0.4;           ///< forward limit for cmd_drive and maneuvers
  double max_reverse_speed_mps = 0.25;  ///< reverse limit (magnitude)
  double max_steering_rad = 0.0;        ///< virtual centre wheel; 0 = the URDF limit
  double maneuver_speed_mps = 0.15;     ///< cruise speed of maneuver segments
  double cmd_timeout_s = 0.5;           ///< cmd_drive older than this: the bridge stops the rover
  double heartbeat_period_s = 0.1;
  double telemetry_timeout_s = 0.5;  ///< no telemetry for this long: link lost, reconnect
  double reconnect_period_s = 0.5;
  double handshake_timeout_s = 1.0;
  double command_timeout_s = 0.2;     ///< wait for a command's ACK/NACK
  double tilt_tolerance_rad = 0.005;  ///< set_tilt_angle with wait: |reported - target| below this
  double tilt_timeout_s = 5.0;
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool publish_tf = true;
  double urdf_max_steering_rad = 0.0;  ///< not a parameter: the URDF's limit, max_steering_rad's bound

  /// @throw ConfigError naming the first invalid parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::base_protocol
