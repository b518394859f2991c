#include "rover_turn_assist/ros_io/occupancy_grid.h"

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include <cmath>
#include <string>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::ros_io
{
common::OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg)
{
  const auto& q = msg.info.origin.orientation;
  const double yaw = tf2::getYaw(tf2::Quaternion(q.x, q.y, q.z, q.w));
  if (!std::isfinite(yaw) || std::abs(yaw) > 1e-6)
    throw DataError("map: origin is rotated (yaw " + std::to_string(yaw) +
                    " rad); only axis-aligned maps are supported");
  if (msg.header.frame_id.empty())
    throw DataError("map: header.frame_id is empty");
  if (msg.info.width > MAX_GRID_SIDE_CELLS || msg.info.height > MAX_GRID_SIDE_CELLS)
    throw DataError("map: " + std::to_string(msg.info.width) + " x " + std::to_string(msg.info.height) +
                    " cells, more than " + std::to_string(MAX_GRID_SIDE_CELLS) + " on a side");
  common::OccupancyGrid grid;
  grid.frame_id = msg.header.frame_id;
  grid.resolution_m = msg.info.resolution;
  grid.width = static_cast<int>(msg.info.width);
  grid.height = static_cast<int>(msg.info.height);
  grid.origin_x_m = msg.info.origin.position.x;
  grid.origin_y_m = msg.info.origin.position.y;
  grid.data = msg.data;
  if (!grid.consistent())
    throw DataError("map: " + std::to_string(grid.data.size()) + " data values for " + std::to_string(grid.width) +
                    " x " + std::to_string(grid.height) + " cells");
  return grid;
}

nav_msgs::OccupancyGrid toMsg(const common::OccupancyGrid& grid, const ros::Time& stamp)
{
  nav_msgs::OccupancyGrid msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = grid.frame_id;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(grid.resolution_m);
  msg.info.width = static_cast<std::uint32_t>(grid.width);
  msg.info.height = static_cast<std::uint32_t>(grid.height);
  msg.info.origin.position.x = grid.origin_x_m;
  msg.info.origin.position.y = grid.origin_y_m;
  msg.info.origin.orientation.w = 1.0;
  msg.data = grid.data;
  return msg;
}
}  // namespace rover_turn_assist::ros_io
