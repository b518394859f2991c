// Laser shadows on constructed scenes (rover_sim's world and ray caster), swept by the simulated
// tilting URG-04LX at the configured 1 deg steps, through the whole mapper (default chain and
// thresholds from config/outdoor_merlin.yaml).
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <sstream>

#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/mapper.h"
#include "rover_turn_assist/sim/scene.h"
#include "scene_sweep.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
const std::string SRC = RTA_SOURCE_DIR;
constexpr double TILT_STEP_RAD = M_PI / 180.0;  // urg_tilt_scan's step in config/outdoor_merlin.yaml
constexpr double NOISE_M = 0.003;

common::VehicleGeometry vehicle() { return common::vehicleGeometryFromUrdfFile(SRC + "/urdf/outdoor_merlin.urdf"); }

/// A flat scene (ground z = 0 unless given) with the given YAML items (boxes:, cylinders:).
std::unique_ptr<sim::World> flatWorld(const std::string& items, double ground_z_m = 0.0)
{
  std::ostringstream yaml;
  yaml << "name: shadow_test\ndescription: constructed\nground: {type: flat, z_m: " << ground_z_m
       << "}\nrover:\n  start_pose: [0.0, 0.0, 0.0]\n"
       << items;
  return std::make_unique<sim::World>(sim::parseScene(yaml.str(), "shadow_test", SRC + "/config/scenes"), vehicle());
}

struct Swept
{
  Mapper::Output out;
  MapperConfig config;
};

/// One sweep from base_link at T_world_base, mapped with the rover's pose and the laser origin.
Swept mapFrom(const sim::World& world, const Eigen::Isometry3d& T_world_base, bool shadow_bounds = true)
{
  Swept s;
  s.config = loadMapperConfigFile(SRC + "/config/outdoor_merlin.yaml", world.geometry());
  s.config.shadows.enabled = shadow_bounds;
  const auto pts = test::sceneSweepFrom(world, T_world_base, TILT_STEP_RAD, NOISE_M, 7);
  const Eigen::Vector3d base = T_world_base.translation();
  // Without the chain's along-lines fill_gaps pass ("along_lines", 4 cm), which, followed by the
  // across-lines pass, interpolates over short shadows behind low stones: these tests isolate
  // what the shadow rule decides.
  std::vector<FilterSpec> specs = loadFilterChainFile(SRC + "/config/elevation_filters.yaml");
  specs.erase(std::remove_if(specs.begin(), specs.end(), [](const FilterSpec& f) { return f.name == "along_lines"; }),
              specs.end());
  Mapper mapper(s.config, FilterChain(specs), base.x() + 2.0, base.y());
  mapper.integrate(pts);
  const double yaw = std::atan2(T_world_base.linear()(1, 0), T_world_base.linear()(0, 0));
  s.out =
      mapper.compute("map", RobotPose{base.x(), base.y(), yaw}, boundingLaserOrigin(world.geometry(), T_world_base));
  return s;
}

Swept mapAt(const sim::World& world, const sim::Pose2& pose, bool shadow_bounds = true)
{
  return mapFrom(world, world.baseTransform(pose), shadow_bounds);
}

int countKnowledge(const ElevationMap& m, Knowledge k)
{
  int n = 0;
  for (float v : m.layer(layer::KNOWLEDGE))
    n += v == static_cast<float>(k);
  return n;
}

/// Unknown cells in the geometric shadow of a cylinder at (x_m, 0) of radius r_m and top z_m cast
/// from the laser (2 cm beyond its end for the cell size), outside the cylinder.
int unknownInShadow(const Swept& s, const Eigen::Vector3d& laser, double x_m, double r_m, double z_m)
{
  const auto& grid = s.out.traversability;
  const double dc = x_m - laser.x();
  const double end = (dc + r_m) * laser.z() / (laser.z() - z_m) + 0.02;
  int unknown = 0;
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
    {
      const double dx = grid.cellCenterX(cx) - laser.x(), dy = grid.cellCenterY(cy) - laser.y();
      const double d = std::hypot(dx, dy);
      if (dx > 0.0 && d > dc && d < end && std::abs(dy) <= r_m * d / dc && std::hypot(dx - dc, dy) > r_m)
        unknown += grid.at(cx, cy) < 0;
    }
  return unknown;
}

std::unique_ptr<sim::World> stoneWorld(double x_m)
{
  std::ostringstream items;
  items << "cylinders:\n  - {name: stone, center: [" << x_m
        << ", 0.0], radius_m: 0.05, height_m: 0.04, z_base_m: 0.0}\n";
  return flatWorld(items.str());
}
}  // namespace

TEST(ShadowScene, CrossableGapOfOutdoorMerlin)
{
  const MapperConfig c = loadMapperConfigFile(SRC + "/config/outdoor_merlin.yaml", vehicle());
  // Wheel radius 0.075 m sinking at most the 0.05 m step; rise limited by the step (clearance 0.10 m).
  EXPECT_NEAR(c.shadows.crossable_gap_m, 2.0 * std::sqrt(0.005), 1e-9);
  EXPECT_NEAR(c.shadows.max_rise_m, 0.05, 1e-12);
}

// The case and the unit test it asks for: a 4 cm stone 0.85 m and 1 m ahead of the laser
// (shadows 11 and 13 cm long; swept at 1 deg the next scan line lands up to 6 cm beyond, so the
// unknown run is longer than fill_gaps bridges). The stone itself is an obstacle (its edge is a
// step); no cell of its shadow stays unknown, so no goal behind it is refused for the shadow.
// Without the shadow rule some do stay unknown (next test), so this can fail.
TEST(ShadowScene, FourCentimetreStoneMakesNoGoalBehindItUnplannable)
{
  const auto v = vehicle();
  const double laser_x = v.laserPose(0.0).translation().x();
  for (double stone_x : {1.0, laser_x + 0.85})
  {
    const auto world = stoneWorld(stone_x);
    const Swept with = mapAt(*world, {0.0, 0.0, 0.0});
    const Eigen::Vector3d laser = boundingLaserOrigin(v, world->baseTransform({0.0, 0.0, 0.0}));
    EXPECT_EQ(unknownInShadow(with, laser, stone_x, 0.05, 0.04), 0) << "stone at x = " << stone_x;
    // Bounded cells have the bounded cost, which the planner's threshold (50) lets through.
    const auto& k = with.out.map.layer(layer::KNOWLEDGE);
    for (std::size_t i = 0; i < k.size(); ++i)
      if (k[i] == static_cast<float>(Knowledge::BOUNDED))
      {
        ASSERT_TRUE(with.out.traversability.data[i] == with.config.traversability.bounded_cost ||
                    with.out.traversability.data[i] == 0);  // or in an assumed-free area
      }
  }
}

TEST(ShadowScene, WithoutBoundsTheStoneShadowStaysUnknown)
{
  const auto v = vehicle();
  // (At 1 m from the rover the run is short enough for fill_gaps to bridge it anyway.)
  for (double stone_x : {v.laserPose(0.0).translation().x() + 0.85})
  {
    const auto world = stoneWorld(stone_x);
    const Swept s = mapAt(*world, {0.0, 0.0, 0.0}, false);
    const Eigen::Vector3d laser = boundingLaserOrigin(v, world->baseTransform({0.0, 0.0, 0.0}));
    EXPECT_GT(unknownInShadow(s, laser, stone_x, 0.05, 0.04), 0) << "stone at x = " << stone_x;
    EXPECT_EQ(countKnowledge(s.out.map, Knowledge::BOUNDED), 0);
  }
}

// A 20 cm box casts a long shadow whose bound rises far above the step: it stays unknown.
TEST(ShadowScene, TwentyCentimetreBoxShadowStaysUnknown)
{
  const auto v = vehicle();
  const auto world =
      flatWorld("boxes:\n  - {name: box, center: [1.2, 0.0], size: [0.2, 0.2, 0.2], yaw_deg: 0, z_base_m: 0.0}\n");
  const Swept s = mapAt(*world, {0.0, 0.0, 0.0});
  const ElevationMap& m = s.out.map;
  const GridGeometry& g = m.geometry();
  const auto& k = m.layer(layer::KNOWLEDGE);
  const auto& h = m.layer(layer::FILTERED);
  const Eigen::Vector3d laser = (world->baseTransform({0, 0, 0}) * v.laserPose(0.0)).translation();
  int shadowed = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      // The geometric shadow of the box: behind its back face, within the rays grazing its top.
      const double d = x - laser.x(), back = 1.3 - laser.x();
      const double end = back * laser.z() / (laser.z() - 0.2);
      if (d <= back + 0.02 || d >= end - 0.05 || std::abs(y) > 0.08 * d / back)
        continue;
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      if (std::isfinite(h[i]))
        continue;
      ++shadowed;
      EXPECT_NE(k[i], static_cast<float>(Knowledge::BOUNDED)) << "cell at " << x << ", " << y;
      EXPECT_EQ(s.out.traversability.data[i], common::OccupancyGrid::UNKNOWN) << "cell at " << x << ", " << y;
      if (k[i] != static_cast<float>(Knowledge::SHADOWED))
        ADD_FAILURE() << "cell at " << x << ", " << y << " not SHADOWED: " << k[i];
    }
  EXPECT_GT(shadowed, 1000);
}

// A trench 30 cm wide and 30 cm deep right behind a 4 cm stone (the rover stands on a deck of
// boxes; the trench is the gap between them): none of its hidden cells becomes traversable.
// The same stone without the trench does give BOUNDED cells, so the rule is at work.
TEST(ShadowScene, HiddenHoleThirtyCentimetresWideIsNeverTraversable)
{
  const auto v = vehicle();
  const double stone_x = v.laserPose(0.0).translation().x() + 0.85, hole_x0 = stone_x + 0.05, hole_x1 = hole_x0 + 0.30;
  auto deck = [&](bool trench) {
    std::ostringstream items;
    const double near_len = hole_x0 + 3.0, far_len = 6.0 - hole_x1;
    items << "boxes:\n";
    if (trench)
    {
      items << "  - {name: near, center: [" << hole_x0 - near_len / 2 << ", 0.0], size: [" << near_len
            << ", 10.0, 0.3], yaw_deg: 0, z_base_m: -0.3}\n";
      items << "  - {name: far, center: [" << hole_x1 + far_len / 2 << ", 0.0], size: [" << far_len
            << ", 10.0, 0.3], yaw_deg: 0, z_base_m: -0.3}\n";
    }
    else
      items << "  - {name: deck, center: [1.5, 0.0], size: [9.0, 10.0, 0.3], yaw_deg: 0, z_base_m: -0.3}\n";
    items << "cylinders:\n  - {name: stone, center: [" << stone_x
          << ", 0.0], radius_m: 0.05, height_m: 0.04, z_base_m: 0.0}\n";
    return flatWorld(items.str(), -0.3);
  };
  const Eigen::Isometry3d on_deck(Eigen::Translation3d(0.0, 0.0, 0.0));
  {
    const auto world = deck(false);
    EXPECT_GT(countKnowledge(mapFrom(*world, on_deck).out.map, Knowledge::BOUNDED), 0);
  }
  const auto world = deck(true);
  const Swept s = mapFrom(*world, on_deck);
  const ElevationMap& m = s.out.map;
  const GridGeometry& g = m.geometry();
  const auto& k = m.layer(layer::KNOWLEDGE);
  const auto& count = m.layer(layer::COUNT);
  int hidden = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      if (x < hole_x0 || x > hole_x1 || std::abs(y) > 1.0)
        continue;
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      ASSERT_NE(k[i], static_cast<float>(Knowledge::BOUNDED)) << "cell at " << x << ", " << y;
      if (count[i] > 0.0f)
        continue;
      ++hidden;
      const int t = s.out.traversability.data[i];
      EXPECT_TRUE(t == common::OccupancyGrid::UNKNOWN || t >= 50) << "cell at " << x << ", " << y << ": " << t;
    }
  EXPECT_GT(hidden, 1000);
}

// In rover_sim's world the hidden ground never rises above the bound: every BOUNDED cell of
// sweeps over mars_yard_pebbles, checked against the surface the world's ray caster finds
// straight down at the cell's centre (the point the cell stands for; the rays that drew the bound
// crossed the cell within half a cell of it).
TEST(ShadowScene, BoundIsNeverBelowTheTrueHiddenGround)
{
  const auto v = vehicle();
  const auto world = sim::World::load("mars_yard_pebbles", v);
  int bounded = 0;
  for (const sim::Pose2& pose : {sim::Pose2{0.0, 0.0, 0.0}, sim::Pose2{0.3, 0.2, 0.3}, sim::Pose2{0.0, -0.2, -0.4}})
  {
    const Swept s = mapAt(*world, pose);
    const ElevationMap& m = s.out.map;
    const GridGeometry& g = m.geometry();
    const auto& k = m.layer(layer::KNOWLEDGE);
    const auto& bound = m.layer(layer::SHADOW_BOUND);
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx)
      {
        const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
        if (k[i] != static_cast<float>(Knowledge::BOUNDED))
          continue;
        ++bounded;
        ASSERT_TRUE(std::isfinite(bound[i]));
        double incidence;
        const Eigen::Vector3d from(g.cellCenterX(cx), g.cellCenterY(cy), 2.0);
        const double r = world->castRay(from, -Eigen::Vector3d::UnitZ(), 5.0, incidence);
        ASSERT_GE(r, 0.0);
        const double top = from.z() - r;
        // Range noise (3 mm) in the heights the bound is drawn through.
        EXPECT_LE(top, bound[i] + 0.005) << "cell " << g.cellCenterX(cx) << ", " << g.cellCenterY(cy);
      }
  }
  EXPECT_GT(bounded, 50);
}
