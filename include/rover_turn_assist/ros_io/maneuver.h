#pragma once
/// @file rover_turn_assist/Maneuver -> the segments the C167 bridge validates and executes.
#include <vector>

#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/base_protocol/maneuver_plan.h"

namespace rover_turn_assist::ros_io
{
/// Field by field, unvalidated (base_protocol::planManeuver checks them).
std::vector<base_protocol::ManeuverSegmentSpec> toSegmentSpecs(const rover_turn_assist::Maneuver& maneuver);
}  // namespace rover_turn_assist::ros_io
