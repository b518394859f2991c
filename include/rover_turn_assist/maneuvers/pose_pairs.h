#pragma once
/// @file Start / goal pose pairs for benchmarks and tests: a CSV file with one pair per line,
/// `start_x_m,start_y_m,start_yaw_rad,goal_x_m,goal_y_m,goal_yaw_rad`; lines starting with '#'
/// and empty lines are skipped.
#include <string>
#include <utility>
#include <vector>

#include "rover_turn_assist/maneuvers/path.h"

namespace rover_turn_assist::maneuvers
{
using PosePair = std::pair<Pose2, Pose2>;  ///< start, goal

/// @throw DataError if the file cannot be read or a line is not six numbers (naming the line).
std::vector<PosePair> loadPosePairs(const std::string& csv_path);
}  // namespace rover_turn_assist::maneuvers
