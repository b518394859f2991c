#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/gap_fill.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
GridGeometry grid(int w, int h)
{
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = w;
  g.height = h;
  return g;
}

std::size_t at(const GridGeometry& g, int x, int y) { return static_cast<std::size_t>(y) * g.width + x; }

GapFillLimits limits(double max_gap_m, double max_difference_m = 0.05)
{
  GapFillLimits l;
  l.max_gap_m = max_gap_m;
  l.max_difference_m = max_difference_m;
  return l;
}

/// fillScanGaps without a shadow mask.
void fill(const GridGeometry& g, const std::vector<float>& in, const GapFillLimits& l, std::vector<float>& out)
{
  fillScanGaps(g, in, l, {}, out);
}
}  // namespace

TEST(FillScanGaps, InterpolatesBetweenScanLinesWithinTheGap)
{
  // Scan lines every 10 cells along x on a ramp rising 1 mm per cell; nothing beyond the last.
  const GridGeometry g = grid(40, 5);
  std::vector<float> in(g.cells(), NAN), out;
  for (int y = 0; y < g.height; ++y)
    for (int x : {5, 15, 25})
      in[at(g, x, y)] = 0.001f * x;
  fill(g, in, limits(0.15), out);
  for (int y = 0; y < g.height; ++y)
  {
    for (int x = 5; x <= 25; ++x)
      EXPECT_NEAR(out[at(g, x, y)], 0.001 * x, 1e-6) << x << "," << y;
    for (int x : {0, 4, 26, 39})
      EXPECT_TRUE(std::isnan(out[at(g, x, y)])) << "outside the seen area: " << x;
  }
}

TEST(FillScanGaps, LeavesWideGapsAndStepsUnknown)
{
  const GridGeometry g = grid(60, 1);
  std::vector<float> in(g.cells(), NAN), out;
  in[at(g, 0, 0)] = 0.0f;
  in[at(g, 20, 0)] = 0.0f;   // 0.20 m gap: wider than max_gap_m
  in[at(g, 30, 0)] = 0.20f;  // a box top 0.2 m above the floor 10 cells later: the step up its face
  in[at(g, 40, 0)] = 0.21f;
  fill(g, in, limits(0.15), out);
  EXPECT_TRUE(std::isnan(out[at(g, 10, 0)]));
  EXPECT_TRUE(std::isnan(out[at(g, 25, 0)]));
  EXPECT_NEAR(out[at(g, 35, 0)], 0.205, 1e-6);
}

// A short gap whose ends differ by less than max_height_difference_m but more than its slope
// allows is a ramp down a face, not ground between lines.
TEST(FillScanGaps, LeavesGapsSteeperThanTheSlopeBoundUnknown)
{
  const GridGeometry g = grid(30, 1);
  std::vector<float> in(g.cells(), NAN), out;
  in[at(g, 0, 0)] = 0.0f;
  in[at(g, 4, 0)] = 0.045f;  // 4.5 cm over 4 cm: 48 deg
  in[at(g, 24, 0)] = 0.04f;  // 0.5 cm over 20 cm: 1.4 deg
  GapFillLimits l = limits(0.25);
  fill(g, in, l, out);
  EXPECT_TRUE(std::isnan(out[at(g, 2, 0)]));
  EXPECT_NEAR(out[at(g, 14, 0)], 0.0425, 1e-6);
  l.max_slope_rad = 1.0;  // tan 1.0 x 4 cm = 6.2 cm
  fill(g, in, l, out);
  EXPECT_NEAR(out[at(g, 2, 0)], 0.0225, 1e-6);
}

// Two scan lines 10 cm apart across the top of a box 10 cm high agree, but where the floor seen
// beyond the top's edge (x < 20, 3 cm past the second line) lies within edge_window_m of the gap
// the top between the lines stays unknown. Where no edge is seen (x = 35), the gap is filled.
TEST(FillScanGaps, LeavesGapsBesideAnEdgeUnknownEvenWhereTheirEndsAgree)
{
  const GridGeometry g = grid(40, 30);
  std::vector<float> in(g.cells(), NAN), out;
  for (int x = 0; x < g.width; ++x)
    for (int y : {5, 15})
      in[at(g, x, y)] = 0.10f;
  for (int x = 0; x < 20; ++x)
    for (int y : {18, 20})
      in[at(g, x, y)] = 0.0f;
  fill(g, in, limits(0.15), out);
  for (int y = 6; y < 15; ++y)
  {
    for (int x : {0, 5, 10})
      EXPECT_TRUE(std::isnan(out[at(g, x, y)])) << "beside the edge: " << x << ", " << y;
    EXPECT_NEAR(out[at(g, 35, y)], 0.10, 1e-6) << "no edge in sight: " << y;
  }
  GapFillLimits narrow = limits(0.15);
  narrow.edge_window_m = 0.02;  // the floor 3 cm away is outside the window
  fill(g, in, narrow, out);
  EXPECT_NEAR(out[at(g, 10, 10)], 0.10, 1e-6);
}

// A laser 0.35 m up at x = 0 sees a 3 cm stone at x = 1.00..1.03 (no step, no edge beyond
// max_height_difference_m) and its 10 cm shadow behind it, flat floor known all around. With the
// laser's pose in the map and min_occluder_m 1 cm every gap through the shadow stays unknown, also
// those across it whose ends on the floor beside it agree; the floor between lines in front of the
// stone is filled.
TEST(FillScanGaps, LeavesTheLasersShadowsUnknown)
{
  GridGeometry g = grid(150, 40);
  g.origin_y_m = -0.2;
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION, 0.0f);
  auto& count = m.add(layer::COUNT, 1.0f);
  auto& high = m.add(layer::MAX, 0.0f);
  auto inBox = [&](int cx, int cy, double x0, double x1, double y0, double y1) {
    const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
    return x >= x0 && x < x1 && y >= y0 && y < y1;
  };
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const std::size_t i = at(g, cx, cy);
      if (inBox(cx, cy, 1.0, 1.03, -0.02, 0.02))
        e[i] = high[i] = 0.03f;
      // Unknown: the shadow (0.03 x 1.03 / 0.32 = 9.7 cm) and a margin of floor beside it, and two
      // cells between scan lines in front of the stone.
      if (inBox(cx, cy, 1.03, 1.14, -0.04, 0.04) || inBox(cx, cy, 0.6, 0.62, -0.2, 0.2))
      {
        e[i] = high[i] = ElevationMap::NaN;
        count[i] = 0.0f;
      }
    }
  ParamMap strict("gaps");
  strict.set("min_occluder_m", 0.01);
  const std::vector<FilterSpec> specs{{"gaps", "fill_gaps", strict}};
  auto filled = [&](const ElevationMap& map, double x, double y) {
    int cx, cy;
    g.worldToCell(x, y, cx, cy);
    return std::isfinite(map.at(layer::FILTERED, cx, cy));
  };
  ElevationMap without = m;
  FilterChain(specs).apply(without);
  m.laser = Eigen::Vector3d(0.0, 0.0, 0.35);
  FilterChain(specs).apply(m);
  for (double x : {1.035, 1.08, 1.125})
    for (double y : {-0.015, 0.0, 0.015})
    {
      EXPECT_TRUE(filled(without, x, y)) << x << ", " << y << ": bridged without the laser";
      EXPECT_FALSE(filled(m, x, y)) << x << ", " << y << ": in the shadow";
    }
  for (double y : {-0.15, 0.0, 0.15})
    EXPECT_TRUE(filled(m, 0.605, y)) << y << ": between lines in front of the stone";
  // A shadow is one where the horizon passes more than min_occluder_m above the floor beyond: by
  // default 5 cm, which the stone's (3 cm) does not.
  ElevationMap tolerant = m;
  FilterChain({{"gaps", "fill_gaps", ParamMap("gaps")}}).apply(tolerant);
  EXPECT_TRUE(filled(tolerant, 1.08, 0.0));
  // Two passes share one mask, which each application of the chain computes afresh (a stale one,
  // here all clear, is not used).
  ElevationMap twice = m;
  twice.fill_shadow_masks.at(0.01).assign(g.cells(), 0);
  FilterChain({{"a", "fill_gaps", strict}, {"b", "fill_gaps", strict}}).apply(twice);
  ASSERT_EQ(twice.fill_shadow_masks.size(), 1u);
  EXPECT_FALSE(filled(twice, 1.08, 0.0));
  EXPECT_TRUE(filled(twice, 0.605, 0.0));
}

TEST(FillScanGaps, TakesTheShortestBracketAndOnlyBridgesInputCells)
{
  const GridGeometry g = grid(21, 21);
  std::vector<float> in(g.cells(), NAN), out;
  in[at(g, 0, 10)] = 0.0f;  // x bracket of (10, 10): 20 cells
  in[at(g, 20, 10)] = 0.0f;
  in[at(g, 10, 8)] = 0.015f;  // y bracket: 4 cells, wins
  in[at(g, 10, 12)] = 0.005f;
  fill(g, in, limits(0.25), out);
  EXPECT_NEAR(out[at(g, 10, 10)], 0.01, 1e-6);
  EXPECT_NEAR(out[at(g, 10, 11)], 0.0075, 1e-6);
  EXPECT_NEAR(out[at(g, 5, 10)], 0.0, 1e-6);
  // (5, 9) is bracketed by filled cells only (the x line at y = 10 and the y line at x = 10).
  EXPECT_TRUE(std::isnan(out[at(g, 5, 9)]));
}

TEST(FillScanGaps, UsesDiagonalsWithTheirLength)
{
  const GridGeometry g = grid(12, 12);
  std::vector<float> in(g.cells(), NAN), out;
  in[at(g, 1, 1)] = 0.0f;
  in[at(g, 11, 11)] = 0.01f;  // 10 diagonal steps = 0.141 m
  in[at(g, 11, 1)] = 0.0f;
  in[at(g, 1, 11)] = 0.0f;
  fill(g, in, limits(0.15), out);
  EXPECT_NEAR(out[at(g, 6, 6)], 0.005, 1e-6);
  EXPECT_NEAR(out[at(g, 3, 9)], 0.0, 1e-6);  // the anti-diagonal
  fill(g, in, limits(0.14), out);            // 0.141 m no longer fits
  EXPECT_TRUE(std::isnan(out[at(g, 6, 6)]));
}

TEST(FillScanGaps, IsAChainFilterWithValidatedParameters)
{
  ElevationMap m(grid(30, 1));
  auto& e = m.add(layer::ELEVATION, NAN);
  e[0] = 0.0f;
  e[10] = 0.01f;
  FilterChain chain({{"gaps", "fill_gaps", [] {
                        ParamMap p("gaps");
                        p.set("max_gap_m", 0.12);
                        return p;
                      }()}});
  chain.apply(m);
  EXPECT_NEAR(m.at(layer::FILTERED, 5, 0), 0.005f, 1e-6);
  ParamMap bad("gaps");
  bad.set("max_gap", 0.12);
  EXPECT_THROW(FilterChain({{"gaps", "fill_gaps", bad}}), ConfigError);
  ParamMap negative("gaps");
  negative.set("max_gap_m", -1.0);
  EXPECT_THROW(FilterChain({{"gaps", "fill_gaps", negative}}), ConfigError);
  std::vector<float> out;
  EXPECT_THROW(fill(grid(3, 3), std::vector<float>(4, 0.0f), limits(0.1), out), DataError);
  EXPECT_THROW(fillScanGaps(grid(3, 3), std::vector<float>(9, 0.0f), limits(0.1), std::vector<std::uint8_t>(4), out),
               DataError);
  for (const char* key : {"max_slope_rad", "edge_window_m", "min_occluder_m"})
  {
    ParamMap p("gaps");
    p.set(key, -0.1);
    EXPECT_THROW(FilterChain({{"gaps", "fill_gaps", p}}), ConfigError) << key;
  }
}

// One row: lines at x = 5 (0.00 m), 15 (0.00 m, filled between), 60 (0.00 m, 45 cells: too far
// to fill but within 1 m: between lines), 90 (0.20 m: a step, so nothing between is "between
// lines"); beyond 90 nothing was seen.
TEST(KnowledgeLayer, MeasuredInterpolatedBetweenLinesAndNeverSeen)
{
  const GridGeometry g = grid(120, 1);
  std::vector<float> count(g.cells(), 0.0f), filtered(g.cells(), NAN);
  for (int x : {5, 15, 60})
  {
    count[at(g, x, 0)] = 2.0f;
    filtered[at(g, x, 0)] = 0.0f;
  }
  count[at(g, 90, 0)] = 1.0f;
  filtered[at(g, 90, 0)] = 0.2f;
  for (int x = 6; x < 15; ++x)
    filtered[at(g, x, 0)] = 0.0f;  // what fill_gaps made of the 10-cell gap
  const std::vector<float> k = knowledgeLayer(g, count, filtered, 1.0, 0.05);
  auto is = [&](int x, Knowledge want) { return k[at(g, x, 0)] == static_cast<float>(want); };
  for (int x : {5, 15, 60, 90})
    EXPECT_TRUE(is(x, Knowledge::MEASURED)) << x;
  for (int x = 6; x < 15; ++x)
    EXPECT_TRUE(is(x, Knowledge::INTERPOLATED)) << x;
  for (int x = 16; x < 60; ++x)
    EXPECT_TRUE(is(x, Knowledge::BETWEEN_LINES)) << x;
  for (int x = 61; x < 90; ++x)
    EXPECT_TRUE(is(x, Knowledge::NEVER_SEEN)) << x << ": across a 20 cm step";
  for (int x : {0, 4, 91, 119})
    EXPECT_TRUE(is(x, Knowledge::NEVER_SEEN)) << x;
  EXPECT_THROW(knowledgeLayer(g, std::vector<float>(3), filtered, 1.0, 0.05), DataError);
}
