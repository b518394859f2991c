// Publishes one static transform (Debian does not package tf2_ros' static_transform_publisher).
// The launch files use it for the identity map -> odom of REP-105.
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>

#include "rover_turn_assist/nodes/params.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "static_frame_publisher");
  ros::NodeHandle pnh("~");
  geometry_msgs::TransformStamped t;
  double yaw_rad = 0.0;
  try
  {
    namespace rn = rover_turn_assist::nodes;
    rn::rejectUnknownParams(pnh, {"parent_frame", "child_frame", "x_m", "y_m", "yaw_rad"});
    t.header.frame_id = rn::param<std::string>(pnh, "parent_frame", "map");
    t.child_frame_id = rn::param<std::string>(pnh, "child_frame", "odom");
    t.transform.translation.x = rn::param(pnh, "x_m", 0.0);
    t.transform.translation.y = rn::param(pnh, "y_m", 0.0);
    yaw_rad = rn::param(pnh, "yaw_rad", 0.0);
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("static_frame_publisher: %s", e.what());
    return 1;
  }
  t.header.stamp = ros::Time::now();
  if (t.header.frame_id.empty() || t.child_frame_id.empty() || t.header.frame_id == t.child_frame_id ||
      !std::isfinite(yaw_rad) || !std::isfinite(t.transform.translation.x) || !std::isfinite(t.transform.translation.y))
  {
    ROS_FATAL("static_frame_publisher: need two different frame names and finite x_m, y_m, yaw_rad");
    return 1;
  }
  t.transform.rotation.z = std::sin(yaw_rad / 2.0);
  t.transform.rotation.w = std::cos(yaw_rad / 2.0);
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(t);
  ros::spin();
}
