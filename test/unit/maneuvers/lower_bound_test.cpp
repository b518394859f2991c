#include "rover_turn_assist/maneuvers/lower_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "path_invariants.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
BlockedMask emptyMask(int w, int h)
{
  return {w, h, 1.0, 0.0, 0.0, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h, 0)};
}

void block(BlockedMask& m, int cx, int cy) { m.blocked[static_cast<std::size_t>(cy) * m.width + cx] = 1; }

// Independent of the implementation: the closed segment meets the open rectangle iff their
// projections overlap with positive length on x, y and the segment's normal.
bool segmentMeetsOpenRect(double px, double py, double qx, double qy, double x0, double y0, double x1, double y1)
{
  if (std::max(px, qx) <= x0 || std::min(px, qx) >= x1 || std::max(py, qy) <= y0 || std::min(py, qy) >= y1)
    return false;
  const double nx = -(qy - py), ny = qx - px;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (auto [cx, cy] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x0, y1}, std::pair{x1, y1}})
  {
    const double s = nx * (cx - px) + ny * (cy - py);
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  return lo < 0.0 && hi > 0.0;
}

// The interior of the blocked region: every open cell and every open edge two blocked cells share,
// with the ring of cells around the mask blocked.
bool segmentFreeBrute(const BlockedMask& m, double px, double py, double qx, double qy)
{
  for (int j = -1; j <= m.height; ++j)
    for (int i = -1; i <= m.width; ++i)
    {
      if (!m.blockedCell(i, j))
        continue;
      if (segmentMeetsOpenRect(px, py, qx, qy, i, j, i + 1, j + 1))
        return false;
      if (m.blockedCell(i + 1, j) && segmentMeetsOpenRect(px, py, qx, qy, i, j, i + 2, j + 1))
        return false;
      if (m.blockedCell(i, j + 1) && segmentMeetsOpenRect(px, py, qx, qy, i, j, i + 1, j + 2))
        return false;
    }
  return true;
}

// Dijkstra over the complete visibility graph of every grid point of the mask (not only convex
// corners, no tangent pruning).
double bruteForceShortest(const BlockedMask& m, double sx, double sy, double gx, double gy)
{
  std::vector<std::pair<double, double>> p{{sx, sy}, {gx, gy}};
  for (int j = 0; j <= m.height; ++j)
    for (int i = 0; i <= m.width; ++i)
      p.push_back({double(i), double(j)});
  const std::size_t n = p.size();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  d[0] = 0;
  for (;;)
  {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && std::isfinite(d[i]) && (u == n || d[i] < d[u]))
        u = i;
    if (u == n || u == 1)
      break;
    done[u] = true;
    for (std::size_t w = 0; w < n; ++w)
    {
      const double c = d[u] + std::hypot(p[w].first - p[u].first, p[w].second - p[u].second);
      if (!done[w] && c < d[w] && segmentFreeBrute(m, p[u].first, p[u].second, p[w].first, p[w].second))
        d[w] = c;
    }
  }
  return d[1];
}

TEST(ShortestFreeSpacePath, OpenMaskIsTheStraightLine)
{
  const auto p = shortestFreeSpacePath(emptyMask(10, 8), 0.5, 0.5, 9.5, 7.5);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, std::hypot(9.0, 7.0), 1e-12);
  EXPECT_EQ(p.points.size(), 2u);
}

TEST(ShortestFreeSpacePath, WrapsAroundTheEndOfAWall)
{
  BlockedMask m = emptyMask(10, 10);
  for (int cy = 0; cy < 8; ++cy)
    block(m, 5, cy);
  const auto p = shortestFreeSpacePath(m, 2.5, 2.5, 7.5, 2.5);
  ASSERT_TRUE(p.found);
  // Over the wall's two top corners (5, 8) and (6, 8).
  EXPECT_NEAR(p.length_m, std::hypot(2.5, 5.5) + 1.0 + std::hypot(1.5, 5.5), 1e-12);
  ASSERT_EQ(p.points.size(), 4u);
  EXPECT_DOUBLE_EQ(p.points[1].x_m, 5.0);
  EXPECT_DOUBLE_EQ(p.points[1].y_m, 8.0);
}

TEST(ShortestFreeSpacePath, ScalesWithResolutionAndOrigin)
{
  BlockedMask m = emptyMask(10, 10);
  for (int cy = 0; cy < 8; ++cy)
    block(m, 5, cy);
  m.resolution_m = 0.1;
  m.origin_x_m = -3.0;
  m.origin_y_m = 2.0;
  const auto p = shortestFreeSpacePath(m, -2.75, 2.25, -2.25, 2.25);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, 0.1 * (std::hypot(2.5, 5.5) + 1.0 + std::hypot(1.5, 5.5)), 1e-12);
}

TEST(ShortestFreeSpacePath, DoesNotSlipAlongTheSeamOfAThickWall)
{
  BlockedMask m = emptyMask(10, 6);
  for (int cy = 0; cy < 6; ++cy)
  {
    block(m, 4, cy);
    block(m, 5, cy);
  }
  EXPECT_FALSE(shortestFreeSpacePath(m, 1.5, 3.0, 8.5, 3.0).found);
}

TEST(ShortestFreeSpacePath, PassesThroughTheCornerTwoDiagonalCellsShare)
{
  BlockedMask m = emptyMask(2, 2);
  block(m, 1, 0);
  block(m, 0, 1);
  const auto p = shortestFreeSpacePath(m, 0.5, 0.5, 1.5, 1.5);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, std::sqrt(2.0), 1e-12);
}

TEST(ShortestFreeSpacePath, StartOrGoalInABlockedCellFindsNothing)
{
  BlockedMask m = emptyMask(4, 4);
  block(m, 1, 1);
  EXPECT_FALSE(shortestFreeSpacePath(m, 1.5, 1.5, 3.5, 3.5).found);
  EXPECT_FALSE(shortestFreeSpacePath(m, 0.5, 0.5, 1.5, 1.5).found);
  EXPECT_FALSE(shortestFreeSpacePath(m, -0.5, 0.5, 3.5, 3.5).found);
  EXPECT_FALSE(shortestFreeSpacePath(m, std::nan(""), 0.5, 3.5, 3.5).found);
  // On the blocked cell's edge is still free.
  EXPECT_TRUE(shortestFreeSpacePath(m, 1.0, 1.5, 3.5, 3.5).found);
  BlockedMask bad = m;
  bad.blocked.pop_back();
  EXPECT_THROW(shortestFreeSpacePath(bad, 0.5, 0.5, 3.5, 3.5), DataError);
}

// The pruned search (convex corners, tangent lines, A*) against Dijkstra over every grid point
// with an independent visibility test, on seeded random masks.
TEST(ShortestFreeSpacePath, MatchesTheCompleteVisibilityGraphOnRandomMasks)
{
  std::mt19937 rng(11);
  int compared = 0, unreachable = 0;
  for (int seed = 0; seed < 40; ++seed)
  {
    const int w = 8 + seed % 5, h = 7 + seed % 4;
    BlockedMask m = emptyMask(w, h);
    std::bernoulli_distribution occupied(0.15 + 0.01 * (seed % 20));
    for (auto& c : m.blocked)
      c = occupied(rng);
    std::vector<std::pair<int, int>> free_cells;
    for (int cy = 0; cy < h; ++cy)
      for (int cx = 0; cx < w; ++cx)
        if (!m.blockedCell(cx, cy))
          free_cells.push_back({cx, cy});
    if (free_cells.size() < 2)
      continue;
    std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
    const auto a = free_cells[pick(rng)], b = free_cells[pick(rng)];
    const double sx = a.first + 0.5, sy = a.second + 0.5, gx = b.first + 0.5, gy = b.second + 0.5;
    const auto p = shortestFreeSpacePath(m, sx, sy, gx, gy);
    const double brute = bruteForceShortest(m, sx, sy, gx, gy);
    std::string drawing = "seed " + std::to_string(seed) + ", mask (top row first):\n";
    for (int cy = h - 1; cy >= 0; --cy, drawing += "\n")
      for (int cx = 0; cx < w; ++cx)
        drawing += std::pair{cx, cy} == a ? 'S' : std::pair{cx, cy} == b ? 'G' : m.blockedCell(cx, cy) ? '#' : '.';
    SCOPED_TRACE(drawing);
    ASSERT_EQ(p.found, std::isfinite(brute));
    if (!p.found)
    {
      ++unreachable;
      continue;
    }
    ++compared;
    EXPECT_NEAR(p.length_m, brute, 1e-9);
    double sum = 0;
    for (std::size_t i = 1; i < p.points.size(); ++i)
    {
      const auto &u = p.points[i - 1], &v = p.points[i];
      EXPECT_TRUE(segmentFreeBrute(m, u.x_m, u.y_m, v.x_m, v.y_m)) << "leg " << i;
      sum += std::hypot(v.x_m - u.x_m, v.y_m - u.y_m);
    }
    EXPECT_NEAR(sum, p.length_m, 1e-9);
  }
  EXPECT_GE(compared, 25);
  EXPECT_GE(unreachable, 1);  // the random masks include walled-off goals
}

TEST(PathLengthLowerBound, IsTheReedsSheppDistanceInTheOpen)
{
  const VehicleModel v = test::roverModel();
  const FootprintChecker checker(test::freeGrid(6.0, 6.0, 0.05), v);
  const Pose2 start{1.5, 1.5, 0.3}, goal{4.5, 4.0, 2.0};
  const auto b = pathLengthLowerBound(checker, v, start, goal);
  EXPECT_DOUBLE_EQ(b.reeds_shepp_m, reedsSheppDistance(start, goal, v.min_radius_m));
  EXPECT_LE(b.free_space_m, b.reeds_shepp_m);
  EXPECT_DOUBLE_EQ(b.length_m, b.reeds_shepp_m);
}

// A wall across the direct way: the bound is the detour, and the planner's path is no shorter.
TEST(PathLengthLowerBound, CountsTheDetourAroundAWall)
{
  const VehicleModel v = test::roverModel();
  common::OccupancyGrid g = test::freeGrid(8.0, 8.0, 0.05);
  for (int cy = 0; cy < 120; ++cy)
    for (int cx = 78; cx < 82; ++cx)
      g.at(cx, cy) = common::OccupancyGrid::LETHAL;  // x 3.9 .. 4.1 m, y 0 .. 6 m
  ManeuverPlanner planner(v, ManeuverPlannerConfig{});
  planner.setMap(g);
  const Pose2 start{2.0, 1.0, 0.0}, goal{6.0, 1.0, 0.0};
  const auto b = pathLengthLowerBound(planner.checker(), v, start, goal);
  EXPECT_DOUBLE_EQ(b.length_m, b.free_space_m);
  // The disc (half width) must clear the wall's top corners at y = 6 m: at least up and down again.
  EXPECT_GT(b.length_m, 2.0 * std::hypot(1.9, 5.0 + v.footprint_half_width_m) - 0.2);
  EXPECT_LT(b.length_m, 2.0 * std::hypot(2.0, 5.3) + 0.5);
  EXPECT_EQ(test::autoPathNoShorterThan(planner, g, start, goal, {{2.0, 1.0}, {2.0, 6.6}, {6.0, 6.6}, {6.0, 1.0}},
                                        b.length_m),
            "");
}

TEST(PathLengthLowerBound, UnreachableGoalHasNoFiniteBound)
{
  const VehicleModel v = test::roverModel();
  common::OccupancyGrid g = test::freeGrid(6.0, 3.0, 0.05);
  for (int cy = 0; cy < g.height; ++cy)
    g.at(60, cy) = common::OccupancyGrid::LETHAL;
  const FootprintChecker checker(g, v);
  EXPECT_TRUE(std::isinf(pathLengthLowerBound(checker, v, {1.0, 1.5, 0.0}, {5.0, 1.5, 0.0}).length_m));
}
// Two rooms joined by a 45 deg band of `width` cells (0.1 m each): its walls are staircases whose
// notches the inscribed disc can use and the rectangle's flat sides cannot.
common::OccupancyGrid diagonalGap(int width)
{
  common::OccupancyGrid g = test::freeGrid(6.0, 6.0, 0.1);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const bool room = (cx < 15 && cy < 15) || (cx >= 45 && cy >= 45);
      const int across = cy - cx + width / 2;
      const bool band = across >= 0 && across < width && cx > 3 && cx < 56;
      if (!room && !band)
        g.at(cx, cy) = common::OccupancyGrid::LETHAL;
    }
  return g;
}

TEST(ReferenceBlockedMask, HeadingsCloseADiagonalGapOnlyTheDiscFits)
{
  const VehicleModel v = test::roverModel();
  const Pose2 start{0.7, 0.7, M_PI / 4}, goal{5.2, 5.2, M_PI / 4};
  {
    const common::OccupancyGrid g = diagonalGap(6);
    ManeuverPlanner planner(v, ManeuverPlannerConfig{});
    planner.setMap(g);
    const auto& checker = planner.checker();
    const auto disc = pathLengthLowerBound(referenceBlockedMask(checker, v, BoundMask::Disc), checker, v, start, goal);
    EXPECT_NEAR(disc.length_m, std::hypot(4.5, 4.5), 1e-6);
    const auto headings =
        pathLengthLowerBound(referenceBlockedMask(checker, v, BoundMask::Headings), checker, v, start, goal);
    EXPECT_TRUE(std::isinf(headings.length_m));
    // Nothing gets through: a path here would prove the mask wrong.
    const std::vector<Waypoints> holonomic{{{0.7, 0.7}, {5.2, 5.2}}};
    EXPECT_NE(planner.plan(Method::Auto, start, goal, holonomic).error, PlanError::Ok);
  }
  {
    // Two cells wider, the rectangle fits along the band: the same bound, and a path at least that long.
    const common::OccupancyGrid g = diagonalGap(8);
    ManeuverPlanner planner(v, ManeuverPlannerConfig{});
    planner.setMap(g);
    const auto& checker = planner.checker();
    const auto headings =
        pathLengthLowerBound(referenceBlockedMask(checker, v, BoundMask::Headings), checker, v, start, goal);
    EXPECT_NEAR(headings.length_m, std::hypot(4.5, 4.5), 1e-6);
    EXPECT_EQ(test::autoPathNoShorterThan(planner, g, start, goal, {{0.7, 0.7}, {5.2, 5.2}}, headings.length_m), "");
  }
}

// No collision-free pose puts the reference point in a cell the heading mask rules out, on
// random clutter at the resolutions the customiser meets.
TEST(ReferenceBlockedMask, NoFreePoseHasItsReferencePointInABlockedCell)
{
  const VehicleModel v = test::roverModel();
  std::mt19937 rng(5);
  const double ahead = referencePoint(v).ahead_m;
  int free_poses = 0, near_blocked = 0;
  for (double res : {0.1, 0.05, 0.02})
  {
    common::OccupancyGrid g = test::freeGrid(4.0, 4.0, res);
    std::uniform_int_distribution<int> cell(0, g.width * g.height - 1);
    for (int n = 0; n < g.width * g.height / 12; ++n)
      g.data[static_cast<std::size_t>(cell(rng))] = common::OccupancyGrid::LETHAL;
    const FootprintChecker checker(g, v);
    const BlockedMask disc = referenceBlockedMask(checker, v, BoundMask::Disc);
    const BlockedMask headings = referenceBlockedMask(checker, v, BoundMask::Headings);
    std::uniform_real_distribution<double> xy(0.0, 4.0), yaw(-M_PI, M_PI);
    for (int n = 0; n < 200000; ++n)
    {
      const Pose2 p{xy(rng), xy(rng), yaw(rng)};
      if (checker.collides(p))
        continue;
      ++free_poses;
      int cx, cy;
      g.worldToCell(p.x_m + ahead * std::cos(p.yaw_rad), p.y_m + ahead * std::sin(p.yaw_rad), cx, cy);
      ASSERT_FALSE(headings.blockedCell(cx, cy))
          << "res " << res << " pose " << p.x_m << ", " << p.y_m << ", " << p.yaw_rad;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          near_blocked += headings.blockedCell(cx + dx, cy + dy) && !disc.blockedCell(cx + dx, cy + dy);
    }
  }
  EXPECT_GT(free_poses, 1000);
  EXPECT_GT(near_blocked, 0);  // the poses do reach the cells only the heading test rules out
}

TEST(ReferenceBlockedMask, AMaskOfAnotherGridIsRejected)
{
  const VehicleModel v = test::roverModel();
  const FootprintChecker checker(test::freeGrid(4.0, 4.0, 0.05), v);
  const FootprintChecker other(test::freeGrid(4.0, 3.0, 0.05), v);
  EXPECT_THROW(pathLengthLowerBound(referenceBlockedMask(other, v, BoundMask::Disc), checker, v, {1.0, 1.0, 0.0},
                                    {3.0, 1.0, 0.0}),
               DataError);
}
}  // namespace
}  // namespace rover_turn_assist::maneuvers
