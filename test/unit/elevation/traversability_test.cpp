#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/traversability.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
ElevationMap flatMap(int w, int h, double res)
{
  GridGeometry g;
  g.resolution_m = res;
  g.width = w;
  g.height = h;
  g.origin_x_m = 1.0;
  g.origin_y_m = -2.0;
  ElevationMap m(g);
  m.add(layer::ELEVATION, 0.0f);
  m.add(layer::CLASS, static_cast<float>(CellClass::FROM_ABOVE));
  return m;
}

void setCell(ElevationMap& m, int x, int y, float h, CellClass c = CellClass::FROM_ABOVE)
{
  const std::size_t i = static_cast<std::size_t>(y) * m.geometry().width + x;
  m.layer(layer::ELEVATION)[i] = h;
  m.layer(layer::CLASS)[i] = static_cast<float>(c);
}
}  // namespace

TEST(Traversability, FlatGroundIsFreeAndKeepsTheGeometry)
{
  ElevationMap m = flatMap(40, 30, 0.01);
  const auto grid = computeTraversability(m, TraversabilityConfig{});
  ASSERT_TRUE(grid.consistent());
  EXPECT_EQ(grid.width, 40);
  EXPECT_EQ(grid.height, 30);
  EXPECT_DOUBLE_EQ(grid.origin_x_m, 1.0);
  EXPECT_DOUBLE_EQ(grid.origin_y_m, -2.0);
  for (auto v : grid.data)
    EXPECT_EQ(v, common::OccupancyGrid::FREE);
  EXPECT_EQ(m.at(layer::CLASS, 5, 5), static_cast<float>(CellClass::TRAVERSABLE));
}

TEST(Traversability, UnknownCellsBecomeTheConfiguredValue)
{
  ElevationMap m = flatMap(20, 20, 0.01);
  setCell(m, 3, 4, NAN);
  TraversabilityConfig c;
  EXPECT_EQ(computeTraversability(m, c).at(3, 4), common::OccupancyGrid::UNKNOWN);
  c.unknown_value = 100;
  EXPECT_EQ(computeTraversability(m, c).at(3, 4), common::OccupancyGrid::LETHAL);
  c.unknown_value = 101;
  EXPECT_THROW(computeTraversability(m, c), ConfigError);
}

TEST(Traversability, StepsAboveTheThresholdAreLethalOnTheHighSide)
{
  ElevationMap m = flatMap(60, 40, 0.01);
  for (int y = 10; y < 30; ++y)
    for (int x = 30; x < 50; ++x)
      setCell(m, x, y, 0.2f);  // a 0.2 m box
  for (int y = 10; y < 30; ++y)
    setCell(m, 5, y, 0.03f);  // a 3 cm sill: climbable
  const auto grid = computeTraversability(m, TraversabilityConfig{});
  EXPECT_EQ(grid.at(30, 10), common::OccupancyGrid::LETHAL);
  EXPECT_EQ(grid.at(40, 20), common::OccupancyGrid::LETHAL);  // inside the step window of the edge
  // A box wider than twice the step window: its top is a plateau, lethal as a whole.
  ElevationMap wide = flatMap(120, 120, 0.01);
  for (int y = 20; y < 100; ++y)
    for (int x = 20; x < 100; ++x)
      setCell(wide, x, y, 0.2f);
  EXPECT_EQ(computeTraversability(wide, TraversabilityConfig{}).at(60, 60), common::OccupancyGrid::LETHAL);
  EXPECT_EQ(computeTraversability(wide, TraversabilityConfig{}).at(5, 5), common::OccupancyGrid::FREE);
  // The floor beyond the slope window of the edge (5 cells) is free.
  EXPECT_EQ(grid.at(24, 20), common::OccupancyGrid::FREE);
  EXPECT_LT(grid.at(5, 20), common::OccupancyGrid::LETHAL);
  EXPECT_GT(grid.at(5, 20), common::OccupancyGrid::FREE);
  EXPECT_EQ(grid.at(15, 35), common::OccupancyGrid::FREE);
}

TEST(Traversability, SlopeBeyondTheLimitIsLethal)
{
  for (double deg : {10.0, 30.0})
  {
    ElevationMap m = flatMap(50, 50, 0.01);
    for (int y = 0; y < 50; ++y)
      for (int x = 0; x < 50; ++x)
        setCell(m, x, y, static_cast<float>(std::tan(deg * M_PI / 180.0) * 0.01 * x));
    TraversabilityConfig c;
    c.max_step_m = 1.0;  // only the slope is tested
    const auto grid = computeTraversability(m, c);
    if (deg > 20.0)
      EXPECT_EQ(grid.at(25, 25), common::OccupancyGrid::LETHAL) << deg;
    else
    {
      // 10 deg of 20 -> cost about 99 * 0.5; a plane has no roughness.
      EXPECT_NEAR(grid.at(25, 25), 99.0 * (10.0 * M_PI / 180.0) / c.max_slope_rad, 2.0) << deg;
    }
  }
}

/// A cylinder of radius r_m and height z_m standing at (cx, cy) on flat ground (1 cm cells).
ElevationMap pebbleMap(double r_m, float z_m)
{
  ElevationMap m = flatMap(80, 80, 0.01);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      if (std::hypot(x - 40, y - 40) * 0.01 <= r_m)
        setCell(m, x, y, z_m);
  return m;
}

TEST(Traversability, AStepBelowTheClimbableStepIsNoObstacle)
{
  // A 4 cm pebble (below the 5 cm step): its steep edge is part of the step the wheels climb,
  // so no cell is lethal and the worst costs what the step costs (99 x 4 / 5).
  ElevationMap pebble = pebbleMap(0.06, 0.04f);
  const auto grid = computeTraversability(pebble, TraversabilityConfig{});
  int worst = 0;
  for (auto v : grid.data)
    worst = std::max(worst, static_cast<int>(v));
  EXPECT_EQ(worst, 79);
  // The same pebble 7 cm high is an obstacle: the top and the ground at its foot are lethal.
  ElevationMap rock = pebbleMap(0.06, 0.07f);
  const auto lethal = computeTraversability(rock, TraversabilityConfig{});
  EXPECT_EQ(lethal.at(40, 40), common::OccupancyGrid::LETHAL);
  EXPECT_EQ(lethal.at(40 + 7, 40), common::OccupancyGrid::LETHAL);
  EXPECT_EQ(lethal.at(40 + 15, 40), common::OccupancyGrid::FREE);
}

TEST(Traversability, ASlopeBeyondTheLimitStaysLethalWhateverTheStep)
{
  // 25 deg over the whole map (limit 20 deg): the rise across the step window exceeds what a
  // slope at the limit rises there, so the slope counts even with steps of any height allowed.
  ElevationMap m = flatMap(60, 60, 0.01);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x)
      setCell(m, x, y, static_cast<float>(std::tan(25.0 * M_PI / 180.0) * 0.01 * x));
  TraversabilityConfig c;
  c.max_step_m = 1.0;
  EXPECT_EQ(computeTraversability(m, c).at(30, 30), common::OccupancyGrid::LETHAL);
}

TEST(Traversability, RoughnessBeyondTheLimitIsLethal)
{
  ElevationMap m = flatMap(40, 40, 0.01);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      setCell(m, x, y, ((x + y) % 2) ? 0.04f : -0.04f);
  TraversabilityConfig c;
  c.max_step_m = 1.0;
  EXPECT_EQ(computeTraversability(m, c).at(20, 20), common::OccupancyGrid::LETHAL);
}

TEST(Traversability, HonoursPfaffClasses)
{
  ElevationMap m = flatMap(30, 30, 0.01);
  setCell(m, 10, 10, 0.0f, CellClass::VERTICAL);
  setCell(m, 20, 20, 0.0f, CellClass::GAP);  // elevation already holds the floor under the bar
  const auto grid = computeTraversability(m, TraversabilityConfig{});
  EXPECT_EQ(grid.at(10, 10), common::OccupancyGrid::LETHAL);
  EXPECT_EQ(grid.at(20, 20), common::OccupancyGrid::FREE);
}

TEST(MapperConfig, LoadsTheVehicleFileAndRejectsUnknownKeys)
{
  const auto vehicle = common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  const MapperConfig c = loadMapperConfigFile(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml", vehicle);
  EXPECT_DOUBLE_EQ(c.grid.resolution_m, 0.01);
  EXPECT_NEAR(c.grid.gap_clearance_m, vehicle.height_m + c.overhang_margin_m, 1e-12);
  ParamMap p("elevation_mapper");
  p.set("max_stepp_m", 0.1);
  EXPECT_THROW(mapperConfigFromParams(p, vehicle), ConfigError);
  ParamMap q("elevation_mapper");
  q.set("max_slope_rad", 2.0);
  EXPECT_THROW(mapperConfigFromParams(q, vehicle), ConfigError);
  ParamMap r("elevation_mapper");
  r.set("fuse_sweeps", 1L);
  EXPECT_THROW(mapperConfigFromParams(r, vehicle), ConfigError);
}
