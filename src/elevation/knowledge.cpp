#include "rover_turn_assist/elevation/knowledge.h"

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
  // A table by value: this runs on every cell, and std::floor is a library call without SSE4.1.
  constexpr int VALUES = static_cast<int>(Knowledge::BOUNDED) + 1;
  std::int8_t value[VALUES];
  for (int k = 0; k < VALUES; ++k)
    value[k] = knowledgeValue(static_cast<Knowledge>(k));
  for (std::size_t i = 0; i < knowledge.size(); ++i)
  {
    const float k = knowledge[i];
    if (!(k >= 0.0f && k <= static_cast<float>(VALUES - 1)))  // NaN too
      continue;
    const int ki = static_cast<int>(k);
    if (static_cast<float>(ki) == k)
      out.data[i] = value[ki];
  }
  return out;
}
}  // namespace rover_turn_assist::elevation
