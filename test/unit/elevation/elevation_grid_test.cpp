#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>
#include <random>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/mapper.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
GridGeometry smallGeometry(int w = 10, int h = 8)
{
  GridGeometry g;
  g.resolution_m = 0.1;
  g.width = w;
  g.height = h;
  g.origin_x_m = -0.5;
  g.origin_y_m = 1.0;
  return g;
}
}  // namespace

TEST(ElevationGrid, BinsThesisAverageWithWelfordVariance)
{
  ElevationGrid grid(GridConfig{}, smallGeometry());
  // Cell (2, 3) spans x [-0.3, -0.2), y [1.3, 1.4).
  const std::vector<float> z{0.10f, 0.12f, 0.17f, 0.09f};
  std::vector<Point3f> pts;
  for (float v : z)
    pts.push_back({-0.25f, 1.35f, v});
  const BinningStats s = grid.integrate(pts);
  EXPECT_EQ(s.accepted, 4u);
  EXPECT_EQ(s.cells_updated, 1u);
  const ElevationMap m = grid.toMap();
  double mean = 0.0;
  for (float v : z)
    mean += v;
  mean /= 4.0;
  double var = 0.0;
  for (float v : z)
    var += (v - mean) * (v - mean);
  var /= 3.0;
  EXPECT_NEAR(m.at(layer::MEAN, 2, 3), mean, 1e-6);
  EXPECT_NEAR(m.at(layer::VARIANCE, 2, 3), var, 1e-8);
  EXPECT_EQ(m.at(layer::COUNT, 2, 3), 4.0f);
  EXPECT_FLOAT_EQ(m.at(layer::MIN, 2, 3), 0.09f);
  EXPECT_FLOAT_EQ(m.at(layer::MAX, 2, 3), 0.17f);
  EXPECT_EQ(m.at(layer::CLASS, 2, 3), static_cast<float>(CellClass::FROM_ABOVE));
  EXPECT_NEAR(m.at(layer::ELEVATION, 2, 3), mean, 1e-6);
  EXPECT_TRUE(std::isnan(m.at(layer::MEAN, 3, 3)));
  EXPECT_EQ(m.at(layer::COUNT, 3, 3), 0.0f);
}

TEST(ElevationGrid, CountsNonFiniteAndOutsidePoints)
{
  ElevationGrid grid(GridConfig{}, smallGeometry());
  const float nan = std::nanf("");
  const BinningStats s = grid.integrate({{nan, 1.2f, 0.f},
                                         {0.f, 1.2f, INFINITY},
                                         {-0.51f, 1.2f, 0.f},
                                         {0.5f, 1.2f, 0.f},  // x = origin + width*res: outside
                                         {0.f, 1.79f, 0.f}});
  EXPECT_EQ(s.non_finite, 2u);
  EXPECT_EQ(s.outside, 2u);
  EXPECT_EQ(s.accepted, 1u);
}

TEST(ElevationGrid, ReplaceModeForgetsThePreviousSweep)
{
  ElevationGrid grid(GridConfig{}, smallGeometry());
  grid.integrate({{0.05f, 1.05f, 0.3f}});
  grid.integrate({{0.25f, 1.05f, 0.1f}});
  const ElevationMap m = grid.toMap();
  EXPECT_TRUE(std::isnan(m.at(layer::MEAN, 5, 0)));
  EXPECT_FLOAT_EQ(m.at(layer::MEAN, 7, 0), 0.1f);
}

TEST(ElevationGrid, FusesSweepsByInverseVarianceAndGatesOutliers)
{
  GridConfig c;
  c.fuse_sweeps = true;
  c.point_noise_m = 0.02;
  c.min_variance_m2 = 1e-6;
  c.max_variance_m2 = 1.0;
  c.multi_height_noise_m2 = 1e-4;
  ElevationGrid grid(c, smallGeometry());
  grid.integrate({{0.05f, 1.05f, 0.10f}});                         // var 4e-4
  grid.integrate({{0.05f, 1.05f, 0.12f}, {0.05f, 1.05f, 0.12f}});  // var 2e-4
  ElevationMap m = grid.toMap();
  const double expected = (4e-4 * 0.12 + 2e-4 * 0.10) / (4e-4 + 2e-4);
  EXPECT_NEAR(m.at(layer::MEAN, 5, 0), expected, 1e-6);
  EXPECT_NEAR(m.at(layer::ESTIMATE_VARIANCE, 5, 0), 4e-4 * 2e-4 / 6e-4, 1e-9);
  EXPECT_EQ(m.at(layer::COUNT, 5, 0), 3.0f);
  // 0.5 m below is far beyond 2.5 sigma: not fused, the estimate's variance grows instead.
  const float var_before = m.at(layer::ESTIMATE_VARIANCE, 5, 0);
  const BinningStats s = grid.integrate({{0.05f, 1.05f, -0.40f}});
  EXPECT_EQ(s.cells_rejected, 1u);
  m = grid.toMap();
  EXPECT_NEAR(m.at(layer::MEAN, 5, 0), expected, 1e-6);
  EXPECT_NEAR(m.at(layer::ESTIMATE_VARIANCE, 5, 0), var_before + 1e-4, 1e-9);
  EXPECT_EQ(m.at(layer::COUNT, 5, 0), 3.0f);
  // 0.5 m above: something is there now; the new sweep replaces the estimate.
  const BinningStats above = grid.integrate({{0.05f, 1.05f, 0.60f}});
  EXPECT_EQ(above.cells_overridden, 1u);
  m = grid.toMap();
  EXPECT_FLOAT_EQ(m.at(layer::MEAN, 5, 0), 0.60f);
  EXPECT_EQ(m.at(layer::COUNT, 5, 0), 1.0f);
}

TEST(ElevationGrid, MoveKeepsCellsAtTheirWorldPosition)
{
  GridConfig c;
  c.resolution_m = 0.1;
  c.length_x_m = 1.0;
  c.length_y_m = 1.0;
  ElevationGrid grid(c, 0.0, 0.0);
  EXPECT_NEAR(grid.geometry().origin_x_m, -0.5, 1e-9);
  grid.integrate({{0.25f, 0.15f, 0.7f}, {-0.45f, -0.45f, 0.2f}});
  grid.moveTo(0.3, -0.2);  // 3 cells +x, 2 cells -y
  const GridGeometry g = grid.geometry();
  EXPECT_NEAR(g.origin_x_m, -0.2, 1e-9);
  EXPECT_NEAR(g.origin_y_m, -0.7, 1e-9);
  const ElevationMap m = grid.toMap();
  int cx, cy;
  g.worldToCell(0.25, 0.15, cx, cy);
  EXPECT_FLOAT_EQ(m.at(layer::MEAN, cx, cy), 0.7f);
  int finite = 0;
  for (float v : m.layer(layer::MEAN))
    finite += std::isfinite(v);
  EXPECT_EQ(finite, 1);  // the point at (-0.45, -0.45) left the map
  // New points land where the geometry says, also in wrapped storage.
  grid.integrate({{0.75f, -0.65f, 0.4f}});
  const ElevationMap m2 = grid.toMap();
  g.worldToCell(0.75, -0.65, cx, cy);
  EXPECT_EQ(cx, 9);
  EXPECT_EQ(cy, 0);
  EXPECT_FLOAT_EQ(m2.at(layer::MEAN, cx, cy), 0.4f);
  grid.moveTo(100.0, 0.0);  // jumps past the map: everything is cleared
  const ElevationMap m3 = grid.toMap();
  for (float v : m3.layer(layer::MEAN))
    EXPECT_TRUE(std::isnan(v));
}

TEST(ElevationGrid, ClassifiesOverhangsVerticalStructuresAndNoisyFloor)
{
  GridConfig c;
  c.gap_clearance_m = 0.435;
  ElevationGrid grid(c, smallGeometry());
  std::vector<Point3f> pts;
  // (0,0): floor under a bar whose underside is at 0.45 m.
  for (float z : {0.0f, 0.005f, 0.45f, 0.47f, 0.50f})
    pts.push_back({-0.45f, 1.05f, z});
  // (1,0): a wall face from 0 to 0.3 m, densely sampled.
  for (int k = 0; k <= 30; ++k)
    pts.push_back({-0.35f, 1.05f, 0.01f * k});
  // (2,0): a table 0.25 m above the floor: the gap is too low for the rover.
  for (float z : {0.0f, 0.01f, 0.25f, 0.29f})
    pts.push_back({-0.25f, 1.05f, z});
  // (3,0): noisy floor, spread above tau but small standard deviation.
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  for (int k = 0; k < 200; ++k)
    pts.push_back({-0.15f, 1.05f, noise(rng)});
  pts.push_back({-0.15f, 1.05f, 0.11f});
  grid.integrate(pts);
  const ElevationMap m = grid.toMap();
  EXPECT_EQ(m.at(layer::CLASS, 0, 0), static_cast<float>(CellClass::GAP));
  EXPECT_FLOAT_EQ(m.at(layer::GAP_FLOOR, 0, 0), 0.005f);
  EXPECT_FLOAT_EQ(m.at(layer::ELEVATION, 0, 0), 0.005f);
  EXPECT_EQ(m.at(layer::CLASS, 1, 0), static_cast<float>(CellClass::VERTICAL));
  EXPECT_FLOAT_EQ(m.at(layer::ELEVATION, 1, 0), 0.30f);
  EXPECT_EQ(m.at(layer::CLASS, 2, 0), static_cast<float>(CellClass::VERTICAL));
  EXPECT_EQ(m.at(layer::CLASS, 3, 0), static_cast<float>(CellClass::FROM_ABOVE));
}

TEST(ElevationGrid, RejectsBadConfiguration)
{
  GridConfig c;
  c.resolution_m = 0.0;
  EXPECT_THROW(ElevationGrid(c, 0.0, 0.0), ConfigError);
  c = GridConfig{};
  c.max_variance_m2 = c.min_variance_m2 / 2;
  EXPECT_THROW(ElevationGrid(c, 0.0, 0.0), ConfigError);
  c = GridConfig{};
  c.length_x_m = 1000.0;
  c.length_y_m = 1000.0;
  EXPECT_THROW(ElevationGrid(c, 0.0, 0.0), ConfigError);  // 1e10 cells
  c = GridConfig{};
  ElevationGrid grid(c, 0.0, 0.0);
  GridConfig other = c;
  other.resolution_m = 0.02;
  EXPECT_THROW(grid.updateThresholds(other), ConfigError);
}

TEST(ElevationMap, AddTakesOverCellsAndChecksTheirCount)
{
  ElevationMap m(smallGeometry(3, 2));
  std::vector<float> cells(6, 1.5f);
  const float* storage = cells.data();
  const auto& l = m.add("a", std::move(cells));
  EXPECT_EQ(l.data(), storage);  // taken over, not copied
  EXPECT_EQ(m.layer("a"), std::vector<float>(6, 1.5f));
  m.add("a", std::vector<float>(6, 2.0f));
  EXPECT_EQ(m.names().size(), 1u);
  EXPECT_EQ(m.at("a", 2, 1), 2.0f);
  EXPECT_THROW(m.add("b", std::vector<float>(5, 0.0f)), DataError);
}

TEST(ElevationGrid, ReplaceModeMapIsTheLastSweepAloneAfterMovesAndOverlaps)
{
  GridConfig c;
  c.resolution_m = 0.1;
  c.length_x_m = 3.0;
  c.length_y_m = 2.0;
  c.gap_clearance_m = 0.3;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  // Points around (cx, cy), some outside the map or not finite; stacks that make every class.
  auto sweep = [&](float cx, float cy) {
    std::vector<Point3f> pts;
    for (int i = 0; i < 400; ++i)
    {
      const float x = cx + 4.0f * (u(rng) - 0.5f), y = cy + 3.0f * (u(rng) - 0.5f);
      const float kind = u(rng);
      const float z = kind < 0.1f ? 0.5f + u(rng) : kind < 0.2f ? 0.3f * u(rng) : 0.01f * u(rng);
      pts.push_back({x, y, i % 97 == 0 ? NAN : z});
    }
    return pts;
  };
  ElevationGrid grid(c, 0.0, 0.0);
  for (int round = 0; round < 12; ++round)
  {
    if (round % 3 != 2)
      grid.moveTo(0.37 * round - 1.0, 0.21 * round - 0.8);
    const auto pts = sweep(0.4f * round - 1.0f, 0.2f * round - 0.8f);
    const BinningStats s = grid.integrate(pts);
    ElevationGrid fresh(c, grid.geometry());
    const BinningStats f = fresh.integrate(pts);
    EXPECT_EQ(s.accepted, f.accepted);
    EXPECT_EQ(s.cells_updated, f.cells_updated);
    const ElevationMap a = grid.toMap(), b = fresh.toMap();
    ASSERT_EQ(a.names(), b.names());
    for (const auto& name : a.names())
    {
      int differ = 0;
      for (std::size_t i = 0; i < a.layer(name).size(); ++i)
      {
        const float p = a.layer(name)[i], q = b.layer(name)[i];
        differ += !(p == q || (std::isnan(p) && std::isnan(q)));
      }
      EXPECT_EQ(differ, 0) << "round " << round << " layer " << name;
    }
  }
}

TEST(Mapper, HeapInUseStaysFlatOverManySweeps)
{
  // The soak's memory check without RSS: bytes malloc has handed out and not got back, over
  // sweeps of varying size while the map follows a moving rover, in both modes.
  const auto vehicle = common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  MapperConfig config = loadMapperConfigFile(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml", vehicle);
  config.grid.length_x_m = config.grid.length_y_m = 2.0;
  const auto chain = loadFilterChainFile(std::string(RTA_SOURCE_DIR) + "/config/elevation_filters.yaml");
  for (bool fuse : {false, true})
  {
    config.grid.fuse_sweeps = fuse;
    Mapper mapper(config, FilterChain(chain), 0.0, 0.0);
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    auto update = [&](int i) {
      const float cx = 0.05f * i, cy = 0.02f * (i % 7);
      mapper.moveTo(cx, cy);
      std::vector<Point3f> pts(i % 2 ? 3000 : 5000);
      for (auto& p : pts)
        p = {cx + u(rng), cy + u(rng), 0.02f * u(rng)};
      mapper.integrate(pts);
      const auto out = mapper.compute("odom");
      EXPECT_EQ(out.traversability.data.size(), out.map.geometry().cells());
    };
    for (int i = 0; i < 4; ++i)
      update(i);  // scratch grows to the largest sweep
    const auto before = mallinfo2();
    for (int i = 4; i < 40; ++i)
      update(i);
    const auto after = mallinfo2();
    EXPECT_LE(after.uordblks + after.hblkhd, before.uordblks + before.hblkhd + 64 * 1024) << "fuse " << fuse;
  }
}
