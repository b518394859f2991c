#pragma once
/// @file A point in a map's frame, shared by the holonomic planner (its waypoints) and the
/// customiser (the waypoints it follows): the two areas hand points to each other.

namespace rover_turn_assist::common
{
/// A point in the plane of a map or grid frame [m].
struct Point2
{
  double x_m = 0.0;
  double y_m = 0.0;
};
}  // namespace rover_turn_assist::common
