#pragma once
/// @file Why a goal gets no maneuver, in the operator's words: which part of the planning chain
/// refused it and a one-line reason that says what to do next (ackermann_path_customiser_node
/// publishes it as a maneuver_refusal and a red marker at the goal).
#include <string>

#include "rover_turn_assist/maneuvers/maneuver_planner.h"

namespace rover_turn_assist::maneuvers
{
enum class RefusedBy
{
  Input,             ///< the request itself: no map, no pose, a goal outside the map, an unknown method
  HolonomicPlanner,  ///< no holonomic path: no passage is wide enough for the rover's disc
  GoalFootprint,     ///< the rover does not fit at the goal (obstacle or unseen ground)
  StartFootprint,    ///< the rover's footprint where it stands touches an obstacle
  Customiser         ///< holonomic paths exist, but no method drives one collision-free
};
/// Lower-case name ("input", "holonomic_planner", "goal_footprint", "start_footprint", "customiser").
const char* toString(RefusedBy part);

struct Refusal
{
  RefusedBy refused_by = RefusedBy::Input;
  std::string
      reason;  ///< one line in plain words, e.g. "goal is on ground the rover has not seen yet: request a sweep"
};

/// Explains a failed plan. Precondition: error != Ok.
/// @param planner_message    ManeuverResult::message (shown for input errors)
/// @param holonomic_failure  why the holonomic planner gave no path (the caller shows it as the
///                           detail); empty if it gave paths or was not asked (direct methods)
Refusal explainRefusal(PlanError error, const std::string& planner_message, const std::string& holonomic_failure);
}  // namespace rover_turn_assist::maneuvers
