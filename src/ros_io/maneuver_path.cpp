#include "rover_turn_assist/ros_io/maneuver_path.h"

namespace rover_turn_assist::ros_io
{
geometry_msgs::Pose2D toPose2DMsg(const maneuvers::Pose2& pose)
{
  geometry_msgs::Pose2D m;
  m.x = pose.x_m;
  m.y = pose.y_m;
  m.theta = pose.yaw_rad;
  return m;
}

maneuvers::Pose2 toPose2(const geometry_msgs::Pose2D& msg) { return {msg.x, msg.y, msg.theta}; }

rover_turn_assist::ManeuverSegment toMsg(const maneuvers::Segment& segment)
{
  using rover_turn_assist::ManeuverSegment;
  ManeuverSegment m;
  m.type = segment.type == maneuvers::SegmentType::Arc ? ManeuverSegment::ARC : ManeuverSegment::STRAIGHT;
  m.direction = segment.direction > 0 ? ManeuverSegment::FORWARD : ManeuverSegment::REVERSE;
  m.steering_rad = segment.steering_rad;
  m.curvature_1pm = segment.curvature_1pm;
  m.length_m = segment.length_m;
  m.start_pose = toPose2DMsg(segment.start);
  return m;
}

maneuvers::Segment toSegment(const rover_turn_assist::ManeuverSegment& msg)
{
  maneuvers::Segment s;
  s.type = msg.type == msg.ARC ? maneuvers::SegmentType::Arc : maneuvers::SegmentType::Straight;
  s.direction = msg.direction == msg.REVERSE ? -1 : 1;
  s.steering_rad = msg.steering_rad;
  s.curvature_1pm = msg.curvature_1pm;
  s.length_m = msg.length_m;
  s.start = toPose2(msg.start_pose);
  return s;
}
}  // namespace rover_turn_assist::ros_io
