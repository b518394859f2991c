#pragma once
// A tf2 transform as the message tf2::BufferCore takes (cloud tf tests and bench_cloud).
#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Transform.h>

#include <string>

namespace rover_turn_assist::cloud::test
{
inline geometry_msgs::TransformStamped stamped(const tf2::Transform& T, const std::string& parent,
                                               const std::string& child, const ros::Time& t)
{
  geometry_msgs::TransformStamped m;
  m.header.frame_id = parent;
  m.header.stamp = t;
  m.child_frame_id = child;
  m.transform.translation.x = T.getOrigin().x();
  m.transform.translation.y = T.getOrigin().y();
  m.transform.translation.z = T.getOrigin().z();
  const tf2::Quaternion q = T.getRotation();
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}
}  // namespace rover_turn_assist::cloud::test
