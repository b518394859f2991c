// End to end with the fused map's memory (issue 17), through the scripted operator and the
// console like e2e_corridor_turn, in rover_sim's dead_end_long: sweep, drive 2 m in, sweep,
// "reverse the heading where you stand" planned on the remembered and driven-over ground; then a
// rock put on the driven path (rover_sim's control FIFO) is seen by the next sweep. Ground truth
// from rover_sim's truth file decides.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/elevation/elevation_map.h"
#include "rover_turn_assist/nodes/operator_script.h"
#include "truth_file.h"

namespace
{
using rover_turn_assist::elevation::Knowledge;
using rover_turn_assist::teleop::Pose2D;

using rover_turn_assist::test::readTruth;

/// The latest elevation_map and traversability (the mapper publishes both per sweep, with the
/// cloud's stamp) and how many such pairs came.
class MapWatch
{
public:
  explicit MapWatch(ros::NodeHandle nh)
  {
    map_sub_ = nh.subscribe<rover_turn_assist::ElevationMap>("elevation_map", 1, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      map_ = m;
      pair();
    });
    trav_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>("traversability", 1, [this](const auto& g) {
      std::lock_guard<std::mutex> lock(mutex_);
      trav_ = g;
      pair();
    });
  }
  rover_turn_assist::ElevationMapConstPtr map() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return map_;
  }
  nav_msgs::OccupancyGridConstPtr traversability() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return trav_;
  }
  int pairs() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return pairs_;
  }

private:
  void pair()
  {
    if (!map_ || !trav_ || map_->header.stamp != trav_->header.stamp || map_->header.stamp == checked_)
      return;
    checked_ = map_->header.stamp;
    ++pairs_;
  }

  mutable std::mutex mutex_;
  rover_turn_assist::ElevationMapConstPtr map_;
  nav_msgs::OccupancyGridConstPtr trav_;
  ros::Time checked_;
  int pairs_ = 0;
  ros::Subscriber map_sub_, trav_sub_;
};

const std::vector<float>* layerOf(const rover_turn_assist::ElevationMap& m, const std::string& name)
{
  for (const auto& l : m.layers)
    if (l.name == name)
      return &l.data;
  return nullptr;
}

/// Runs one mission (sweep, relative goal, execute); every stage must succeed.
rover_turn_assist::nodes::MissionReport mission(const Pose2D& relative_goal, const std::string& what)
{
  rover_turn_assist::teleop::MissionOptions options;
  options.sweep = true;
  options.goal_relative = relative_goal;
  options.relative_goal_set = true;
  options.execute = true;
  options.stage_timeout_s = 120.0;
  auto report = rover_turn_assist::nodes::OperatorScript(ros::NodeHandle(), options).run();
  // As in e2e_corridor_turn: where a sweep's map leaves no maneuver, the operator takes a new
  // sweep and sends the goal again (once); nothing has moved the rover yet.
  if (std::any_of(report.stages.begin(), report.stages.end(),
                  [](const auto& s) { return s.name == "preview" && !s.ok; }))
  {
    for (const auto& stage : report.stages)
      std::printf("%s, first try: %s %s: %s\n", what.c_str(), stage.name.c_str(), stage.ok ? "ok" : "FAILED",
                  stage.message.c_str());
    report = rover_turn_assist::nodes::OperatorScript(ros::NodeHandle(), options).run();
  }
  for (const auto& stage : report.stages)
  {
    std::printf("%s: %s %s: %s\n", what.c_str(), stage.name.c_str(), stage.ok ? "ok" : "FAILED", stage.message.c_str());
    EXPECT_TRUE(stage.ok) << what << ": " << stage.name << ": " << stage.message;
  }
  return report;
}

/// The knowledge the mapper published, counted over cells whose centre satisfies inside(x, y).
template <typename Inside>
std::vector<int> knowledgeCounts(const rover_turn_assist::ElevationMap& m, Inside inside)
{
  std::vector<int> counts(8, 0);
  const auto* k = layerOf(m, rover_turn_assist::elevation::layer::KNOWLEDGE);
  if (!k)
    return counts;
  for (std::uint32_t cy = 0; cy < m.height; ++cy)
    for (std::uint32_t cx = 0; cx < m.width; ++cx)
    {
      const double x = m.origin.position.x + (cx + 0.5) * m.resolution_m;
      const double y = m.origin.position.y + (cy + 0.5) * m.resolution_m;
      const float v = (*k)[cy * m.width + cx];
      if (inside(x, y) && v >= 0.0f && v < 8.0f)
        ++counts[static_cast<int>(v)];
    }
  return counts;
}

int count(const std::vector<int>& counts, Knowledge k) { return counts[static_cast<int>(k)]; }

/// The rover ended at the last mission's goal (sent in map = odom), without a collision.
void expectReached(const std::vector<rover_turn_assist::test::TruthRow>& truth, const Pose2D& goal_odom)
{
  ASSERT_FALSE(truth.empty());
  const Pose2D goal = rover_turn_assist::teleop::compose(truth.front().pose, goal_odom);
  const Pose2D& end = truth.back().pose;
  EXPECT_LE(std::hypot(end.x_m - goal.x_m, end.y_m - goal.y_m), 0.10);
  EXPECT_LE(std::abs(rover_turn_assist::teleop::angleDiff(end.yaw_rad, goal.yaw_rad)), 5.0 * M_PI / 180.0);
  EXPECT_EQ(truth.back().collisions, 0);
}

/// Places a rock on rover_sim's control FIFO `ahead_m` ahead of the rover's true pose.
Pose2D placeRock(const std::string& fifo, const std::string& truth_path, double ahead_m)
{
  const Pose2D rock = rover_turn_assist::teleop::compose(readTruth(truth_path).back().pose, {ahead_m, 0.0, 0.0});
  std::ofstream control(fifo);
  control << "place_rock " << rock.x_m << " " << rock.y_m << " 0.12 0.20" << std::endl;
  return rock;
}

/// Asks for a sweep (the console's request_sweep) and waits for the map pair it makes.
bool sweepAndWait(const MapWatch& watch)
{
  const int before = watch.pairs();
  std_srvs::Trigger trigger;
  if (!ros::service::call("operator_console/request_sweep", trigger) || !trigger.response.success)
    return false;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(120.0);
  while (watch.pairs() == before && ros::ok() && ros::WallTime::now() < deadline)
    ros::WallDuration(0.1).sleep();
  return watch.pairs() > before;
}

/// The rock was seen: its cells are MEASURED (not the DRIVEN_OVER or REMEMBERED ground they
/// were) and lethal.
void expectRockSeen(const MapWatch& watch, const Pose2D& rock)
{
  const auto map = watch.map();
  const auto grid = watch.traversability();
  ASSERT_TRUE(map && grid);
  ASSERT_EQ(map->width, grid->info.width);
  ASSERT_EQ(map->height, grid->info.height);
  auto on_rock = [&](double x, double y) { return std::hypot(x - rock.x_m, y - rock.y_m) < 0.08; };
  const auto k = knowledgeCounts(*map, on_rock);
  std::printf("on the rock: %d measured, %d remembered, %d driven over, %d never seen\n", count(k, Knowledge::MEASURED),
              count(k, Knowledge::REMEMBERED), count(k, Knowledge::DRIVEN_OVER), count(k, Knowledge::NEVER_SEEN));
  EXPECT_GT(count(k, Knowledge::MEASURED), 0);
  EXPECT_EQ(count(k, Knowledge::DRIVEN_OVER), 0);
  int lethal = 0, known = 0;
  for (std::uint32_t cy = 0; cy < grid->info.height; ++cy)
    for (std::uint32_t cx = 0; cx < grid->info.width; ++cx)
    {
      const int v = grid->data[cy * grid->info.width + cx];
      if (on_rock(grid->info.origin.position.x + (cx + 0.5) * grid->info.resolution,
                  grid->info.origin.position.y + (cy + 0.5) * grid->info.resolution) &&
          v >= 0)
      {
        ++known;
        lethal += v == 100;
      }
    }
  EXPECT_GT(known, 0);
  EXPECT_GE(lethal, known * 9 / 10) << lethal << " of " << known << " cells on the rock lethal";
}
}  // namespace

TEST(EndToEndMemory, TurnsAroundOnRememberedGround)
{
  ros::NodeHandle pnh("~");
  std::string truth_path, fifo;
  ASSERT_TRUE(pnh.getParam("truth_file", truth_path));
  ASSERT_TRUE(pnh.getParam("control_fifo", fifo));
  MapWatch watch{ros::NodeHandle()};
  const Pose2D reverse{0.0, 0.0, M_PI};

  // 2 m in, one straight goal through the console.
  ASSERT_TRUE(mission({2.0, 0.0, 0.0}, "drive in").success);
  const Pose2D in = readTruth(truth_path).back().pose;
  const auto turn = mission(reverse, "turn around");
  ASSERT_TRUE(turn.success);
  const auto map = watch.map();  // the one the turn was planned on
  ASSERT_TRUE(map);
  // Behind the rover (the last sweep cannot see there): remembered ground beside the driven
  // path and the driven-over strip itself.
  const auto behind = knowledgeCounts(
      *map, [&](double x, double y) { return x > in.x_m - 0.9 && x < in.x_m - 0.15 && std::abs(y) < 0.6; });
  std::printf("behind the rover: %d driven over, %d remembered, %d measured, %d never seen\n",
              count(behind, Knowledge::DRIVEN_OVER), count(behind, Knowledge::REMEMBERED),
              count(behind, Knowledge::MEASURED), count(behind, Knowledge::NEVER_SEEN));
  EXPECT_GT(count(behind, Knowledge::DRIVEN_OVER), 1000);
  EXPECT_GT(count(behind, Knowledge::REMEMBERED), 1000);
  EXPECT_EQ(count(behind, Knowledge::MEASURED), 0);
  expectReached(readTruth(truth_path), turn.goal);
  // Now facing out over the driven path: a rock put down on it is seen by the next sweep.
  const Pose2D rock = placeRock(fifo, truth_path, 1.0);
  ASSERT_TRUE(sweepAndWait(watch));
  expectRockSeen(watch, rock);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "e2e_memory_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
