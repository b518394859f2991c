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
}  // namespace

TEST(FillScanGaps, InterpolatesBetweenScanLinesWithinTheGap)
{
  // Scan lines every 10 cells along x on a ramp rising 1 mm per cell; nothing beyond the last.
  const GridGeometry g = grid(40, 5);
  std::vector<float> in(g.cells(), NAN), out;
  for (int y = 0; y < g.height; ++y)
    for (int x : {5, 15, 25})
      in[at(g, x, y)] = 0.001f * x;
  fillScanGaps(g, in, 0.15, 0.05, out);
  for (int y = 0; y < g.height; ++y)
  {
    for (int x = 5; x <= 25; ++x)
      EXPECT_NEAR(out[at(g, x, y)], 0.001 * x, 1e-6) << x << "," << y;
    for (int x : {0, 4, 26, 39})
      EXPECT_TRUE(std::isnan(out[at(g, x, y)])) << "outside the seen area: " << x;
  }
}

TEST(FillScanGaps, LeavesWideGapsAndShadowsUnknown)
{
  const GridGeometry g = grid(60, 1);
  std::vector<float> in(g.cells(), NAN), out;
  in[at(g, 0, 0)] = 0.0f;
  in[at(g, 20, 0)] = 0.0f;   // 0.20 m gap: wider than max_gap_m
  in[at(g, 30, 0)] = 0.20f;  // a box top 0.2 m above the floor 10 cells later: its shadow
  in[at(g, 40, 0)] = 0.21f;
  fillScanGaps(g, in, 0.15, 0.05, out);
  EXPECT_TRUE(std::isnan(out[at(g, 10, 0)]));
  EXPECT_TRUE(std::isnan(out[at(g, 25, 0)]));
  EXPECT_NEAR(out[at(g, 35, 0)], 0.205, 1e-6);
}

TEST(FillScanGaps, TakesTheShortestBracketAndOnlyBridgesInputCells)
{
  const GridGeometry g = grid(21, 21);
  std::vector<float> in(g.cells(), NAN), out;
  in[at(g, 0, 10)] = 0.0f;  // x bracket of (10, 10): 20 cells
  in[at(g, 20, 10)] = 0.0f;
  in[at(g, 10, 8)] = 0.03f;  // y bracket: 4 cells, wins
  in[at(g, 10, 12)] = 0.01f;
  fillScanGaps(g, in, 0.25, 0.05, out);
  EXPECT_NEAR(out[at(g, 10, 10)], 0.02, 1e-6);
  EXPECT_NEAR(out[at(g, 10, 11)], 0.015, 1e-6);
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
  fillScanGaps(g, in, 0.15, 0.05, out);
  EXPECT_NEAR(out[at(g, 6, 6)], 0.005, 1e-6);
  EXPECT_NEAR(out[at(g, 3, 9)], 0.0, 1e-6);  // the anti-diagonal
  fillScanGaps(g, in, 0.14, 0.05, out);      // 0.141 m no longer fits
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
  EXPECT_THROW(fillScanGaps(grid(3, 3), std::vector<float>(4, 0.0f), 0.1, 0.05, out), DataError);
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
