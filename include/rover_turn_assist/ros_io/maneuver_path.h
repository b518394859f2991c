#pragma once
/// @file maneuvers::Segment / Pose2 <-> rover_turn_assist/ManeuverSegment and geometry_msgs/Pose2D
/// (the customiser publishes maneuvers, the operator console draws them back as paths).
#include <geometry_msgs/Pose2D.h>

#include "rover_turn_assist/ManeuverSegment.h"
#include "rover_turn_assist/maneuvers/path.h"

namespace rover_turn_assist::ros_io
{
geometry_msgs::Pose2D toPose2DMsg(const maneuvers::Pose2& pose);
maneuvers::Pose2 toPose2(const geometry_msgs::Pose2D& msg);

/// Type, direction (any negative value is REVERSE), steering, curvature, length, start pose.
rover_turn_assist::ManeuverSegment toMsg(const maneuvers::Segment& segment);
/// The inverse; a direction other than REVERSE is forward, a type other than ARC a straight.
maneuvers::Segment toSegment(const rover_turn_assist::ManeuverSegment& msg);
}  // namespace rover_turn_assist::ros_io
