// elevation_mars_yard.test: after one sweep of mars_yard (rover at the scene's start pose, so
// odom = world), every rock taller than the step threshold is lethal where it was seen and the
// open ground in front of the rover is not.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <cmath>

#include "rover_turn_assist/sim/scene.h"

using namespace rover_turn_assist;

namespace
{
struct Obstacle
{
  std::string name;
  double x, y, radius, top;
};

std::vector<Obstacle> obstacles(const sim::Scene& s)
{
  std::vector<Obstacle> o;
  for (const auto& c : s.cylinders)
    o.push_back({c.name, c.center_x_m, c.center_y_m, c.radius_m, c.z_base_m + c.height_m});
  // Boxes as their inscribed circle (enough to test "lethal where seen").
  for (const auto& b : s.boxes)
    o.push_back({b.name, b.center_x_m, b.center_y_m, 0.5 * std::min(b.size_x_m, b.size_y_m), b.z_base_m + b.size_z_m});
  return o;
}
}  // namespace

TEST(ElevationMarsYard, RocksAreLethalAndOpenGroundIsNot)
{
  ros::NodeHandle nh;
  nav_msgs::OccupancyGridConstPtr grid;
  ros::Subscriber sub = nh.subscribe<nav_msgs::OccupancyGrid>(
      "traversability", 1, [&](const nav_msgs::OccupancyGridConstPtr& g) { grid = g; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(200.0);
  while (!grid && ros::ok() && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(grid) << "no traversability grid";

  double max_step_m = 0.0;
  ASSERT_TRUE(ros::param::get("elevation_mapper/max_step_m", max_step_m));
  // What blocks a path is a cost at or above the planner's threshold, not only 100.
  int blocking = 0;
  ASSERT_TRUE(ros::param::get("planner/lethal_threshold", blocking));
  const sim::Scene scene = sim::loadScene("mars_yard");
  const auto obs = obstacles(scene);
  const auto& info = grid->info;
  auto value = [&](double x, double y) -> int {
    const int cx = static_cast<int>(std::floor((x - info.origin.position.x) / info.resolution));
    const int cy = static_cast<int>(std::floor((y - info.origin.position.y) / info.resolution));
    if (cx < 0 || cy < 0 || cx >= static_cast<int>(info.width) || cy >= static_cast<int>(info.height))
      return -2;
    return grid->data[static_cast<std::size_t>(cy) * info.width + cx];
  };
  const double res = info.resolution;
  int checked = 0;
  for (const auto& o : obs)
  {
    // The flat part of the yard is at ground height 0; a rock counts if its top clears the
    // step threshold with a margin (pebbles and the flat stone do not).
    if (o.top < max_step_m + 0.02 || std::hypot(o.x, o.y) > 4.5 || std::fabs(std::atan2(o.y, o.x)) > 1.9)
      continue;
    int known = 0, lethal = 0;
    const double to_laser = std::atan2(-o.y, 0.45 - o.x);  // the laser is 0.45 m ahead of the start
    for (double x = o.x - o.radius - 0.05; x <= o.x + o.radius + 0.05; x += res)
      for (double y = o.y - o.radius - 0.05; y <= o.y + o.radius + 0.05; y += res)
      {
        // The rock and a 5 cm rim on the side facing the laser: the laser sees the face,
        // displaced towards it by range noise, mixed pixels and the range calibration
        // (urg_tilt_scan's gain 0.9867 against the simulator's exact ranges: 4 cm short at 3 m),
        // and at most a few cells of the top. Beside and behind the rock the rim is floor, which a
        // dense sweep sees right up to the rock's foot.
        const double d = std::hypot(x - o.x, y - o.y);
        if (d > o.radius + 0.05)
          continue;
        if (d > o.radius && std::cos(std::atan2(y - o.y, x - o.x) - to_laser) < 0.7)
          continue;
        const int v = value(x, y);
        if (v < 0)
          continue;
        ++known;
        lethal += v >= blocking;
      }
    if (known < 5)
      continue;  // hidden, or at the edge of the field of view
    ++checked;
    // Where the rim passes tangentially to the rays, a rim cell can be plain floor: 90 %.
    EXPECT_GE(lethal, 0.9 * known) << o.name << ": " << lethal << " of " << known << " seen cells blocking";
  }
  EXPECT_GE(checked, 4);

  // Open ground ahead: x in [0.8, 2.6], |y| <= 1.2, farther than 0.3 m from every object.
  int open = 0, open_lethal = 0;
  for (double x = 0.8; x <= 2.6; x += res)
    for (double y = -1.2; y <= 1.2; y += res)
    {
      bool near = false;
      for (const auto& o : obs)
        near |= std::hypot(x - o.x, y - o.y) < o.radius + 0.3;
      const int v = value(x, y);
      if (near || v < 0)
        continue;
      ++open;
      open_lethal += v >= blocking;
    }
  ASSERT_GT(open, 2000);
  EXPECT_EQ(open_lethal, 0) << open_lethal << " of " << open << " open cells blocking";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "elevation_mars_yard_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
