#include "rover_turn_assist/ros_io/geometry.h"

#include <tf2/LinearMath/Quaternion.h>

namespace rover_turn_assist::ros_io
{
geometry_msgs::Quaternion toQuaternionMsg(double roll_rad, double pitch_rad, double yaw_rad)
{
  tf2::Quaternion q;
  q.setRPY(roll_rad, pitch_rad, yaw_rad);
  geometry_msgs::Quaternion out;
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
  return out;
}

geometry_msgs::Quaternion yawToQuaternionMsg(double yaw_rad) { return toQuaternionMsg(0.0, 0.0, yaw_rad); }
}  // namespace rover_turn_assist::ros_io
