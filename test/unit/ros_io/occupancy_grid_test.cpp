#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/ros_io/occupancy_grid.h"
#include "expect_error.h"

using namespace rover_turn_assist;

namespace
{
nav_msgs::OccupancyGrid message()
{
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "odom";
  m.info.resolution = 0.05f;
  m.info.width = 3;
  m.info.height = 2;
  m.info.origin.position.x = -1.5;
  m.info.origin.position.y = 2.25;
  m.info.origin.orientation.w = 1.0;
  m.data = {0, 100, -1, 50, 0, 0};
  return m;
}

void expectRefused(const nav_msgs::OccupancyGrid& m, const std::string& part)
{
  expectErrorWith<DataError>([&] { ros_io::fromMsg(m); }, part);
}
}  // namespace

TEST(OccupancyGridConversion, MessageToGridAndBack)
{
  const nav_msgs::OccupancyGrid m = message();
  const common::OccupancyGrid g = ros_io::fromMsg(m);
  EXPECT_EQ(g.frame_id, "odom");
  EXPECT_NEAR(g.resolution_m, 0.05, 1e-7);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.origin_x_m, -1.5);
  EXPECT_EQ(g.origin_y_m, 2.25);
  EXPECT_EQ(g.at(1, 0), 100);
  EXPECT_EQ(g.at(0, 1), 50);

  const ros::Time stamp(12, 345);
  const nav_msgs::OccupancyGrid back = ros_io::toMsg(g, stamp);
  EXPECT_EQ(back.header.stamp, stamp);
  EXPECT_EQ(back.info.map_load_time, stamp);
  EXPECT_EQ(back.header.frame_id, m.header.frame_id);
  EXPECT_EQ(back.info.resolution, m.info.resolution);
  EXPECT_EQ(back.info.width, m.info.width);
  EXPECT_EQ(back.info.height, m.info.height);
  EXPECT_EQ(back.info.origin.position.x, m.info.origin.position.x);
  EXPECT_EQ(back.info.origin.position.y, m.info.origin.position.y);
  EXPECT_EQ(back.info.origin.orientation.w, 1.0);
  EXPECT_EQ(back.data, m.data);
}

TEST(OccupancyGridConversion, AnUnsetOrientationIsAxisAligned)
{
  // All-zero quaternion (a publisher that forgot w): yaw 0, as tf2::getYaw reads it.
  nav_msgs::OccupancyGrid m = message();
  m.info.origin.orientation.w = 0.0;
  EXPECT_EQ(ros_io::fromMsg(m).width, 3);
}

TEST(OccupancyGridConversion, BadGridsAreRefused)
{
  nav_msgs::OccupancyGrid m = message();
  m.header.frame_id.clear();
  expectRefused(m, "frame_id is empty");

  m = message();
  m.info.origin.orientation.z = std::sin(0.1);
  m.info.origin.orientation.w = std::cos(0.1);
  expectRefused(m, "rotated");

  m = message();
  m.info.origin.orientation.z = NAN;
  expectRefused(m, "rotated");

  m = message();
  m.data.resize(5);
  expectRefused(m, "5 data values for 3 x 2 cells");

  m = message();
  m.info.width = 0;
  m.data.clear();
  expectRefused(m, "0 x 2");

  m = message();
  m.info.resolution = 0.0f;
  expectRefused(m, "data values");

  m = message();
  m.info.origin.position.x = INFINITY;
  expectRefused(m, "data values");

  // Sides that do not fit the grid's int arithmetic: refused before any cell is counted.
  m = message();
  m.info.width = ros_io::MAX_GRID_SIDE_CELLS + 1;
  expectRefused(m, "on a side");
  m = message();
  m.info.height = 0xffffffffu;
  expectRefused(m, "on a side");
}
