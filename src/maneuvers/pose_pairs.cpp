#include "rover_turn_assist/maneuvers/pose_pairs.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::maneuvers
{
std::vector<PosePair> loadPosePairs(const std::string& csv_path)
{
  std::ifstream file(csv_path);
  if (!file)
    throw DataError(csv_path + ": cannot be read");
  std::vector<PosePair> pairs;
  int number = 0;
  for (std::string line; std::getline(file, line);)
  {
    ++number;
    if (line.empty() || line[0] == '#')
      continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream in(line);
    Pose2 start, goal;
    std::string rest;
    if (!(in >> start.x_m >> start.y_m >> start.yaw_rad >> goal.x_m >> goal.y_m >> goal.yaw_rad) || (in >> rest))
      throw DataError(csv_path + ":" + std::to_string(number) +
                      ": expected six numbers (start x, y, yaw, goal x, y, yaw)");
    pairs.push_back({start, goal});
  }
  return pairs;
}
}  // namespace rover_turn_assist::maneuvers
