// The fused map's memory: knowledge of each cell, ageing from the odometry's covariance,
// forgetting beyond the bound, driven-over ground, and new obstacles over remembered ground.
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/mapper.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
/// 4 m x 2 m at 1 cm, origin (-1, -1): cell (cx, cy) is at x = -1 + cx / 100.
GridGeometry geometry()
{
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = 400;
  g.height = 200;
  g.origin_x_m = -1.0;
  g.origin_y_m = -1.0;
  return g;
}

GridConfig fusing()
{
  GridConfig c;
  c.fuse_sweeps = true;
  c.max_remembered_sigma_m = 0.10;
  return c;
}

Knowledge knowledgeAt(const ElevationMap& m, double x, double y)
{
  int cx, cy;
  m.geometry().worldToCell(x, y, cx, cy);
  return static_cast<Knowledge>(static_cast<int>(m.at(layer::KNOWLEDGE, cx, cy)));
}

float at(const ElevationMap& m, const std::string& name, double x, double y)
{
  int cx, cy;
  m.geometry().worldToCell(x, y, cx, cy);
  return m.at(name, cx, cy);
}

/// The odometry at (x, 0) with these standard deviations of position and heading.
OdometrySample odometry(double x, double pos_sigma, double yaw_sigma, double yaw = 0.0)
{
  return OdometrySample{x, 0.0, yaw, pos_sigma * pos_sigma, yaw_sigma * yaw_sigma};
}

const RobotBox FOOTPRINT{-0.11, 0.51, -0.22, 0.22};  // the URDF chassis box

/// A fusing mapper without filters that marks FOOTPRINT.
MapperConfig fusingMapper()
{
  MapperConfig config;
  config.grid = fusing();
  config.footprint = FOOTPRINT;
  return config;
}

/// Traversability of the cell containing (x, y).
int costAt(const Mapper::Output& out, double x, double y)
{
  int cx, cy;
  out.map.geometry().worldToCell(x, y, cx, cy);
  return out.traversability.at(cx, cy);
}
}  // namespace

TEST(Memory, ReplaceModeKnowsOnlyTheLastSweep)
{
  ElevationGrid grid(GridConfig{}, geometry());
  grid.integrate({{0.505f, 0.005f, 0.02f}});
  const ElevationMap m = grid.toMap();
  EXPECT_EQ(knowledgeAt(m, 0.505, 0.005), Knowledge::MEASURED);
  EXPECT_EQ(knowledgeAt(m, 0.515, 0.005), Knowledge::NEVER_SEEN);
  for (float k : m.layer(layer::KNOWLEDGE))
    ASSERT_FALSE(std::isnan(k));
}

TEST(Memory, EarlierSweepsAreRememberedAndAgeWithTheOdometry)
{
  ElevationGrid grid(fusing(), geometry());
  grid.updateOdometry(odometry(0.0, 0.01, 0.01));
  grid.integrate({{0.505f, 0.005f, 0.02f}, {1.505f, 0.005f, 0.03f}});
  EXPECT_EQ(knowledgeAt(grid.toMap(), 0.505, 0.005), Knowledge::MEASURED);
  const float est = at(grid.toMap(), layer::ESTIMATE_VARIANCE, 0.505, 0.005);

  // 0.5 m driven: the odometry's sigmas grew by 1 cm and 0.025 rad.
  grid.updateOdometry(odometry(0.5, 0.02, 0.035));
  grid.integrate({{-0.505f, 0.005f, 0.0f}});
  const ElevationMap m = grid.toMap();
  EXPECT_EQ(knowledgeAt(m, -0.505, 0.005), Knowledge::MEASURED);
  EXPECT_EQ(at(m, layer::MOTION_VARIANCE, -0.505, 0.005), 0.0f);
  // At the rover (0.505 is 5 mm from it) the heading error hardly counts.
  EXPECT_EQ(knowledgeAt(m, 0.505, 0.005), Knowledge::REMEMBERED);
  const double near = 1e-4 + 0.025 * 0.025 * (0.005 * 0.005 + 0.005 * 0.005);
  EXPECT_NEAR(at(m, layer::MOTION_VARIANCE, 0.505, 0.005), near, 1e-7);
  EXPECT_NEAR(at(m, layer::ESTIMATE_VARIANCE, 0.505, 0.005), est + near, 1e-7);
  EXPECT_FLOAT_EQ(at(m, layer::MEAN, 0.505, 0.005), 0.02f);
  const double far = 1e-4 + 0.025 * 0.025 * (1.005 * 1.005 + 0.005 * 0.005);
  EXPECT_NEAR(at(m, layer::MOTION_VARIANCE, 1.505, 0.005), far, 1e-7);
  EXPECT_EQ(knowledgeAt(m, 1.505, 0.005), Knowledge::REMEMBERED);

  // Another 0.5 m with a heading sigma grown to 0.15 rad: the first sweep's cells, 0.5 m from the
  // rover, grew by 0.02^2 + (0.14 * 0.5)^2 < 0.1^2: kept; the second's, 1.5 m behind, by
  // 0.01^2 + (0.115 * 1.5)^2 > 0.1^2: forgotten.
  grid.updateOdometry(odometry(1.0, 0.03, 0.15));
  const ElevationMap later = grid.toMap();
  EXPECT_EQ(knowledgeAt(later, 0.505, 0.005), Knowledge::REMEMBERED);
  EXPECT_EQ(knowledgeAt(later, 1.505, 0.005), Knowledge::REMEMBERED);
  EXPECT_EQ(knowledgeAt(later, -0.505, 0.005), Knowledge::NEVER_SEEN);
  EXPECT_TRUE(std::isnan(at(later, layer::MEAN, -0.505, 0.005)));
  EXPECT_TRUE(std::isnan(at(later, layer::ELEVATION, -0.505, 0.005)));
}

TEST(Memory, AForgottenCellStartsAfreshWhenSeenAgain)
{
  ElevationGrid grid(fusing(), geometry());
  grid.integrate({{0.505f, 0.005f, 0.30f}});
  grid.updateOdometry(odometry(0.0, 0.14, 0.0));  // grown by 0.14 m > the bound
  EXPECT_TRUE(std::isnan(at(grid.toMap(), layer::MEAN, 0.505, 0.005)));
  const BinningStats s = grid.integrate({{0.505f, 0.005f, 0.0f}});  // far below: no gate applies
  EXPECT_EQ(s.cells_rejected, 0u);
  const ElevationMap m = grid.toMap();
  EXPECT_FLOAT_EQ(at(m, layer::MEAN, 0.505, 0.005), 0.0f);
  EXPECT_EQ(at(m, layer::COUNT, 0.505, 0.005), 1.0f);
}

TEST(Memory, AnOdometryRestartForgetsEverything)
{
  ElevationGrid grid(fusing(), geometry());
  grid.updateOdometry(odometry(0.0, 0.02, 0.02));
  grid.integrate({{0.505f, 0.005f, 0.02f}});
  EXPECT_FALSE(grid.updateOdometry(odometry(NAN, 0.01, 0.01)));
  EXPECT_EQ(knowledgeAt(grid.toMap(), 0.505, 0.005), Knowledge::MEASURED);
  EXPECT_TRUE(grid.updateOdometry(odometry(0.0, 0.01, 0.01)));  // sigmas fell: a new odometry
  EXPECT_EQ(knowledgeAt(grid.toMap(), 0.505, 0.005), Knowledge::NEVER_SEEN);
}

TEST(Memory, DrivenOverGroundIsFreeWhileItLiesInsideTheShrunkFootprint)
{
  ElevationGrid grid(fusing(), geometry());
  grid.updateOdometry(odometry(0.0, 0.01, 0.01));
  grid.markDrivenOver(FOOTPRINT);
  ElevationMap m = grid.toMap();
  EXPECT_EQ(knowledgeAt(m, 0.205, 0.005), Knowledge::DRIVEN_OVER);
  EXPECT_EQ(knowledgeAt(m, 0.495, 0.205), Knowledge::DRIVEN_OVER);  // 1.5 cm inside the corner
  EXPECT_EQ(knowledgeAt(m, 0.205, 0.235), Knowledge::NEVER_SEEN);   // beside it
  EXPECT_TRUE(std::isnan(at(m, layer::ELEVATION, 0.205, 0.005)));   // no height: only "free"
  ElevationMap for_planner = m;
  const auto grid_cost = computeTraversability(for_planner, TraversabilityConfig{});
  int cx, cy;
  m.geometry().worldToCell(0.205, 0.005, cx, cy);
  EXPECT_EQ(grid_cost.at(cx, cy), common::OccupancyGrid::FREE);
  m.geometry().worldToCell(0.205, 0.235, cx, cy);
  EXPECT_EQ(grid_cost.at(cx, cy), common::OccupancyGrid::UNKNOWN);

  // Driven on 1 m (no new marking): the position sigma grew by 5 cm, the heading's not at all;
  // cells within 5 cm of the footprint's edges are no longer sure.
  grid.updateOdometry(odometry(1.0, 0.06, 0.01));
  m = grid.toMap();
  EXPECT_EQ(knowledgeAt(m, 0.205, 0.005), Knowledge::DRIVEN_OVER);
  EXPECT_EQ(knowledgeAt(m, 0.205, 0.165), Knowledge::DRIVEN_OVER);  // 5.5 cm inside
  EXPECT_EQ(knowledgeAt(m, 0.205, 0.185), Knowledge::NEVER_SEEN);   // 3.5 cm inside
  EXPECT_EQ(knowledgeAt(m, 0.485, 0.005), Knowledge::NEVER_SEEN);   // 2.5 cm behind the front
}

TEST(Memory, DrivingOverARememberedCellFreesIt)
{
  // An older sweep's wall-like cell where the rover has since driven: the drive is the newer evidence.
  Mapper mapper(fusingMapper(), FilterChain(), geometry());
  mapper.updateOdometry(odometry(-0.5, 0.01, 0.01));
  mapper.integrate({{0.205f, 0.005f, 0.0f}, {0.205f, 0.005f, 0.25f}});  // a vertical cell
  EXPECT_EQ(costAt(mapper.compute("odom"), 0.205, 0.005), common::OccupancyGrid::LETHAL);
  mapper.updateOdometry(odometry(0.0, 0.02, 0.01));  // drove 0.5 m onto it
  const auto out = mapper.compute("odom");
  EXPECT_EQ(knowledgeAt(out.map, 0.205, 0.005), Knowledge::DRIVEN_OVER);
  EXPECT_EQ(costAt(out, 0.205, 0.005), common::OccupancyGrid::FREE);
}

TEST(Memory, ARockPlacedAfterTheRoverPassedOverridesTheRememberedGround)
{
  Mapper mapper(fusingMapper(), FilterChain(), geometry());
  // A sweep sees flat ground ahead, the rover drives over it and on.
  mapper.updateOdometry(odometry(-0.8, 0.01, 0.01));
  std::vector<Point3f> ground;
  for (float x = 0.0f; x < 0.6f; x += 0.01f)
    for (float y = -0.2f; y < 0.2f; y += 0.01f)
      ground.push_back({x + 0.005f, y + 0.005f, 0.0f});
  mapper.integrate(ground);
  for (double x = -0.8; x <= 0.0; x += 0.01)
    mapper.updateOdometry(odometry(x, 0.01 + 0.02 * (x + 0.8), 0.01 + 0.02 * (x + 0.8)));
  // ... drives back, and a rock 0.3 m high now stands at (0.3, 0).
  mapper.updateOdometry(odometry(-0.9, 0.01 + 0.02 * 1.7, 0.01 + 0.02 * 1.7, M_PI));
  EXPECT_EQ(knowledgeAt(mapper.compute("odom").map, 0.3, 0.0), Knowledge::DRIVEN_OVER);
  std::vector<Point3f> rock;  // its top, seen from above
  for (float x = 0.25f; x < 0.35f; x += 0.01f)
    for (float y = -0.05f; y < 0.05f; y += 0.01f)
      rock.push_back({x + 0.005f, y + 0.005f, 0.3f});
  const BinningStats s = mapper.integrate(rock);
  EXPECT_GT(s.cells_overridden, 0u);
  const auto out = mapper.compute("odom");
  EXPECT_EQ(knowledgeAt(out.map, 0.3, 0.0), Knowledge::MEASURED);
  EXPECT_EQ(costAt(out, 0.3, 0.0), common::OccupancyGrid::LETHAL);
  // Ground driven over but not hit by this sweep stays driven over.
  EXPECT_EQ(knowledgeAt(out.map, 0.1, 0.1), Knowledge::DRIVEN_OVER);
}

TEST(Memory, ALowerSweepDoesNotEraseARememberedObstacle)
{
  ElevationGrid grid(fusing(), geometry());
  grid.integrate({{0.505f, 0.005f, 0.20f}});
  const BinningStats s = grid.integrate({{0.505f, 0.005f, 0.0f}});
  EXPECT_EQ(s.cells_rejected, 1u);
  const ElevationMap m = grid.toMap();
  EXPECT_FLOAT_EQ(at(m, layer::MEAN, 0.505, 0.005), 0.20f);
  EXPECT_EQ(knowledgeAt(m, 0.505, 0.005), Knowledge::REMEMBERED);
}

TEST(Memory, TheVehicleFileFusesAndMarksTheChassisBox)
{
  const auto vehicle = common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  const MapperConfig c = loadMapperConfigFile(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml", vehicle);
  EXPECT_TRUE(c.grid.fuse_sweeps);
  EXPECT_TRUE(c.mark_driven_over);
  EXPECT_DOUBLE_EQ(c.grid.max_remembered_sigma_m, 0.10);
  EXPECT_DOUBLE_EQ(c.footprint.min_x_m, vehicle.footprint_min_x_m);
  EXPECT_DOUBLE_EQ(c.footprint.max_x_m, vehicle.footprint_max_x_m);
  EXPECT_DOUBLE_EQ(c.footprint.max_y_m, vehicle.footprint_half_width_m);
}
