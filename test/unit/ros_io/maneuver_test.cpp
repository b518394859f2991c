#include <gtest/gtest.h>

#include "rover_turn_assist/ros_io/maneuver.h"

using namespace rover_turn_assist;

TEST(ManeuverConversion, SegmentsFieldByFieldUnvalidated)
{
  rover_turn_assist::Maneuver m;
  rover_turn_assist::ManeuverSegment a;
  a.type = rover_turn_assist::ManeuverSegment::ARC;
  a.direction = rover_turn_assist::ManeuverSegment::REVERSE;
  a.steering_rad = 0.3;
  a.curvature_1pm = 0.77;
  a.length_m = 0.25;
  rover_turn_assist::ManeuverSegment b;
  b.type = rover_turn_assist::ManeuverSegment::STRAIGHT;
  b.direction = 7;  // invalid: planManeuver refuses it, the conversion keeps it
  b.length_m = -1.0;
  m.segments = {a, b};
  const auto specs = ros_io::toSegmentSpecs(m);
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].type, 0);
  EXPECT_EQ(specs[0].direction, -1);
  EXPECT_EQ(specs[0].steering_rad, 0.3);
  EXPECT_EQ(specs[0].curvature_1pm, 0.77);
  EXPECT_EQ(specs[0].length_m, 0.25);
  EXPECT_EQ(specs[1].type, 1);
  EXPECT_EQ(specs[1].direction, 7);
  EXPECT_EQ(specs[1].length_m, -1.0);
  EXPECT_TRUE(ros_io::toSegmentSpecs(rover_turn_assist::Maneuver{}).empty());
}
