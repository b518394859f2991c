// Wall faces versus real ceilings, and the areas a tilting laser cannot see (footprint, blind zone).
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/traversability.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
const std::string URDF = std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf";

ElevationMap floorMap(int w, int h, float value = 0.0f)
{
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = w;
  g.height = h;
  ElevationMap m(g);
  m.add(layer::ELEVATION, value);
  m.add(layer::CLASS, std::isnan(value) ? NAN : static_cast<float>(CellClass::FROM_ABOVE));
  m.add(layer::MIN, value);
  m.add(layer::MAX, value);
  m.add(layer::CEILING, NAN);
  return m;
}

/// A column of VERTICAL cells at x: points from 0 to max, a gap up to ceiling (NaN: none).
void wallColumn(ElevationMap& m, int x, float max, float ceiling)
{
  for (int y = 0; y < m.geometry().height; ++y)
  {
    const std::size_t i = static_cast<std::size_t>(y) * m.geometry().width + x;
    m.layer(layer::ELEVATION)[i] = max;
    m.layer(layer::CLASS)[i] = static_cast<float>(CellClass::VERTICAL);
    m.layer(layer::MIN)[i] = 0.0f;
    m.layer(layer::MAX)[i] = max;
    m.layer(layer::CEILING)[i] = ceiling;
  }
}
}  // namespace

TEST(TraversabilityCeiling, AWallFaceSplitOverTwoCellsIsNoCeiling)
{
  // Floor cells 8 cm from the wall: beyond the slope window (5 cm), inside the ceiling window (10 cm).
  ElevationMap wall = floorMap(60, 20);
  wallColumn(wall, 30, 0.45f, 0.32f);  // its points leave a gap 0.18 .. 0.32
  wallColumn(wall, 31, 0.45f, NAN);    // the neighbour's points fill that gap
  EXPECT_NE(computeTraversability(wall, TraversabilityConfig{}).at(22, 10), common::OccupancyGrid::LETHAL);

  // A low table top sampled every 6 cells (no points across its gap): the floor cells between
  // the samples lie under it; the floor in front of its edge does not.
  ElevationMap table = floorMap(60, 20);
  for (int x = 30; x <= 54; x += 6)
    wallColumn(table, x, 0.29f, 0.25f);
  const auto grid = computeTraversability(table, TraversabilityConfig{});
  EXPECT_EQ(grid.at(33, 10), common::OccupancyGrid::LETHAL);
  EXPECT_EQ(grid.at(51, 10), common::OccupancyGrid::LETHAL);
  EXPECT_NE(grid.at(22, 10), common::OccupancyGrid::LETHAL);
}

TEST(TraversabilityCeiling, AStrayPointAtAWallsFootDoesNotInflateTheWall)
{
  // The foot cell beside a wall holds floor points and one wall point 0.28 m up (range noise
  // along a grazing ray): a ceiling of one cell, under which only that cell lies.
  ElevationMap m = floorMap(60, 20);
  wallColumn(m, 40, 0.45f, NAN);
  const std::size_t foot = static_cast<std::size_t>(10) * 60 + 39;
  m.layer(layer::CLASS)[foot] = static_cast<float>(CellClass::VERTICAL);
  m.layer(layer::MAX)[foot] = 0.28f;
  m.layer(layer::CEILING)[foot] = 0.28f;
  const auto grid = computeTraversability(m, TraversabilityConfig{});
  EXPECT_EQ(grid.at(39, 10), common::OccupancyGrid::LETHAL);
  for (int x = 20; x < 33; ++x)
    EXPECT_NE(grid.at(x, 10), common::OccupancyGrid::LETHAL) << "x = " << x;
}

TEST(AssumedFree, FootprintAndBlindZoneFollowTheUrdf)
{
  const auto v = common::vehicleGeometryFromUrdfFile(URDF);
  const auto boxes = assumedFreeBoxes(v, true, true, 0.03);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_NEAR(boxes[0].min_x_m, v.footprint_min_x_m - 0.03, 1e-12);
  EXPECT_NEAR(boxes[0].max_x_m, v.footprint_max_x_m + 0.03, 1e-12);
  EXPECT_NEAR(boxes[0].max_y_m, v.footprint_half_width_m + 0.03, 1e-12);
  EXPECT_NEAR(boxes[0].min_y_m, -boxes[0].max_y_m, 1e-12);
  // URDF: laser on the tilt axis 0.45 m ahead of base_link, 0.35 m up, lowest tilt -40 deg.
  ASSERT_NEAR(v.tilt_min_rad, -40.0 * M_PI / 180.0, 1e-3);
  EXPECT_NEAR(boxes[1].min_x_m, v.footprint_max_x_m - 0.03, 1e-12);
  EXPECT_NEAR(boxes[1].max_x_m, 0.45 + 0.35 / std::tan(-v.tilt_min_rad) + 0.03, 1e-6);
  EXPECT_EQ(assumedFreeBoxes(v, false, true, 0.0).size(), 1u);
  EXPECT_TRUE(assumedFreeBoxes(v, false, false, 0.0).empty());
  EXPECT_THROW(assumedFreeBoxes(v, true, true, -0.01), ConfigError);
}

TEST(AssumedFree, OnlyUnknownCellsInsideThePlacedBoxesBecomeFree)
{
  ElevationMap m = floorMap(100, 100, NAN);
  // A seen obstacle inside the box keeps its cost; cell (50, 70) is 0.2 m ahead of a robot at
  // the centre facing +y.
  const std::size_t obstacle = 70u * 100u + 50u;
  m.layer(layer::ELEVATION)[obstacle] = 0.3f;
  m.layer(layer::CLASS)[obstacle] = static_cast<float>(CellClass::VERTICAL);
  const std::vector<RobotBox> boxes{{-0.1, 0.3, -0.05, 0.05}};
  const RobotPose pose{0.505, 0.505, M_PI / 2};  // cell (50, 50)'s centre
  const auto grid = computeTraversability(m, TraversabilityConfig{}, boxes, pose);
  EXPECT_EQ(grid.at(50, 50), common::OccupancyGrid::FREE);
  EXPECT_EQ(grid.at(50, 41), common::OccupancyGrid::FREE);     // 0.09 m behind
  EXPECT_EQ(grid.at(54, 60), common::OccupancyGrid::FREE);     // 0.04 m to the right
  EXPECT_EQ(grid.at(50, 79), common::OccupancyGrid::FREE);     // 0.29 m ahead
  EXPECT_EQ(grid.at(50, 81), common::OccupancyGrid::UNKNOWN);  // beyond the box
  EXPECT_EQ(grid.at(56, 60), common::OccupancyGrid::UNKNOWN);
  EXPECT_EQ(grid.at(50, 38), common::OccupancyGrid::UNKNOWN);
  EXPECT_EQ(grid.at(50, 70), common::OccupancyGrid::LETHAL);
  // Without a pose nothing is assumed.
  EXPECT_EQ(computeTraversability(m, TraversabilityConfig{}).at(50, 50), common::OccupancyGrid::UNKNOWN);
}

TEST(AssumedFree, ConfiguredInTheMapperSection)
{
  const auto v = common::vehicleGeometryFromUrdfFile(URDF);
  const MapperConfig c = loadMapperConfigFile(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml", v);
  EXPECT_EQ(c.assumed_free.size(), 2u);
  ParamMap p("elevation_mapper");
  p.set("assume_footprint_free", false);
  p.set("assume_blind_zone_free", false);
  EXPECT_TRUE(mapperConfigFromParams(p, v).assumed_free.empty());
  ParamMap bad("elevation_mapper");
  bad.set("assumed_free_margin_m", -0.1);
  EXPECT_THROW(mapperConfigFromParams(bad, v), ConfigError);
}
