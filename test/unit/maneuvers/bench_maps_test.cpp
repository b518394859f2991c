// Properties of every result on the shared benchmark maps (0.1 m per cell), with the real
// holonomic planner supplying the waypoints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "path_invariants.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/lower_bound.h"
#include "rover_turn_assist/maneuvers/pose_pairs.h"
#include "rover_turn_assist/maneuvers/pose_space_bound.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;

namespace
{
/// A benchmark map (a shared street map at 0.1 m per cell, or a given grid) with the customiser and
/// the holonomic planner on it.
struct BenchMap
{
  common::OccupancyGrid grid;
  VehicleModel v = t::roverModel();
  ManeuverPlanner planner{v, ManeuverPlannerConfig{}};
  planning::CellDecompositionPlanner holonomic{holonomicConfig(v)};

  explicit BenchMap(const std::string& name)
    : BenchMap(planning::loadMovingAiMap(std::string(RTA_BENCH_MAPS_DIR) + "/" + name + ".map", 0.1))
  {}

  explicit BenchMap(common::OccupancyGrid g) : grid(std::move(g))
  {
    planner.setMap(grid);
    holonomic.setMap(grid);
  }

  static planning::PlannerConfig holonomicConfig(const VehicleModel& v)
  {
    planning::PlannerConfig hc;
    hc.robot_radius_m = v.footprint_half_width_m;
    return hc;
  }

  /// The holonomic paths as the customiser gets them: between the footprint centres, the ends
  /// moved back to base_link.
  std::vector<Waypoints> paths(const Pose2& start, const Pose2& goal, int alternatives)
  {
    const Point2 hs = holonomicPoint(v, start), hg = holonomicPoint(v, goal);
    std::vector<Waypoints> out;
    for (const auto& p : holonomic.plan({hs.x_m, hs.y_m}, {hg.x_m, hg.y_m}, alternatives).paths)
    {
      Waypoints w;
      for (const auto& q : p.waypoints)
        w.push_back({q.x_m, q.y_m});
      out.push_back(toBaseLinkWaypoints(w, start, goal));
    }
    return out;
  }
};
}  // namespace

class BenchMaps : public ::testing::TestWithParam<const char*>
{};

TEST_P(BenchMaps, EveryResultSatisfiesTheInvariants)
{
  BenchMap map(GetParam());
  const auto scenarios =
      planning::loadMovingAiScenarios(std::string(RTA_BENCH_MAPS_DIR) + "/" + GetParam() + ".map.scen");
  const auto& grid = map.grid;
  const VehicleModel& v = map.v;
  ManeuverPlanner& planner = map.planner;
  // The path_invariants check the disc bound; this tighter one (the benchmark's) must hold too.
  const BlockedMask headings = referenceBlockedMask(planner.checker(), v, BoundMask::Headings);
  int checked = 0, solved = 0, auto_solved = 0;
  for (std::size_t i = 0; i < scenarios.size() && checked < 6; i += scenarios.size() / 40 + 1)
  {
    const auto s = planning::movingAiCellCentre(grid, scenarios[i].start_col, scenarios[i].start_row);
    const auto g = planning::movingAiCellCentre(grid, scenarios[i].goal_col, scenarios[i].goal_row);
    // Reversed goal heading: the rover has to turn somewhere.
    const double yaw = std::atan2(g.y_m - s.y_m, g.x_m - s.x_m);
    const Pose2 start{s.x_m, s.y_m, yaw}, goal{g.x_m, g.y_m, yaw + M_PI};
    if (planner.checker().collides(start) || planner.checker().collides(goal))
      continue;
    ++checked;
    const auto paths = map.paths(start, goal, 2);
    for (Method m :
         {Method::SixAtomic, Method::SevenAtomic, Method::Smooth, Method::Lattice, Method::ReedsShepp, Method::Auto})
    {
      const auto r = planner.plan(m, start, goal, paths);
      if (r.error != PlanError::Ok)
      {
        EXPECT_EQ(r.error, PlanError::NoPath);
        EXPECT_FALSE(r.message.empty());
        continue;
      }
      ++solved;
      auto_solved += m == Method::Auto;
      EXPECT_EQ(t::pathViolation(r.path, start, goal, grid, v), "")
          << GetParam() << " scenario " << i << " " << toString(m);
      EXPECT_GE(r.path.lengthM(), pathLengthLowerBound(headings, planner.checker(), v, start, goal).length_m - 2e-3)
          << GetParam() << " scenario " << i << " " << toString(m);
    }
  }
  EXPECT_GE(checked, 4);
  EXPECT_GT(solved, 0);
  EXPECT_GE(2 * auto_solved, checked);  // the streets are narrow at 0.1 m per cell, but not that narrow
}

INSTANTIATE_TEST_SUITE_P(SharedMaps, BenchMaps, ::testing::Values("Berlin_0_256", "Boston_2_512"));

// Boston_2_512, a drive along a street with two bends (a bench scenario): lattice's transfers leave
// one reversal at a bend; searching the stretch around it again finds the forward swing OMPL's
// BIT* also finds (0 cusps), and a shorter path.
TEST(BenchMapsCusps, ABendNeedsNoReversal)
{
  BenchMap map("Boston_2_512");
  const double yaw = std::atan2(27.75 - 46.05, 9.85 - 20.55);
  const Pose2 start{20.55, 46.05, yaw}, goal{9.85, 27.75, yaw};
  const auto paths = map.paths(start, goal, 3);
  ASSERT_FALSE(paths.empty());
  const auto r = map.planner.plan(Method::Lattice, start, goal, paths);
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  EXPECT_EQ(t::pathViolation(r.path, start, goal, map.grid, map.v), "");
  EXPECT_EQ(r.path.cusps(), 0) << r.message;
  EXPECT_LT(r.path.lengthM(), 24.9);  // 24.93 m with the reversal
}

// The three bench scenarios where smooth (Jiang et al.) had more cusps than lattice: the start
// faces away from the street (Berlin: a K-turn to the first configuration, 2 cusps, where one
// swing back out of the start needs 1), and the goal heading is far off the street the path ends
// in (Boston: 2 and 3 cusps). The configurations on the start's and goal's full-lock circles give
// no more cusps than lattice's search.
TEST(BenchMapsCusps, SmoothTurnsAtTheEndsOnTheirFullLockCircles)
{
  struct Case
  {
    const char* map;
    double sx, sy, gx, gy;
    int cusps;
  };
  for (const Case& c :
       {Case{"Berlin_0_256", 3.75, 12.75, 20.45, 21.65, 1}, Case{"Boston_2_512", 20.55, 46.05, 9.85, 27.75, 0},
        Case{"Boston_2_512", 2.25, 16.45, 30.65, 11.55, 1}})
  {
    BenchMap map(c.map);
    const double yaw = std::atan2(c.gy - c.sy, c.gx - c.sx);
    const Pose2 start{c.sx, c.sy, yaw}, goal{c.gx, c.gy, yaw};
    const auto paths = map.paths(start, goal, 3);
    const auto smooth = map.planner.plan(Method::Smooth, start, goal, paths);
    const auto lattice = map.planner.plan(Method::Lattice, start, goal, paths);
    ASSERT_EQ(smooth.error, PlanError::Ok) << c.map << " " << smooth.message;
    ASSERT_EQ(lattice.error, PlanError::Ok) << c.map << " " << lattice.message;
    EXPECT_EQ(t::pathViolation(smooth.path, start, goal, map.grid, map.v), "") << c.map;
    EXPECT_EQ(smooth.path.cusps(), c.cusps) << c.map << " (" << c.sx << ", " << c.sy << ") " << smooth.message;
    EXPECT_LE(smooth.path.cusps(), lattice.path.cusps()) << c.map << " (" << c.sx << ", " << c.sy << ")";
  }
}

namespace
{
// A Berlin_0_256 bench scenario, both headings the start->goal direction.
std::pair<Pose2, Pose2> berlinQuery(double sx, double sy, double gx, double gy)
{
  const double yaw = std::atan2(gy - sy, gx - sx);
  return {{sx, sy, yaw}, {gx, gy, yaw}};
}

// auto's path is no shorter than a lower bound and within 10 % of it.
void expectAutoWithinTenPercentOf(BenchMap& map, const Pose2& start, const Pose2& goal, double bound)
{
  const auto r = map.planner.plan(Method::Auto, start, goal, map.paths(start, goal, 3));
  ASSERT_EQ(r.error, PlanError::Ok) << r.message;
  EXPECT_GE(r.path.lengthM(), bound);
  EXPECT_LE(r.path.lengthM(), 1.1 * bound);
}

}  // namespace

// The inscribed disc's shortest way leaves the start through a diagonal gap between two buildings
// that the rectangle fits at no heading: the heading mask closes it.
TEST(BenchMapsBound, TheHeadingMaskClosesTheDiagonalGapOnlyTheDiscFits)
{
  BenchMap map("Berlin_0_256");
  const auto [start, goal] = berlinQuery(3.75, 12.75, 20.45, 21.65);
  const auto& checker = map.planner.checker();
  const double disc = pathLengthLowerBound(checker, map.v, start, goal).length_m;
  const double headings =
      pathLengthLowerBound(referenceBlockedMask(checker, map.v, BoundMask::Headings), checker, map.v, start, goal)
          .length_m;
  EXPECT_GT(headings, disc + 2.0);  // 22.5 m against 20.3 m
  expectAutoWithinTenPercentOf(map, start, goal, headings);
}

// The disc's shortest way squeezes north through a gap between a building's tip and the next
// one's corner, where a wall slants away at once. The rectangle fits there at some heading at
// every point (the heading mask keeps it open), but no pose from either side reaches the gap's
// middle: the pose-space bound closes it.
TEST(BenchMapsBound, ThePoseSpaceBoundClosesAGapNoPoseReaches)
{
  BenchMap map("Berlin_0_256");
  const auto [start, goal] = berlinQuery(5.55, 8.95, 14.85, 21.75);
  const auto& checker = map.planner.checker();
  const double headings =
      pathLengthLowerBound(referenceBlockedMask(checker, map.v, BoundMask::Headings), checker, map.v, start, goal)
          .length_m;
  const double pose_space = PoseSpaceBound(checker, map.v).bound(start, goal).length_m;
  EXPECT_GT(pose_space, headings + 3.0);  // 21.6 m against 17.7 m
  expectAutoWithinTenPercentOf(map, start, goal, pose_space);
}

// The benchmark's open ground (test/data/maneuvers/open_ground.*): where the scattered blocks cut
// the direct Reeds-Shepp curve, auto stays within 10 % of the obstacle-aware lower bound on
// every pair (the lattice search with Reeds-Shepp shots; lattice alone is up to 16 % above it).
TEST(OpenGround, AutoStaysWithinTenPercentOfTheLowerBoundWhereTheDirectCurveIsBlocked)
{
  const std::string data = std::string(RTA_SOURCE_DIR) + "/test/data/maneuvers/";
  BenchMap map(planning::loadMapServerMap(data + "open_ground.yaml"));
  int checked = 0, blocked = 0;
  for (const auto& [start, goal] : loadPosePairs(data + "open_ground_pairs.csv"))
  {
    const std::string line = "(" + std::to_string(start.x_m) + ", " + std::to_string(start.y_m) + ") -> (" +
                             std::to_string(goal.x_m) + ", " + std::to_string(goal.y_m) + ")";
    ++checked;
    const auto r = map.planner.plan(Method::Auto, start, goal, map.paths(start, goal, 3));
    ASSERT_EQ(r.error, PlanError::Ok) << line << ": " << r.message;
    EXPECT_EQ(t::pathViolation(r.path, start, goal, map.grid, map.v), "") << line;
    if (map.planner.checker().pathFree(reedsSheppPath(map.v, start, goal, map.v.min_radius_m)))
      continue;
    ++blocked;
    const double bound = pathLengthLowerBound(map.planner.checker(), map.v, start, goal).length_m;
    EXPECT_LE(r.path.lengthM(), 1.1 * bound) << line << ": " << r.message;
  }
  EXPECT_EQ(checked, 16);
  EXPECT_GE(blocked, 10);
}

TEST(PosePairs, ABadLineIsNamed)
{
  const std::string path = ::testing::TempDir() + "pose_pairs_test.csv";
  {
    std::ofstream f(path);
    f << "# comment\n1,2,0.5,3,4,-0.5\n\n1,2,3,4,5\n";
  }
  try
  {
    loadPosePairs(path);
    ADD_FAILURE() << "a line of five numbers was accepted";
  }
  catch (const DataError& e)
  {
    EXPECT_NE(std::string(e.what()).find(path + ":4:"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(path);
    f << "1,2,0.5,3,4,-0.5\n";
  }
  const auto pairs = loadPosePairs(path);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(pairs[0].second.yaw_rad, -0.5);
  std::remove(path.c_str());
  EXPECT_THROW(loadPosePairs(path), DataError);
}
