// End to end over a fixed chain of goals (issue 23: rover_sim's mars_yard_pebbles): for each goal,
// given in the scene's world frame, the scripted operator sweeps where the rover stands, sends
// the goal relative to the rover (from the truth file: where the rover really is), waits for the
// preview and has it executed. A goal counts as planned and driven when its mission succeeded and
// rover_sim's truth puts the rover within 10 cm / 5 deg of it; missions that fail leave the rover
// where it is and the chain goes on. Private parameters: truth_file, goals (flat list x_m, y_m,
// yaw_deg per goal), min_success_rate (fraction of the goals that must be planned and driven),
// optionally rocks (flat list x_m, y_m, radius_m per rock, world frame; issue 17: after each
// goal, the map's measured and remembered lethal cells around each rock lie within the rock's
// footprint grown by the obstacle inflation and twice the odometry's position sigma, and over the
// chain some remembered ones were checked: memory forgets a cell within about 5 m driven, so the
// last map alone may hold none). Zero collisions over
// the whole chain. map = odom = the scene's world at the start (identity map -> odom, odometry
// from the start pose).
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/elevation/elevation_map.h"
#include "rover_turn_assist/nodes/operator_script.h"
#include "truth_file.h"

namespace
{
using rover_turn_assist::teleop::Pose2D;
using rover_turn_assist::test::readTruth;

/// The goal relative to the rover's true pose, and the world pose the rover must end at.
Pose2D relativeTo(const Pose2D& from, const Pose2D& to)
{
  const double c = std::cos(from.yaw_rad), s = std::sin(from.yaw_rad);
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, rover_turn_assist::teleop::angleDiff(to.yaw_rad, from.yaw_rad)};
}

/// The latest traversability and elevation_map and the odometry's position sigma.
struct Latest
{
  std::mutex mutex;
  nav_msgs::OccupancyGridConstPtr grid;
  rover_turn_assist::ElevationMapConstPtr map;
  double sigma_m = 0.0;
};

/// Lethal cells within radius + 0.3 m of each rock whose knowledge is measured or remembered:
/// how far each lies outside the rock's footprint. Obstacles are inflated by the slope window
/// (5 cm) and one cell of edge noise; the remembered ones may have drifted by the odometry's error.
/// @return the remembered lethal cells checked.
int expectRocksInPlace(Latest& latest, const std::vector<double>& rocks, int after_goal)
{
  std::lock_guard<std::mutex> lock(latest.mutex);
  EXPECT_TRUE(latest.grid && latest.map) << "after goal " << after_goal;
  if (!latest.grid || !latest.map)
    return 0;
  const auto& g = *latest.grid;
  const std::vector<float>* knowledge = nullptr;
  for (const auto& l : latest.map->layers)
    if (l.name == rover_turn_assist::elevation::layer::KNOWLEDGE)
      knowledge = &l.data;
  EXPECT_TRUE(knowledge && knowledge->size() == g.data.size()) << "elevation_map without knowledge";
  if (!knowledge || knowledge->size() != g.data.size())
    return 0;
  const double allowed_m = 0.05 + g.info.resolution + 2.0 * latest.sigma_m;
  int remembered_checked = 0;
  for (std::size_t r = 0; r + 2 < rocks.size(); r += 3)
  {
    const double rx = rocks[r], ry = rocks[r + 1], radius = rocks[r + 2];
    int remembered = 0, measured = 0;
    double worst_m = 0.0;
    for (std::uint32_t cy = 0; cy < g.info.height; ++cy)
      for (std::uint32_t cx = 0; cx < g.info.width; ++cx)
      {
        const std::size_t i = cy * g.info.width + cx;
        const double d = std::hypot(g.info.origin.position.x + (cx + 0.5) * g.info.resolution - rx,
                                    g.info.origin.position.y + (cy + 0.5) * g.info.resolution - ry);
        const auto k = static_cast<rover_turn_assist::elevation::Knowledge>((*knowledge)[i]);
        const bool kept = k == rover_turn_assist::elevation::Knowledge::REMEMBERED ||
                          k == rover_turn_assist::elevation::Knowledge::MEASURED;
        if (g.data[i] != 100 || d > radius + 0.3 || !kept)
          continue;
        (k == rover_turn_assist::elevation::Knowledge::REMEMBERED ? remembered : measured) += 1;
        worst_m = std::max(worst_m, d - radius);
      }
    std::printf(
        "  rock at (%.2f, %.2f): %d remembered and %d measured lethal cells, farthest %.3f m outside "
        "(allowed %.3f m, odometry sigma %.3f m)\n",
        rx, ry, remembered, measured, worst_m, allowed_m, latest.sigma_m);
    EXPECT_LE(worst_m, allowed_m) << "rock at " << rx << ", " << ry << " after goal " << after_goal;
    remembered_checked += remembered;
  }
  return remembered_checked;
}
}  // namespace

TEST(EndToEndGoalChain, PlansAndDrivesTheGoals)
{
  ros::NodeHandle pnh("~");
  std::string truth_path;
  std::vector<double> flat;
  double min_success_rate = 0.95;
  ASSERT_TRUE(pnh.getParam("truth_file", truth_path));
  ASSERT_TRUE(pnh.getParam("goals", flat));
  pnh.getParam("min_success_rate", min_success_rate);
  ASSERT_TRUE(!flat.empty() && flat.size() % 3 == 0) << "goals: x_m, y_m, yaw_deg per goal";
  std::vector<double> rocks;
  pnh.getParam("rocks", rocks);
  ASSERT_EQ(rocks.size() % 3, 0u) << "rocks: x_m, y_m, radius_m per rock";
  ros::NodeHandle nh;
  Latest latest;
  const auto grid_sub = nh.subscribe<nav_msgs::OccupancyGrid>("traversability", 1, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(latest.mutex);
    latest.grid = m;
  });
  const auto map_sub = nh.subscribe<rover_turn_assist::ElevationMap>("elevation_map", 1, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(latest.mutex);
    latest.map = m;
  });
  const auto odom_sub = nh.subscribe<nav_msgs::Odometry>("odom", 1, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(latest.mutex);
    latest.sigma_m = std::sqrt(std::max(m->pose.covariance[0], m->pose.covariance[7]));
  });
  double driven_m = 0.0;
  int remembered_checked = 0;

  int driven = 0;
  const int goals = static_cast<int>(flat.size() / 3);
  for (int g = 0; g < goals; ++g)
  {
    const Pose2D goal{flat[3 * g], flat[3 * g + 1], flat[3 * g + 2] * M_PI / 180.0};
    const auto before = readTruth(truth_path);
    ASSERT_FALSE(before.empty()) << "no ground truth in " << truth_path;
    rover_turn_assist::teleop::MissionOptions options;
    options.sweep = true;
    options.goal_relative = relativeTo(before.back().pose, goal);
    options.relative_goal_set = true;
    options.execute = true;
    options.stage_timeout_s = 120.0;
    const auto report = rover_turn_assist::nodes::OperatorScript(ros::NodeHandle(), options).run();
    const auto after = readTruth(truth_path);
    const Pose2D& end = after.back().pose;
    const double position_error_m = std::hypot(end.x_m - goal.x_m, end.y_m - goal.y_m);
    const double heading_error_rad = std::abs(rover_turn_assist::teleop::angleDiff(end.yaw_rad, goal.yaw_rad));
    const bool reached = report.success && position_error_m <= 0.10 && heading_error_rad <= 5.0 * M_PI / 180.0;
    driven += reached;
    for (std::size_t i = before.size(); i < after.size(); ++i)
      driven_m += std::hypot(after[i].pose.x_m - after[i - 1].pose.x_m, after[i].pose.y_m - after[i - 1].pose.y_m);
    std::printf("goal %d of %d (%.2f, %.2f, %.0f deg; relative %.2f, %.2f, %.0f deg): %s, end %.3f m / %.1f deg off\n",
                g + 1, goals, goal.x_m, goal.y_m, flat[3 * g + 2], options.goal_relative.x_m, options.goal_relative.y_m,
                options.goal_relative.yaw_rad * 180.0 / M_PI, reached ? "planned and driven" : "FAILED",
                position_error_m, heading_error_rad * 180.0 / M_PI);
    for (const auto& stage : report.stages)
      if (!stage.ok)
        std::printf("  %s FAILED: %s\n", stage.name.c_str(), stage.message.c_str());
    EXPECT_EQ(after.back().collisions, 0) << "after goal " << g + 1;
    if (!rocks.empty())
      remembered_checked += expectRocksInPlace(latest, rocks, g + 1);
  }
  std::printf("%d of %d goals planned and driven, %.2f m driven\n", driven, goals, driven_m);
  EXPECT_GE(driven, std::ceil(min_success_rate * goals - 1e-9)) << driven << " of " << goals << " goals";
  if (!rocks.empty())
  {
    EXPECT_GT(remembered_checked, 0) << "no remembered rock cell was checked";
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "e2e_goal_chain_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
