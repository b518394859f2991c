// Completeness property: on >= 1000 seeded random maps and on the benchmark maps, the planner finds a
// path exactly when a 4-connected flood fill of the grown grid connects start and goal, and no leg
// of any path touches a blocked cell.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <set>

#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"
#include "test_helpers.h"

using namespace rover_turn_assist::planning;
using rover_turn_assist::common::OccupancyGrid;

namespace
{
OccupancyGrid randomMap(std::mt19937& rng)
{
  std::uniform_int_distribution<int> size(1, 48);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  OccupancyGrid g;
  g.width = size(rng);
  g.height = size(rng);
  g.resolution_m = 0.02 + 0.2 * unit(rng);
  g.origin_x_m = -5.0 + 10.0 * unit(rng);
  g.origin_y_m = -5.0 + 10.0 * unit(rng);
  g.data.assign(static_cast<std::size_t>(g.width) * g.height, OccupancyGrid::FREE);
  const double density = 0.45 * unit(rng);
  const double unknown_share = unit(rng) < 0.3 ? 0.1 : 0.0;
  const bool blobs = unit(rng) < 0.5;
  std::uniform_int_distribution<int> value(1, 100);
  for (auto& v : g.data)
  {
    const double u = unit(rng);
    if (u < density * (blobs ? 0.15 : 1.0))
      v = OccupancyGrid::LETHAL;
    else if (u < density + unknown_share && u >= density)
      v = OccupancyGrid::UNKNOWN;
    else if (unit(rng) < 0.1)
      v = static_cast<std::int8_t>(value(rng));  // intermediate costs around the lethal threshold
  }
  if (blobs)
  {
    // Grow the seeds into rectangles so that maps also have walls and corridors.
    const auto seeds = g.data;
    std::uniform_int_distribution<int> extent(0, 4);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (seeds[static_cast<std::size_t>(y) * g.width + x] == OccupancyGrid::LETHAL)
        {
          const int w = extent(rng), h = extent(rng);
          for (int yy = y; yy <= std::min(g.height - 1, y + h); ++yy)
            for (int xx = x; xx <= std::min(g.width - 1, x + w); ++xx)
              g.at(xx, yy) = OccupancyGrid::LETHAL;
        }
  }
  return g;
}

struct Tally
{
  int queries = 0, found = 0, disagreements = 0, colliding_legs = 0, bad_ends = 0, too_short = 0, bad_tiling = 0,
      bad_growth = 0;
};

// Cells must tile the free space of the grown grid exactly, each cell a fully free rectangle.
bool tilingOk(const CellDecompositionPlanner& planner)
{
  const auto& cs = planner.configurationSpace();
  std::vector<int> owner(cs.data.size(), -1);
  for (std::size_t c = 0; c < planner.cells().size(); ++c)
  {
    const auto& cell = planner.cells()[c];
    for (int y = cell.min_cy; y <= cell.max_cy; ++y)
      for (int x = cell.min_cx; x <= cell.max_cx; ++x)
      {
        if (!cs.inside(x, y) || cs.at(x, y) != OccupancyGrid::FREE ||
            owner[static_cast<std::size_t>(y) * cs.width + x] >= 0)
          return false;
        owner[static_cast<std::size_t>(y) * cs.width + x] = static_cast<int>(c);
        if (planner.cellAt({cs.cellCenterX(x), cs.cellCenterY(y)}) != static_cast<int>(c))
          return false;
      }
  }
  for (std::size_t i = 0; i < owner.size(); ++i)
    if ((owner[i] >= 0) != (cs.data[i] == OccupancyGrid::FREE))
      return false;
  return true;
}

void checkQuery(const CellDecompositionPlanner& planner, const std::vector<int>& label, const Point2& s,
                const Point2& g, int alternatives, Tally& t)
{
  const auto& cs = planner.configurationSpace();
  const int ls = rta_test::labelAt(cs, label, s), lg = rta_test::labelAt(cs, label, g);
  if (ls < 0 || lg < 0)
    return;
  ++t.queries;
  const PlanResult r = planner.plan(s, g, alternatives);
  const bool connected = ls == lg;
  if ((r.error == PlanError::Ok) != connected || (!connected && r.error != PlanError::NoPath))
  {
    ++t.disagreements;
    return;
  }
  if (r.error != PlanError::Ok)
    return;
  ++t.found;
  std::set<std::vector<int>> sequences;
  for (const auto& p : r.paths)
  {
    t.colliding_legs += rta_test::collidingLegs(cs, p);
    if (p.waypoints.size() < 2 || p.waypoints.front().x_m != s.x_m || p.waypoints.front().y_m != s.y_m ||
        p.waypoints.back().x_m != g.x_m || p.waypoints.back().y_m != g.y_m || !sequences.insert(p.cells).second)
      ++t.bad_ends;
    if (p.length_m + 1e-9 < std::hypot(g.x_m - s.x_m, g.y_m - s.y_m))
      ++t.too_short;
  }
  for (std::size_t i = 1; i < r.paths.size(); ++i)
    if (r.paths[i].length_m + 1e-9 < r.paths[i - 1].length_m)
      ++t.too_short;
}

void expectClean(const Tally& t)
{
  EXPECT_EQ(t.disagreements, 0);
  EXPECT_EQ(t.colliding_legs, 0);
  EXPECT_EQ(t.bad_ends, 0);
  EXPECT_EQ(t.too_short, 0);
  EXPECT_EQ(t.bad_tiling, 0);
  EXPECT_EQ(t.bad_growth, 0);
}
}  // namespace

TEST(Completeness, AgreesWithFloodFillOnThousandRandomMaps)
{
  std::mt19937 rng(20260612);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Tally t;
  int maps_with_paths = 0, maps_with_no_path = 0;
  for (int m = 0; m < 1200; ++m)
  {
    const OccupancyGrid grid = randomMap(rng);
    PlannerConfig config;
    config.robot_radius_m = unit(rng) < 0.3 ? 0.0 : 2.5 * grid.resolution_m * unit(rng);
    config.unknown_is_obstacle = unit(rng) < 0.5;
    config.lethal_threshold = 1 + static_cast<int>(99.0 * unit(rng));
    CellDecompositionPlanner planner(config);
    planner.setMap(grid);
    const auto& cs = planner.configurationSpace();
    const auto expected = rta_test::bruteForceGrown(grid, config);
    for (std::size_t i = 0; i < expected.size(); ++i)
      t.bad_growth += (cs.data[i] == OccupancyGrid::LETHAL) != (expected[i] != 0);
    t.bad_tiling += !tilingOk(planner);
    const auto label = rta_test::floodFill(cs);
    std::vector<int> free_cells;
    for (std::size_t i = 0; i < label.size(); ++i)
      if (label[i] >= 0)
        free_cells.push_back(static_cast<int>(i));
    if (free_cells.empty())
      continue;
    std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
    const auto randomPoint = [&](bool centre) {
      const int i = free_cells[pick(rng)];
      const int x = i % cs.width, y = i / cs.width;
      const double fx = centre ? 0.5 : unit(rng), fy = centre ? 0.5 : unit(rng);
      return Point2{cs.origin_x_m + (x + fx) * cs.resolution_m, cs.origin_y_m + (y + fy) * cs.resolution_m};
    };
    bool any_found = false, any_none = false;
    for (int q = 0; q < 6; ++q)
    {
      const int before = t.found, before_q = t.queries;
      checkQuery(planner, label, randomPoint(q % 2 == 0), randomPoint(q % 3 == 0), q == 0 ? 3 : 0, t);
      any_found = any_found || t.found > before;
      any_none = any_none || (t.queries > before_q && t.found == before);
    }
    maps_with_paths += any_found;
    maps_with_no_path += any_none;
  }
  expectClean(t);
  // The maps must exercise both outcomes, or the property says little.
  EXPECT_GT(maps_with_paths, 500);
  EXPECT_GT(maps_with_no_path, 50);
  EXPECT_GT(t.queries, 5000);
}

namespace
{
void runBenchMap(const OccupancyGrid& grid, double radius_m, const std::vector<MovingAiScenario>& scenarios, Tally& t)
{
  PlannerConfig config;
  config.robot_radius_m = radius_m;
  CellDecompositionPlanner planner(config);
  planner.setMap(grid);
  t.bad_tiling += !tilingOk(planner);
  const auto& cs = planner.configurationSpace();
  const auto label = rta_test::floodFill(cs);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> col(0, grid.width - 1), row(0, grid.height - 1);
  for (std::size_t i = 0; i < scenarios.size(); i += 7)
    checkQuery(planner, label, movingAiCellCentre(grid, scenarios[i].start_col, scenarios[i].start_row),
               movingAiCellCentre(grid, scenarios[i].goal_col, scenarios[i].goal_row), i % 70 == 0 ? 2 : 0, t);
  for (int i = 0; i < 200; ++i)
    checkQuery(planner, label, movingAiCellCentre(grid, col(rng), row(rng)),
               movingAiCellCentre(grid, col(rng), row(rng)), 0, t);
}
}  // namespace

TEST(Completeness, AgreesWithFloodFillOnMovingAiBenchMaps)
{
  for (const std::string name : {"Berlin_0_256", "Boston_2_512"})
  {
    const std::string base = std::string(RTA_BENCH_MAPS_DIR) + "/" + name + ".map";
    const OccupancyGrid grid = loadMovingAiMap(base, 0.1);
    const auto scenarios = loadMovingAiScenarios(base + ".scen");
    ASSERT_GT(scenarios.size(), 100u) << name;
    for (const double radius : {0.0, 0.25})
    {
      Tally t;
      runBenchMap(grid, radius, scenarios, t);
      SCOPED_TRACE(name + " radius " + std::to_string(radius));
      expectClean(t);
      EXPECT_GT(t.found, 50);
    }
  }
}

TEST(Completeness, AgreesWithFloodFillOnIntelLab)
{
  std::ifstream in(std::string(RTA_BENCH_MAPS_DIR) + "/intel-lab.png", std::ios::binary);
  ASSERT_TRUE(in.good());
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  MapServerInfo info;
  info.resolution_m = 0.05;
  const OccupancyGrid grid = decodeMapServerImage(info, bytes, "intel-lab.png");
  for (const double radius : {0.0, 0.1})
  {
    Tally t;
    runBenchMap(grid, radius, {}, t);
    SCOPED_TRACE("intel-lab radius " + std::to_string(radius));
    expectClean(t);
    EXPECT_GT(t.found, 5);
  }
}
