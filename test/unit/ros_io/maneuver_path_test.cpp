#include <gtest/gtest.h>

#include "rover_turn_assist/ros_io/maneuver_path.h"

using namespace rover_turn_assist;

TEST(ManeuverPathConversion, SegmentsRoundTrip)
{
  for (const auto type : {maneuvers::SegmentType::Arc, maneuvers::SegmentType::Straight})
    for (const int direction : {1, -1})
    {
      maneuvers::Segment s;
      s.type = type;
      s.direction = direction;
      s.steering_rad = -0.3;
      s.curvature_1pm = -0.77;
      s.length_m = 0.42;
      s.start = {1.5, -2.0, 3.0};
      const rover_turn_assist::ManeuverSegment m = ros_io::toMsg(s);
      EXPECT_EQ(m.type, type == maneuvers::SegmentType::Arc ? m.ARC : m.STRAIGHT);
      EXPECT_EQ(m.direction, direction > 0 ? m.FORWARD : m.REVERSE);
      EXPECT_EQ(m.start_pose.x, 1.5);
      EXPECT_EQ(m.start_pose.y, -2.0);
      EXPECT_EQ(m.start_pose.theta, 3.0);
      const maneuvers::Segment back = ros_io::toSegment(m);
      EXPECT_EQ(back.type, s.type);
      EXPECT_EQ(back.direction, s.direction);
      EXPECT_EQ(back.steering_rad, s.steering_rad);
      EXPECT_EQ(back.curvature_1pm, s.curvature_1pm);
      EXPECT_EQ(back.length_m, s.length_m);
      EXPECT_EQ(back.start.x_m, s.start.x_m);
      EXPECT_EQ(back.start.y_m, s.start.y_m);
      EXPECT_EQ(back.start.yaw_rad, s.start.yaw_rad);
    }
}

TEST(ManeuverPathConversion, OutOfRangeCodesReadAsForwardStraight)
{
  rover_turn_assist::ManeuverSegment m;
  m.type = 9;
  m.direction = 0;
  const maneuvers::Segment s = ros_io::toSegment(m);
  EXPECT_EQ(s.type, maneuvers::SegmentType::Straight);
  EXPECT_EQ(s.direction, 1);
  maneuvers::Segment backwards;
  backwards.direction = -3;
  EXPECT_EQ(ros_io::toMsg(backwards).direction, rover_turn_assist::ManeuverSegment::REVERSE);
}
