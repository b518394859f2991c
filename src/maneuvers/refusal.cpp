#include "rover_turn_assist/maneuvers/refusal.h"

namespace rover_turn_assist::maneuvers
{
const char* toString(RefusedBy part)
{
  switch (part)
  {
    case RefusedBy::Input: return "input";
    case RefusedBy::HolonomicPlanner: return "holonomic_planner";
    case RefusedBy::GoalFootprint: return "goal_footprint";
    case RefusedBy::StartFootprint: return "start_footprint";
    case RefusedBy::Customiser: return "customiser";
  }
  return "unknown";
}

Refusal explainRefusal(PlanError error, const std::string& planner_message, const std::string& holonomic_failure)
{
  switch (error)
  {
    case PlanError::GoalUnknown:
      return {RefusedBy::GoalFootprint, "goal is on ground the rover has not seen yet: request a sweep"};
    case PlanError::GoalInObstacle:
      return {RefusedBy::GoalFootprint, "the rover does not fit at the goal: its footprint there touches an obstacle"};
    case PlanError::StartInObstacle:
      return {RefusedBy::StartFootprint,
              "the rover's footprint where it stands touches an obstacle: request a sweep or drive it clear"};
    case PlanError::NoMap: return {RefusedBy::Input, "no traversability map yet: request a sweep"};
    case PlanError::NoPath:
      if (!holonomic_failure.empty())
        return {RefusedBy::HolonomicPlanner, "no drivable way: every passage to the goal is narrower than the rover"};
      return {RefusedBy::Customiser, "no drivable way: the passage to the goal is too tight for every maneuver method"};
    case PlanError::StartInvalid:
    case PlanError::GoalInvalid:
    case PlanError::Ok: break;
  }
  return {RefusedBy::Input, planner_message};
}
}  // namespace rover_turn_assist::maneuvers
