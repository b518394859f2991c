// The thesis' completely defined scene and the overhang scene from rover_turn_assist_sim, swept
// by a simulated tilting URG-04LX, through the whole mapper (default chain and thresholds).
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/mapper.h"
#include "scene_sweep.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
const std::string SRC = RTA_SOURCE_DIR;

struct SceneMap
{
  std::unique_ptr<sim::World> world;
  Mapper::Output out;
};

SceneMap mapScene(const std::string& scene, const std::vector<sim::Pose2>& poses, double noise_m)
{
  SceneMap s;
  const auto vehicle = common::vehicleGeometryFromUrdfFile(SRC + "/urdf/outdoor_merlin.urdf");
  s.world = sim::World::load(scene, vehicle);
  MapperConfig config = loadMapperConfigFile(SRC + "/config/outdoor_merlin.yaml", vehicle);
  std::vector<Point3f> pts;
  unsigned seed = 1;
  for (const auto& p : poses)
  {
    const auto sweep = test::sceneSweep(*s.world, p, 0.25 * M_PI / 180.0, noise_m, seed++);
    pts.insert(pts.end(), sweep.begin(), sweep.end());
  }
  GridGeometry g;
  g.resolution_m = config.grid.resolution_m;
  g.origin_x_m = -1.0;
  g.origin_y_m = -3.0;
  g.width = 500;
  g.height = 600;
  Mapper mapper(config, FilterChain(loadFilterChainFile(SRC + "/config/elevation_filters.yaml")), g);
  mapper.integrate(pts);
  s.out = mapper.compute("map");
  return s;
}

/// Signed distance of (x, y) from a yawed rectangle [m]: negative inside.
double rectDistance(const sim::BoxSpec& b, double x, double y)
{
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double lx = c * (x - b.center_x_m) + s * (y - b.center_y_m);
  const double ly = -s * (x - b.center_x_m) + c * (y - b.center_y_m);
  const double dx = std::fabs(lx) - b.size_x_m / 2, dy = std::fabs(ly) - b.size_y_m / 2;
  if (dx <= 0 && dy <= 0)
    return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}
}  // namespace

TEST(SceneBoxField, BoxTopsWithinOneCentimetreAndFootprintsWithinTwoCells)
{
  const SceneMap s = mapScene("box_field", {{0.0, 0.0, 0.0}, {0.6, 0.0, 0.0}}, 0.003);
  const ElevationMap& m = s.out.map;
  const GridGeometry& g = m.geometry();
  const auto& f = m.layer(layer::FILTERED);
  const double laser_z =
      s.world->baseTransform({0, 0, 0}).translation().z() + s.world->geometry().laserPose(0).translation().z();
  for (const auto& box : s.world->scene().boxes)
  {
    const double top = box.z_base_m + box.size_z_m;
    int outside = 0, high_cells = 0;
    std::vector<double> top_err;
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx)
      {
        const double d = rectDistance(box, g.cellCenterX(cx), g.cellCenterY(cy));
        const float h = f[static_cast<std::size_t>(cy) * g.width + cx];
        bool near_other = false;
        for (const auto& other : s.world->scene().boxes)
          near_other |= &other != &box && rectDistance(other, g.cellCenterX(cx), g.cellCenterY(cy)) < 0.1;
        if (!std::isfinite(h) || d > 0.5 || near_other)
          continue;
        if (h > 0.5 * top)
        {
          ++high_cells;
          if (d > 2 * g.resolution_m)
            ++outside;
        }
        if (d < -2 * g.resolution_m && top < laser_z)
        {
          top_err.push_back(std::fabs(h - top));
        }
      }
    EXPECT_GT(high_cells, 10) << box.name;
    EXPECT_EQ(outside, 0) << box.name << ": cells above half the box height beyond 2 cells of its footprint";
    if (top < laser_z)
    {
      // The top height (median over the cells 2 cells inside the footprint) within 1 cm, and
      // 95 % of those cells within 1 cm.
      ASSERT_GT(top_err.size(), 10u) << box.name;
      std::sort(top_err.begin(), top_err.end());
      EXPECT_LE(top_err[top_err.size() / 2], 0.01) << box.name;
      EXPECT_LE(top_err[top_err.size() * 95 / 100], 0.01)
          << box.name << ": " << top_err.size() << " top cells, worst " << top_err.back();
    }
  }
}

TEST(SceneOverhang, BarIsAFreeGapAndTheLowTableAnObstacle)
{
  const SceneMap s = mapScene("overhang", {{0.0, 0.0, 0.0}, {0.0, -1.0, 0.0}, {3.8, -2.0, M_PI}}, 0.003);
  const ElevationMap& m = s.out.map;
  const GridGeometry& g = m.geometry();
  const auto& cls = m.layer(layer::CLASS);
  const auto& trav = s.out.traversability;
  const sim::BoxSpec* bar = nullptr;
  const sim::BoxSpec* table = nullptr;
  for (const auto& b : s.world->scene().boxes)
    (b.name == "bar" ? bar : table) = &b;
  ASSERT_TRUE(bar && table);
  int gap_cells = 0, bar_hits = 0, bar_cells = 0, bar_lethal = 0, table_cells = 0, table_lethal = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      if (trav.data[i] == common::OccupancyGrid::UNKNOWN)
        continue;
      // The rover's lane under the bar, beyond the ceiling window (0.15 m) of the posts (y = +-0.75).
      if (rectDistance(*bar, x, y) <= 0.0 && std::fabs(y) < 0.5)
      {
        ++bar_cells;
        // Every cell that holds points of the bar is an overhang, and none is lethal.
        if (m.layer(layer::MAX)[i] > 0.4f)
        {
          ++bar_hits;
          gap_cells += static_cast<int>(cls[i]) == static_cast<int>(CellClass::GAP);
        }
        bar_lethal += trav.data[i] == common::OccupancyGrid::LETHAL;
      }
      if (rectDistance(*table, x, y) <= 0.0)
      {
        ++table_cells;
        table_lethal += trav.data[i] == common::OccupancyGrid::LETHAL;
      }
    }
  EXPECT_GT(bar_cells, 50);
  EXPECT_GT(bar_hits, 50);
  EXPECT_EQ(gap_cells, bar_hits);
  EXPECT_EQ(bar_lethal, 0) << bar_lethal << " of " << bar_cells;
  EXPECT_GT(table_cells, 50);
  EXPECT_EQ(table_lethal, table_cells) << table_lethal << " of " << table_cells;
}

// corridor_turn from the rover's start pose, one sweep at the driver's 1 deg tilt steps: the
// floor between the walls is free up to the slope window (0.05 m) plus the mixed cells at the
// walls' feet (points of floor and wall) from their faces. The footprint check keeps the rover
// off the walls; a wider lethal band would shrink the space the U-turn needs.
TEST(SceneCorridor, FloorIsFreeUpToTheWallFaces)
{
  const auto vehicle = common::vehicleGeometryFromUrdfFile(SRC + "/urdf/outdoor_merlin.urdf");
  const auto world = sim::World::load("corridor_turn", vehicle);
  MapperConfig config = loadMapperConfigFile(SRC + "/config/outdoor_merlin.yaml", vehicle);
  const double face_y_m = 0.65, end_face_x_m = 3.0, band_m = 0.08;
  for (unsigned seed = 1; seed <= 8; ++seed)
  {
    GridGeometry g;
    g.resolution_m = config.grid.resolution_m;
    g.origin_x_m = 0.0;
    g.origin_y_m = -1.0;
    g.width = 320;
    g.height = 200;
    Mapper mapper(config, FilterChain(loadFilterChainFile(SRC + "/config/elevation_filters.yaml")), g);
    mapper.integrate(test::sceneSweep(*world, {1.0, 0.0, 0.0}, M_PI / 180.0, 0.005, seed));
    const auto out = mapper.compute("map");
    int floor_cells = 0, lethal = 0;
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx)
      {
        const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
        const std::int8_t v = out.traversability.data[static_cast<std::size_t>(cy) * g.width + cx];
        // In the closed end's corners both walls' feet add up in the slope window.
        const bool corner = std::fabs(y) > face_y_m - 0.1 && x > end_face_x_m - 0.1;
        if (v == common::OccupancyGrid::UNKNOWN || std::fabs(y) > face_y_m - band_m || x > end_face_x_m - band_m ||
            corner)
          continue;
        ++floor_cells;
        if (v == common::OccupancyGrid::LETHAL)
        {
          ++lethal;
          if (lethal <= 5)
            ADD_FAILURE() << "seed " << seed << ": floor cell (" << x << ", " << y << ") is lethal";
        }
      }
    EXPECT_GT(floor_cells, 10000) << "seed " << seed;
    EXPECT_EQ(lethal, 0) << "seed " << seed << ": " << lethal << " of " << floor_cells << " floor cells lethal";
  }
}
