#pragma once
/// @file rover_sim's --truth-file for the end-to-end rostests.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rover_turn_assist/teleop/mission_options.h"

namespace rover_turn_assist::test
{
struct TruthRow
{
  double t_s = 0.0;
  teleop::Pose2D pose;  ///< in the scene's world frame
  long collisions = 0;  ///< collision events so far
};

/// '#' header, then "t x y yaw z pitch roll tilt speed steering collisions" per 20 ms; the line
/// being written when we read is left out.
inline std::vector<TruthRow> readTruth(const std::string& path)
{
  std::vector<TruthRow> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream fields(line);
    std::vector<double> v;
    double x = 0.0;
    while (fields >> x)
      v.push_back(x);
    if (v.size() >= 11)
      rows.push_back({v[0], {v[1], v[2], v[3]}, static_cast<long>(v.back())});
  }
  return rows;
}
}  // namespace rover_turn_assist::test
