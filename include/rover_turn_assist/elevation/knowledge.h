#pragma once
/// @file layer::KNOWLEDGE: why each cell is known or unknown, and its `ground_knowledge` grid.
#include <cstdint>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/elevation/elevation_map.h"

namespace rover_turn_assist::elevation
{
/// layer::KNOWLEDGE itself is made by knowledgeLayer() (gap_fill.h) after the filter chain.

/// Occupancy value of a Knowledge in the `ground_knowledge` grid, chosen so that rviz's Map
/// display with the "costmap" colour scheme draws every value in its own colour (legend in
/// docs/elevation.md): NEVER_SEEN -1 (grey-green), SHADOWED 99 (cyan), BETWEEN_LINES 1 (blue),
/// MEASURED 110 (green), INTERPOLATED -2 (yellow), REMEMBERED 50 (purple), DRIVEN_OVER 100
/// (magenta), BOUNDED -64 (orange).
std::int8_t knowledgeValue(Knowledge knowledge);

/// layer::KNOWLEDGE as a grid of knowledgeValue()s on the map's geometry and frame (a value
/// outside the enum counts as NEVER_SEEN). @throw DataError if the map has no KNOWLEDGE layer.
common::OccupancyGrid knowledgeGrid(const ElevationMap& map);
}  // namespace rover_turn_assist::elevation
