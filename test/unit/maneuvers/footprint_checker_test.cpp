#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "path_invariants.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/footprint_checker.h"

using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;
using rover_turn_assist::common::OccupancyGrid;

namespace
{
OccupancyGrid randomGrid(std::mt19937& rng, double resolution, double density)
{
  OccupancyGrid g = t::freeGrid(4.0, 3.0, resolution);
  g.origin_x_m = -1.3;
  g.origin_y_m = 0.7;
  std::bernoulli_distribution occ(density);
  for (auto& v : g.data)
    v = occ(rng) ? OccupancyGrid::LETHAL : OccupancyGrid::FREE;
  return g;
}
}  // namespace

TEST(FootprintChecker, AgreesWithPolygonClippingOnRandomMaps)
{
  const VehicleModel v = t::roverModel();
  std::mt19937 rng(42);
  for (double res : {0.01, 0.05, 0.1})
  {
    const OccupancyGrid g = randomGrid(rng, res, res < 0.02 ? 0.0005 : 0.01);
    const FootprintChecker checker(g, v);
    std::uniform_real_distribution<double> x(g.origin_x_m - 0.5, g.origin_x_m + 4.5);
    std::uniform_real_distribution<double> y(g.origin_y_m - 0.5, g.origin_y_m + 3.5);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    int hits = 0, misses = 0;
    for (int i = 0; i < 3000; ++i)
    {
      const Pose2 p{x(rng), y(rng), yaw(rng)};
      const bool expected = t::footprintTouchesObstacle(g, v, p);
      ASSERT_EQ(checker.collides(p), expected)
          << "res " << res << " pose " << p.x_m << " " << p.y_m << " " << p.yaw_rad;
      (expected ? hits : misses)++;
    }
    // Both outcomes must have occurred, or the comparison proves little.
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 100);
  }
}

// At 1 cm the test splits the rectangle near an obstacle and visits cells only in the parts
// close to it: poses beside walls and blocks (free within a few cells of them, or touching them
// with a corner) must get the polygon clipping's answer.
TEST(FootprintChecker, AgreesWithPolygonClippingBesideWallsAtOneCentimetre)
{
  const VehicleModel v = t::roverModel();
  std::mt19937 rng(7);
  OccupancyGrid g = t::freeGrid(4.0, 3.0, 0.01);
  std::uniform_int_distribution<int> cx(0, g.width - 1), cy(0, g.height - 1), side(2, 60);
  for (int k = 0; k < 12; ++k)
  {
    const int x0 = cx(rng), y0 = cy(rng), w = side(rng), h = side(rng);
    for (int y = y0; y < std::min(g.height, y0 + h); ++y)
      for (int x = x0; x < std::min(g.width, x0 + w); ++x)
        g.at(x, y) = OccupancyGrid::LETHAL;
  }
  for (int k = 0; k < 200; ++k)  // a diagonal wall
    g.at(100 + k, 50 + k) = OccupancyGrid::LETHAL;
  const FootprintChecker checker(g, v);
  std::uniform_real_distribution<double> x(0.0, 4.0), y(0.0, 3.0), yaw(-M_PI, M_PI);
  int hits = 0, near_misses = 0;
  for (int i = 0; i < 4000; ++i)
  {
    const Pose2 p{x(rng), y(rng), yaw(rng)};
    const bool expected = t::footprintTouchesObstacle(g, v, p);
    ASSERT_EQ(checker.collides(p), expected) << "pose " << p.x_m << " " << p.y_m << " " << p.yaw_rad;
    hits += expected;
    near_misses += !expected && checker.clearanceM(p) < 0.1;
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(near_misses, 200);  // free poses within 10 cm of an obstacle: the split decides those
}

TEST(FootprintChecker, OneObstacleCellUnderACornerCollides)
{
  const VehicleModel v = t::roverModel();
  OccupancyGrid g = t::freeGrid(3.0, 3.0, 0.01);
  const Pose2 pose{1.5, 1.5, 0.3};
  const FootprintChecker free_checker(g, v);
  EXPECT_FALSE(free_checker.collides(pose));
  // Front-left corner of the rectangle, nudged 2 mm inside.
  const double lx = v.footprint_max_x_m - 0.002, ly = v.footprint_half_width_m - 0.002;
  const double cx = pose.x_m + lx * std::cos(0.3) - ly * std::sin(0.3);
  const double cy = pose.y_m + lx * std::sin(0.3) + ly * std::cos(0.3);
  int ix, iy;
  g.worldToCell(cx, cy, ix, iy);
  g.at(ix, iy) = OccupancyGrid::LETHAL;
  const FootprintChecker checker(g, v);
  EXPECT_TRUE(checker.collides(pose));
  EXPECT_FALSE(checker.collides({1.5, 1.5 - 0.05, 0.3}));
}

TEST(FootprintChecker, OutsideTheGridAndUnknownAreBlocked)
{
  const VehicleModel v = t::roverModel();
  OccupancyGrid g = t::freeGrid(3.0, 3.0, 0.05);
  const FootprintChecker checker(g, v);
  EXPECT_TRUE(checker.collides({0.1, 1.5, 0.0}));  // rear overhang leaves the map
  EXPECT_FALSE(checker.collides({1.5, 1.5, 1.0}));
  EXPECT_NEAR(checker.obstacleDistanceM(1.5, 1.5), 1.5, 0.1);
  g.at(30, 30) = OccupancyGrid::UNKNOWN;
  EXPECT_TRUE(FootprintChecker(g, v).collides({1.4, 1.5, 0.0}));
  CheckerConfig lenient;
  lenient.unknown_is_obstacle = false;
  EXPECT_FALSE(FootprintChecker(g, v, lenient).collides({1.4, 1.5, 0.0}));
}

TEST(FootprintChecker, ClearanceIsTheGapToTheNearestObstacle)
{
  const VehicleModel v = t::roverModel();
  OccupancyGrid g = t::freeGrid(4.0, 4.0, 0.01);
  for (int cx = 0; cx < g.width; ++cx)
    g.at(cx, 300) = OccupancyGrid::LETHAL;  // wall with its lower face at y = 3.00
  const FootprintChecker checker(g, v);
  const Pose2 pose{2.0, 2.5, 0.0};  // left side at y = 2.5 + half width
  const double gap = 3.0 - (2.5 + v.footprint_half_width_m);
  EXPECT_NEAR(checker.clearanceM(pose), gap, 0.015);
}

TEST(FootprintChecker, RejectsBadInput)
{
  const VehicleModel v = t::roverModel();
  OccupancyGrid g = t::freeGrid(1.0, 1.0, 0.05);
  g.data.pop_back();
  EXPECT_THROW(FootprintChecker(g, v), rover_turn_assist::DataError);
  CheckerConfig bad;
  bad.lethal_threshold = 0;
  EXPECT_THROW(FootprintChecker(t::freeGrid(1.0, 1.0, 0.05), v, bad), rover_turn_assist::ConfigError);
}
