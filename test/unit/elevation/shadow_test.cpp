// classifyShadows on hand-made maps: a laser 0.35 m above flat ground, a low ridge across the
// whole map and the unknown run behind it.
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/shadow.h"
#include "rover_turn_assist/elevation/traversability.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
constexpr double LASER_Z = 0.35;

/// 2 m x 0.5 m at 1 cm from x = 0, ground 0 known; ridge of the given height on x in
/// [ridge_x0, ridge_x1); unknown on x in [hole_x0, hole_x1).
ElevationMap ridgeMap(double ridge_x0, double ridge_x1, double ridge_h, double hole_x0, double hole_x1)
{
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = 200;
  g.height = 50;
  g.origin_x_m = 0.0;
  g.origin_y_m = -0.25;
  ElevationMap m(g);
  auto& f = m.add(layer::FILTERED, 0.0f);
  auto& k = m.add(layer::KNOWLEDGE, static_cast<float>(Knowledge::MEASURED));
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx);
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      if (x >= ridge_x0 && x < ridge_x1)
        f[i] = static_cast<float>(ridge_h);
      if (x >= hole_x0 && x < hole_x1)
      {
        f[i] = ElevationMap::NaN;
        k[i] = static_cast<float>(Knowledge::NEVER_SEEN);
      }
    }
  return m;
}

ShadowConfig config()
{
  ShadowConfig c;
  c.max_rise_m = 0.05;
  c.crossable_gap_m = 0.14;
  return c;
}

float knowledgeAt(const ElevationMap& m, double x)
{
  int cx, cy;
  m.geometry().worldToCell(x, 0.0, cx, cy);
  return m.at(layer::KNOWLEDGE, cx, cy);
}
}  // namespace

TEST(Shadows, ShortShadowBehindALowRidgeIsBoundedByTheRayOverIt)
{
  // Ridge 4 cm high at 0.85 m; shadow to 0.85 * 0.35 / 0.31 = 0.96 m.
  ElevationMap m = ridgeMap(0.85, 0.87, 0.04, 0.87, 0.96);
  const ShadowStats stats = classifyShadows(m, {0.0, 0.0, LASER_Z}, config());
  EXPECT_GT(stats.bounded, 0u);
  const GridGeometry& g = m.geometry();
  for (double x = 0.875; x < 0.96; x += 0.01)
  {
    int cx, cy;
    g.worldToCell(x, 0.0, cx, cy);
    ASSERT_EQ(m.at(layer::KNOWLEDGE, cx, cy), static_cast<float>(Knowledge::BOUNDED)) << x;
    // Below the line from the laser to the first ground cell beyond (0.965 m), within a cell.
    const double d = g.cellCenterX(cx);
    const double line = LASER_Z * (1.0 - d / 0.965);
    EXPECT_NEAR(m.at(layer::SHADOW_BOUND, cx, cy), line, LASER_Z * 0.01 / 0.96 + 1e-3) << x;
    EXPECT_GE(m.at(layer::SHADOW_BOUND, cx, cy), 0.0f);
  }
  // The cost the planner sees.
  TraversabilityConfig t;
  m.add(layer::CLASS, static_cast<float>(CellClass::FROM_ABOVE));
  const common::OccupancyGrid grid = computeTraversability(m, t);
  int cx, cy;
  g.worldToCell(0.9, 0.0, cx, cy);
  EXPECT_EQ(grid.at(cx, cy), t.bounded_cost);
}

TEST(Shadows, LongShadowOrTallOccluderStaysUnknown)
{
  // A 4.5 cm ridge at 1.2 m: its shadow (to 1.21 * 0.35 / 0.305 = 1.39 m) is longer than the gap.
  ElevationMap longer = ridgeMap(1.20, 1.22, 0.045, 1.22, 1.40);
  classifyShadows(longer, {0.0, 0.0, LASER_Z}, config());
  EXPECT_EQ(knowledgeAt(longer, 1.25), static_cast<float>(Knowledge::SHADOWED));
  EXPECT_EQ(knowledgeAt(longer, 1.35), static_cast<float>(Knowledge::SHADOWED));
  // The short shadow of the first test, but the next scan line lands far beyond its end.
  ElevationMap far_line = ridgeMap(0.85, 0.87, 0.04, 0.87, 1.13);
  classifyShadows(far_line, {0.0, 0.0, LASER_Z}, config());
  EXPECT_EQ(knowledgeAt(far_line, 0.9), static_cast<float>(Knowledge::SHADOWED));
  // A 12 cm ridge: a short run, but the bound rises above the step.
  ElevationMap tall = ridgeMap(0.85, 0.87, 0.12, 0.87, 0.95);
  classifyShadows(tall, {0.0, 0.0, LASER_Z}, config());
  EXPECT_EQ(knowledgeAt(tall, 0.9), static_cast<float>(Knowledge::SHADOWED));
}

TEST(Shadows, GapsWithoutOccluderOrFarEdgeAreNotShadows)
{
  // Flat ground with a gap between scan lines: no occluder, the label stays.
  ElevationMap flat = ridgeMap(0.0, 0.0, 0.0, 0.90, 0.96);
  const ShadowStats s = classifyShadows(flat, {0.0, 0.0, LASER_Z}, config());
  EXPECT_EQ(s.bounded + s.shadowed, 0u);
  EXPECT_EQ(knowledgeAt(flat, 0.93), static_cast<float>(Knowledge::NEVER_SEEN));
  // Unknown up to the map's edge behind the ridge: no far edge, nothing bounded.
  ElevationMap open = ridgeMap(0.85, 0.87, 0.04, 0.87, 2.0);
  EXPECT_EQ(classifyShadows(open, {0.0, 0.0, LASER_Z}, config()).bounded, 0u);
  // Switched off: labels untouched.
  ElevationMap off = ridgeMap(0.85, 0.87, 0.04, 0.87, 0.96);
  ShadowConfig c = config();
  c.enabled = false;
  classifyShadows(off, {0.0, 0.0, LASER_Z}, c);
  EXPECT_EQ(knowledgeAt(off, 0.9), static_cast<float>(Knowledge::NEVER_SEEN));
}

TEST(Shadows, RejectsBadConfigAndMissingLayers)
{
  ElevationMap m = ridgeMap(0.85, 0.87, 0.04, 0.87, 0.96);
  ShadowConfig c = config();
  c.crossable_gap_m = -1.0;
  EXPECT_THROW(classifyShadows(m, {0.0, 0.0, LASER_Z}, c), ConfigError);
  ElevationMap bare(m.geometry());
  bare.add(layer::FILTERED, 0.0f);
  EXPECT_THROW(classifyShadows(bare, {0.0, 0.0, LASER_Z}, config()), DataError);
}
