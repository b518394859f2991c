#include "rover_turn_assist/ros_io/maneuver.h"

namespace rover_turn_assist::ros_io
{
std::vector<base_protocol::ManeuverSegmentSpec> toSegmentSpecs(const rover_turn_assist::Maneuver& maneuver)
{
  std::vector<base_protocol::ManeuverSegmentSpec> specs;
  for (const auto& s : maneuver.segments)
  {
    base_protocol::ManeuverSegmentSpec spec;
    spec.type = s.type;
    spec.direction = s.direction;
    spec.steering_rad = s.steering_rad;
    spec.curvature_1pm = s.curvature_1pm;
    spec.length_m = s.length_m;
    specs.push_back(spec);
  }
  return specs;
}
}  // namespace rover_turn_assist::ros_io
