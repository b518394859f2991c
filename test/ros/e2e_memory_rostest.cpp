// End to end with the fused map's memory (issue 17), through the scripted operator and the
// console like e2e_corridor_turn. Ground truth from rover_sim's truth file decides.
//  ~scenario dead_end: dead_end_long, sweep, drive 2 m in, sweep, "reverse the heading where you
//    stand" planned on the remembered and driven-over ground.
//  ~scenario mars_yard: straight legs and turns around (over 10 m), then a rock placed on the
//    driven path through rover_sim's control FIFO, seen by the next sweep, and the heading
//    reversed once more; remembered rocks stay within the odometry's uncertainty of their places.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/elevation/elevation_map.h"
#include "rover_turn_assist/nodes/operator_script.h"
#include "rover_turn_assist/sim/scene.h"
#include "truth_file.h"

namespace
{
using rover_turn_assist::elevation::Knowledge;
using rover_turn_assist::teleop::Pose2D;

using rover_turn_assist::test::readTruth;
using rover_turn_assist::test::TruthRow;

double drivenM(const std::vector<TruthRow>& truth)
{
  double d = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i)
    d += std::hypot(truth[i].pose.x_m - truth[i - 1].pose.x_m, truth[i].pose.y_m - truth[i - 1].pose.y_m);
  return d;
}

/// The latest elevation_map and traversability (the mapper publishes both per sweep, with the
/// cloud's stamp); each pair is also handed to a check, if one is set.
class MapWatch
{
public:
  using Check = std::function<void(const rover_turn_assist::ElevationMap&, const nav_msgs::OccupancyGrid&)>;
  explicit MapWatch(ros::NodeHandle nh, Check check = {}) : check_(std::move(check))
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
    if (check_)
      check_(*map_, *trav_);
  }

  Check check_;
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
  rover_turn_assist::nodes::OperatorScript script(ros::NodeHandle(), options);
  const auto report = script.run();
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

/// The rover ended at the last mission's goal (map = odom = the scene's start pose, which is the
/// world's origin in both scenes), without a collision.
void expectReached(const std::vector<TruthRow>& truth, const Pose2D& goal)
{
  ASSERT_FALSE(truth.empty());
  const Pose2D& end = truth.back().pose;
  EXPECT_LE(std::hypot(end.x_m - goal.x_m, end.y_m - goal.y_m), 0.10);
  EXPECT_LE(std::abs(rover_turn_assist::teleop::angleDiff(end.yaw_rad, goal.yaw_rad)), 5.0 * M_PI / 180.0);
  EXPECT_EQ(truth.back().collisions, 0);
}

/// Every remembered lethal cell near a rock lies within the obstacle inflation (slope window 5 cm
/// plus a cell) and 3 x its own motion sigma of the rock's true surface (map = odom = world here).
struct RockCheck
{
  struct Rock
  {
    std::string name;
    double x, y, radius;
  };
  std::vector<Rock> rocks;
  std::mutex mutex;
  int checked = 0;
  std::vector<std::string> misplaced;

  void add(const std::string& name, double x, double y, double radius)
  {
    std::lock_guard<std::mutex> lock(mutex);
    rocks.push_back({name, x, y, radius});
  }

  void operator()(const rover_turn_assist::ElevationMap& map, const nav_msgs::OccupancyGrid& grid)
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto* knowledge = layerOf(map, rover_turn_assist::elevation::layer::KNOWLEDGE);
    const auto* motion = layerOf(map, rover_turn_assist::elevation::layer::MOTION_VARIANCE);
    if (!knowledge || !motion || map.width != grid.info.width || map.height != grid.info.height)
    {
      misplaced.push_back("a map without knowledge or motion_variance, or not of the grid's size");
      return;
    }
    for (std::uint32_t cy = 0; cy < map.height; ++cy)
      for (std::uint32_t cx = 0; cx < map.width; ++cx)
      {
        const std::size_t i = cy * map.width + cx;
        if ((*knowledge)[i] != static_cast<float>(Knowledge::REMEMBERED) || grid.data[i] != 100)
          continue;
        const double x = map.origin.position.x + (cx + 0.5) * map.resolution_m;
        const double y = map.origin.position.y + (cy + 0.5) * map.resolution_m;
        for (const Rock& r : rocks)
        {
          const double from_surface = std::hypot(x - r.x, y - r.y) - r.radius;
          if (from_surface > 0.3)
            continue;  // another obstacle's cell
          ++checked;
          if (from_surface > 0.05 + 0.015 + 3.0 * std::sqrt((*motion)[i]))
            misplaced.push_back(r.name + " cell at " + std::to_string(x) + ", " + std::to_string(y));
        }
      }
  }
};
}  // namespace

TEST(EndToEndMemory, TurnsAroundOnRememberedGround)
{
  ros::NodeHandle pnh("~");
  std::string truth_path, scenario, fifo;
  ASSERT_TRUE(pnh.getParam("truth_file", truth_path));
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  RockCheck rocks;
  for (const auto& c : rover_turn_assist::sim::loadScene("mars_yard").cylinders)
    if (c.z_base_m + c.height_m >= 0.10)  // pebbles are no obstacles
      rocks.add(c.name, c.center_x_m, c.center_y_m, c.radius_m);
  MapWatch watch{ros::NodeHandle(), [&](const auto& map, const auto& grid) {
                   if (scenario == "mars_yard")
                     rocks(map, grid);
                 }};
  const Pose2D reverse{0.0, 0.0, M_PI};

  if (scenario == "dead_end")
  {
    ASSERT_TRUE(mission({2.0, 0.0, 0.0}, "drive in").success);
    const Pose2D in = readTruth(truth_path).back().pose;
    const auto turn = mission(reverse, "turn around");
    ASSERT_TRUE(turn.success);
    const auto map = watch.map();  // the one the turn was planned on
    ASSERT_TRUE(map);
    // Behind the rover (the second sweep cannot see there): remembered ground beside the driven
    // path and the driven-over strip itself.
    const auto behind = knowledgeCounts(*map, [&](double x, double y) {
      return x > in.x_m - 0.9 && x < in.x_m - 0.15 && std::abs(y) < 0.6;
    });
    std::printf("behind the rover: %d driven over, %d remembered, %d measured, %d never seen\n",
                count(behind, Knowledge::DRIVEN_OVER), count(behind, Knowledge::REMEMBERED),
                count(behind, Knowledge::MEASURED), count(behind, Knowledge::NEVER_SEEN));
    EXPECT_GT(count(behind, Knowledge::DRIVEN_OVER), 1000);
    EXPECT_GT(count(behind, Knowledge::REMEMBERED), 1000);
    EXPECT_EQ(count(behind, Knowledge::MEASURED), 0);
    expectReached(readTruth(truth_path), turn.goal);
    return;
  }

  ASSERT_EQ(scenario, "mars_yard");
  ASSERT_TRUE(pnh.getParam("control_fifo", fifo));
  // Straight legs and turns around in the open part of the yard (no rock within 1.5 m of the
  // start); each turn is planned on what the sweeps before it saw and the driven path.
  ASSERT_TRUE(mission({1.2, 0.0, 0.0}, "leg 1").success);
  ASSERT_TRUE(mission(reverse, "turn 1").success);
  ASSERT_TRUE(mission({2.0, 0.0, 0.0}, "leg 2").success);
  ASSERT_TRUE(mission(reverse, "turn 2").success);
  ASSERT_TRUE(mission({1.5, 0.0, 0.0}, "leg 3").success);
  // A rock on ground driven over in leg 1, 0.8 m ahead of the rover now.
  const Pose2D rock = rover_turn_assist::teleop::compose(readTruth(truth_path).back().pose, {0.8, 0.0, 0.0});
  {
    std::ofstream control(fifo);
    control << "place_rock " << rock.x_m << " " << rock.y_m << " 0.12 0.20" << std::endl;
  }
  rocks.add("placed_rock", rock.x_m, rock.y_m, 0.12);
  const double before_last_m = drivenM(readTruth(truth_path));
  const auto last = mission(reverse, "last turn");
  ASSERT_TRUE(last.success);
  const auto truth = readTruth(truth_path);
  std::printf("driven %.2f m before the last turn, %.2f m in all\n", before_last_m, drivenM(truth));
  EXPECT_GE(before_last_m, 10.0);
  expectReached(truth, last.goal);

  // The sweep before the last turn saw the rock over the driven-over ground: measured, lethal.
  const auto map = watch.map();
  const auto grid = watch.traversability();
  ASSERT_TRUE(map && grid);
  ASSERT_EQ(map->width, grid->info.width);
  ASSERT_EQ(map->height, grid->info.height);
  const auto on_rock =
      knowledgeCounts(*map, [&](double x, double y) { return std::hypot(x - rock.x_m, y - rock.y_m) < 0.08; });
  EXPECT_GT(count(on_rock, Knowledge::MEASURED), 0);
  EXPECT_EQ(count(on_rock, Knowledge::DRIVEN_OVER), 0);
  int lethal = 0, known = 0;
  for (std::uint32_t cy = 0; cy < grid->info.height; ++cy)
    for (std::uint32_t cx = 0; cx < grid->info.width; ++cx)
    {
      const double x = grid->info.origin.position.x + (cx + 0.5) * grid->info.resolution;
      const double y = grid->info.origin.position.y + (cy + 0.5) * grid->info.resolution;
      const int v = grid->data[cy * grid->info.width + cx];
      if (std::hypot(x - rock.x_m, y - rock.y_m) < 0.08 && v >= 0)
      {
        ++known;
        lethal += v == 100;
      }
    }
  EXPECT_GT(known, 0);
  EXPECT_GE(lethal, known * 9 / 10) << lethal << " of " << known << " cells on the rock lethal";

  std::lock_guard<std::mutex> lock(rocks.mutex);
  std::printf("%d maps, %d remembered lethal rock cells checked\n", watch.pairs(), rocks.checked);
  EXPECT_GE(watch.pairs(), 6);
  EXPECT_GT(rocks.checked, 0);
  for (const auto& m : rocks.misplaced)
    ADD_FAILURE() << "remembered rock cell beyond the odometry's uncertainty: " << m;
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
