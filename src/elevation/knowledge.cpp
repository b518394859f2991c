#include "rover_turn_assist/elevation/knowledge.h"

#include <cmath>

#include "rover_turn_assist/elevation/traversability.h"

namespace rover_turn_assist::elevation
{
std::int8_t knowledgeValue(Knowledge knowledge)
{
  switch (knowledge)
  {
    case Knowledge::NEVER_SEEN: return -1;
    case Knowledge::SHADOWED: return 99;
    case Knowledge::BETWEEN_LINES: return 1;
    case Knowledge::MEASURED: return 110;
    case Knowledge::INTERPOLATED: return -2;
    case Knowledge::REMEMBERED: return 50;
    case Knowledge::DRIVEN_OVER: return 100;
    case Knowledge::BOUNDED: return -64;
  }
  return -1;
}

common::OccupancyGrid knowledgeGrid(const ElevationMap& map)
{
  const auto& knowledge = map.layer(layer::KNOWLEDGE);
  common::OccupancyGrid out = gridLike(map, knowledgeValue(Knowledge::NEVER_SEEN));
  for (std::size_t i = 0; i < knowledge.size(); ++i)
  {
    const float k = knowledge[i];
    const bool valid =
        std::isfinite(k) && k >= 0.0f && k <= static_cast<float>(Knowledge::BOUNDED) && k == std::floor(k);
    out.data[i] = knowledgeValue(valid ? static_cast<Knowledge>(static_cast<int>(k)) : Knowledge::NEVER_SEEN);
  }
  return out;
}
}  // namespace rover_turn_assist::elevation
