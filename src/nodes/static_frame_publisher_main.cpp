// Publishes one static transform (Debian does not package tf2_ros' static_transform_publisher).
// The launch files use it for the identity map -> odom of REP-105.
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "static_frame_publisher");
  ros::NodeHandle pnh("~");
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = pnh.param<std::string>("parent_frame", "map");
  t.child_frame_id = pnh.param<std::string>("child_frame", "odom");
  t.transform.translation.x = pnh.param("x_m", 0.0);
  t.transform.translation.y = pnh.param("y_m", 0.0);
  const double yaw_rad = pnh.param("yaw_rad", 0.0);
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
