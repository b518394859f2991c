#pragma once
/// @file geometry_msgs conversions shared by the nodes.
#include <geometry_msgs/Quaternion.h>

namespace rover_turn_assist::ros_io
{
/// Orientation from roll, pitch, yaw [rad] (fixed axes x, y, z: tf2's setRPY).
geometry_msgs::Quaternion toQuaternionMsg(double roll_rad, double pitch_rad, double yaw_rad);
/// Orientation of a planar heading yaw_rad [rad] about z.
geometry_msgs::Quaternion yawToQuaternionMsg(double yaw_rad);
}  // namespace rover_turn_assist::ros_io
