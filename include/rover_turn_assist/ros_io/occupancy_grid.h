#pragma once
/// @file nav_msgs/OccupancyGrid <-> common::OccupancyGrid.
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include "rover_turn_assist/common/occupancy_grid.h"

namespace rover_turn_assist::ros_io
{
/// Larger widths or heights [cells] are refused (no map of this project comes near it; it keeps
/// width * height within the int arithmetic of the planners).
constexpr std::uint32_t MAX_GRID_SIDE_CELLS = 1u << 30;

/// Message -> core grid (frame, resolution, size, origin, data).
/// @throw DataError for a rotated or non-finite origin orientation (only axis-aligned grids are
/// supported), an empty header.frame_id, a side above MAX_GRID_SIDE_CELLS, or a grid that is not
/// consistent() (zero size, bad resolution or origin, data length not width x height).
common::OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg);

/// Core grid -> message: header stamp and map_load_time = stamp, identity origin orientation.
nav_msgs::OccupancyGrid toMsg(const common::OccupancyGrid& grid, const ros::Time& stamp);
}  // namespace rover_turn_assist::ros_io
