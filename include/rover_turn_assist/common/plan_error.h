#pragma once
/// @file The outcome of a planning query, shared by the holonomic planner and the maneuver planner.
namespace rover_turn_assist::common
{
/// Mirrors the error codes of srv/PlanHolonomic.srv and srv/PlanManeuver.srv (the nodes add their
/// own). "In obstacle" is in each planner's own terms: the holonomic planner's point in the grid
/// grown by the robot's disc, the maneuver planner's rover footprint at a base_link pose. Only the
/// footprint tells unseen ground from an obstacle, so GoalUnknown comes from the maneuver planner.
enum class PlanError
{
  Ok,
  StartInvalid,
  GoalInvalid,
  StartInObstacle,
  GoalInObstacle,
  GoalUnknown,  ///< the goal footprint touches no obstacle, only ground not seen yet (unknown_is_obstacle)
  NoPath,
  NoMap
};

/// The code's name as in the services and plan_tool's JSON ("OK", "START_INVALID", ...).
const char* toString(PlanError error);
}  // namespace rover_turn_assist::common
