#pragma once
// Maneuver segments as execute_maneuver goals carry them, for the plan and executor tests.
#include <cmath>
#include <cstdint>

#include "rover_turn_assist/base_protocol/maneuver_plan.h"

namespace rover_turn_assist::base_protocol::test
{
/// An ARC of the given virtual centre-wheel angle, its curvature consistent with it.
inline ManeuverSegmentSpec arc(double steering, double length, int direction = 1, double wheelbase = 0.4)
{
  ManeuverSegmentSpec s;
  s.type = 0;
  s.direction = static_cast<std::int8_t>(direction);
  s.steering_rad = steering;
  s.curvature_1pm = std::tan(steering) / wheelbase;
  s.length_m = length;
  return s;
}

inline ManeuverSegmentSpec straight(double length, int direction = 1)
{
  ManeuverSegmentSpec s;
  s.type = 1;
  s.direction = static_cast<std::int8_t>(direction);
  s.length_m = length;
  return s;
}
}  // namespace rover_turn_assist::base_protocol::test
