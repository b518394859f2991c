#pragma once
/// @file What the operator sees of a running maneuver: the driven part, the rest of the running
/// segment and the segments still ahead (by gear), as line pairs for rviz.
#include <cstdint>
#include <vector>

#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/path.h"

namespace rover_turn_assist::teleop
{
struct ExecutionView
{
  /// Each list holds line pairs (a LINE_LIST): consecutive samples of the path [m].
  std::vector<maneuvers::Point2> driven;         ///< already driven
  std::vector<maneuvers::Point2> current;        ///< the undriven part of the running segment
  std::vector<maneuvers::Point2> ahead_forward;  ///< later segments driven forward
  std::vector<maneuvers::Point2> ahead_reverse;  ///< later segments driven in reverse
};

/// Splits the path at progress (fraction of its length driven, clamped to [0, 1]); the running
/// segment is segment_index (clamped to the last). Samples every <= step_m.
/// @throw std::invalid_argument if step_m <= 0
ExecutionView executionView(const maneuvers::Path& path, std::uint32_t segment_index, double progress,
                            double step_m = 0.05);
}  // namespace rover_turn_assist::teleop
