// bench_maneuvers --output FILE.json: every customiser method on the shared Moving AI street maps
// (0.1 m per cell), on rover_sim's corridor_turn and on an 8 x 8 m map at 1 cm, next to OMPL's
// RRT* and BIT* in the Reeds-Shepp space with the same footprint check and a 2 s budget. smooth
// (Jiang et al.) beside lattice (the search-based method that was `smooth` before issue 21).
#include <nlohmann/json.hpp>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/lower_bound.h"
#include "rover_turn_assist/maneuvers/pose_space_bound.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/pose_pairs.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"

#include "bench_stats.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::maneuvers;
using Clock = std::chrono::steady_clock;

namespace
{
constexpr double STREET_RESOLUTION_M = 0.1;  // test/data/bench_maps/README.md
constexpr int SCENARIOS_PER_MAP = 8;
constexpr double OMPL_BUDGET_S = 2.0;
constexpr int ALTERNATIVES = 3;

struct Query
{
  std::string map;
  Pose2 start, goal;
};

struct Outcome
{
  bool success = false;
  double time_ms = 0.0;
  double length_ratio = 0.0;  // length / Reeds-Shepp lower bound
  double length_m = 0.0;
  int cusps = 0;
};

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// What no path can beat in one scenario, and whether the Reeds-Shepp curve itself is blocked.
struct Bound
{
  LengthLowerBound lower;
  bool direct_blocked = false;
  double time_ms = 0.0;
};

// One PoseSpaceBound per map: it keeps its heading mask and the windows it has looked at.
Bound boundOf(PoseSpaceBound& bound, const FootprintChecker& checker, const VehicleModel& v, const Pose2& start,
              const Pose2& goal)
{
  Bound b;
  const auto t0 = Clock::now();
  b.lower = bound.bound(start, goal);
  b.time_ms = ms(Clock::now() - t0);
  b.direct_blocked = !checker.pathFree(reedsSheppPath(v, start, goal, v.min_radius_m));
  return b;
}

double median(const std::vector<double>& v) { return bench::stats(v).median; }

// Path length with rejection-based informed sampling: OMPL's direct informed sampler treats SE2 as
// Euclidean and, with the Reeds-Shepp metric, hands out headings outside SO2's bounds (assertion).
class RsPathLength : public ompl::base::PathLengthOptimizationObjective
{
public:
  using PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& problem,
                                                           unsigned int max_calls) const override
  {
    return std::make_shared<ompl::base::RejectionInfSampler>(problem, max_calls);
  }
};

// OMPL in the Reeds-Shepp space; validity = the same FootprintChecker, checked at <= half a cell.
Outcome runOmpl(bool bit_star, const FootprintChecker& checker, const VehicleModel& v, const Query& q)
{
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  const auto& g = checker.grid();
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(v.min_radius_m);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_x_m);
  bounds.setHigh(0, g.origin_x_m + g.width * g.resolution_m);
  bounds.setLow(1, g.origin_y_m);
  bounds.setHigh(1, g.origin_y_m + g.height * g.resolution_m);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return !checker.collides({se2->getX(), se2->getY(), se2->getYaw()});
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * g.resolution_m / space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  start[0] = q.start.x_m, start[1] = q.start.y_m, start[2] = q.start.yaw_rad;
  goal[0] = q.goal.x_m, goal[1] = q.goal.y_m, goal[2] = q.goal.yaw_rad;
  space->enforceBounds(start.get());
  space->enforceBounds(goal.get());
  ss.setStartAndGoalStates(start, goal);
  ss.setOptimizationObjective(std::make_shared<RsPathLength>(ss.getSpaceInformation()));
  if (bit_star)
    ss.setPlanner(std::make_shared<og::BITstar>(ss.getSpaceInformation()));
  else
    ss.setPlanner(std::make_shared<og::RRTstar>(ss.getSpaceInformation()));
  Outcome o;
  const auto t0 = Clock::now();
  const ob::PlannerStatus status = ss.solve(OMPL_BUDGET_S);
  o.time_ms = ms(Clock::now() - t0);
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    return o;
  // Rebuild the solution as segments: the same length and cusp definitions as ours.
  const auto& states = ss.getSolutionPath().getStates();
  PathBuilder b(q.start, v.wheelbase_m);
  for (std::size_t i = 1; i < states.size(); ++i)
  {
    const auto* s = states[i]->as<ob::SE2StateSpace::StateType>();
    b.append(reedsSheppPath(v, b.pose(), {s->getX(), s->getY(), s->getYaw()}, v.min_radius_m));
  }
  o.success = checker.pathFree(b.path());
  o.length_m = b.path().lengthM();
  o.length_ratio = o.length_m / reedsSheppDistance(q.start, q.goal, v.min_radius_m);
  o.cusps = b.path().cusps();
  return o;
}

// The holonomic paths as the customiser and plan_tool get them: planned between the footprint
// centres (the planner's disc stands for the body), ends moved back to base_link.
std::vector<Waypoints> holonomicPaths(planning::CellDecompositionPlanner& holonomic, const VehicleModel& v,
                                      const Pose2& start, const Pose2& goal)
{
  const auto plan = holonomic.plan(holonomicPoint(v, start), holonomicPoint(v, goal), ALTERNATIVES);
  std::vector<Waypoints> paths;
  for (const auto& p : plan.paths)
    paths.push_back(toBaseLinkWaypoints(p.waypoints, start, goal));
  return paths;
}

struct MapCase
{
  std::string name;
  common::OccupancyGrid grid;
  std::vector<Query> queries;
};

// Scenarios spread over the file (every k-th) whose start and goal footprints fit; the start faces
// the goal and the goal heading is the same (a "drive there" task).
std::vector<Query> pickScenarios(const common::OccupancyGrid& grid, const FootprintChecker& checker,
                                 const std::vector<planning::MovingAiScenario>& scen, const std::string& name)
{
  std::vector<Query> out;
  const std::size_t stride = std::max<std::size_t>(1, scen.size() / (4 * SCENARIOS_PER_MAP));
  for (std::size_t i = scen.size() / 4; i < scen.size() && static_cast<int>(out.size()) < SCENARIOS_PER_MAP;
       i += stride)
  {
    const auto s = planning::movingAiCellCentre(grid, scen[i].start_col, scen[i].start_row);
    const auto g = planning::movingAiCellCentre(grid, scen[i].goal_col, scen[i].goal_row);
    const double yaw = std::atan2(g.y_m - s.y_m, g.x_m - s.x_m);
    const Query q{name, {s.x_m, s.y_m, yaw}, {g.x_m, g.y_m, yaw}};
    if (!checker.collides(q.start) && !checker.collides(q.goal))
      out.push_back(q);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  // --no-ompl: only the customiser, for quick comparisons while tuning.
  const auto cli = bench::parseArgs(argc, argv, "maneuvers", {"--no-ompl"});
  if (!cli)
    return 2;
  const bool with_ompl = !cli->has("--no-ompl");
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);

  const VehicleModel vehicle =
      makeVehicleModel(common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf"),
                       loadVehicleLimits(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml"));

  std::vector<MapCase> cases;
  {
    MapCase c{"corridor_turn @0.05 m",
              planning::loadMapServerMap(std::string(RTA_SOURCE_DIR) + "/test/data/maneuvers/corridor_turn.yaml"),
              {}};
    c.queries.push_back({c.name, {1.0, 0.0, 0.0}, {1.0, 0.0, M_PI}});
    cases.push_back(c);
  }
  for (const char* name : {"Berlin_0_256", "Boston_2_512"})
  {
    const std::string base = std::string(RTA_BENCH_MAPS_DIR) + "/" + name + ".map";
    MapCase c{std::string(name) + " @0.1 m", planning::loadMovingAiMap(base, STREET_RESOLUTION_M), {}};
    const FootprintChecker checker(c.grid, vehicle);
    c.queries = pickScenarios(c.grid, checker, planning::loadMovingAiScenarios(base + ".scen"), c.name);
    cases.push_back(c);
  }

  const std::vector<Method> methods{Method::SixAtomic, Method::SevenAtomic, Method::Smooth,
                                    Method::Lattice,   Method::ReedsShepp,  Method::Auto};
  std::map<std::string, std::vector<Outcome>> outcomes;  // key: method name
  std::vector<Bound> bounds;                             // per scenario
  std::vector<double> mask_ms;                           // per map
  for (const auto& c : cases)
  {
    planning::PlannerConfig hconfig;
    hconfig.robot_radius_m = vehicle.footprint_half_width_m;
    planning::CellDecompositionPlanner holonomic(hconfig);
    holonomic.setMap(c.grid);
    ManeuverPlanner planner(vehicle, ManeuverPlannerConfig{});
    planner.setMap(c.grid);
    const auto m0 = Clock::now();
    PoseSpaceBound bound(planner.checker(), vehicle);
    mask_ms.push_back(ms(Clock::now() - m0));
    for (const auto& q : c.queries)
    {
      const auto h0 = Clock::now();
      const auto paths = holonomicPaths(holonomic, vehicle, q.start, q.goal);
      const double holonomic_ms = ms(Clock::now() - h0);
      bounds.push_back(boundOf(bound, planner.checker(), vehicle, q.start, q.goal));
      const double lower = bounds.back().lower.reeds_shepp_m;
      for (Method m : methods)
      {
        const auto r = planner.plan(m, q.start, q.goal, paths);
        Outcome o;
        o.success = r.error == PlanError::Ok;
        o.time_ms = 1e3 * r.metrics.planning_time_s + holonomic_ms;
        o.length_m = o.success ? r.path.lengthM() : 0.0;
        o.length_ratio = o.success ? r.path.lengthM() / lower : 0.0;
        o.cusps = r.path.cusps();
        outcomes[toString(m)].push_back(o);
        if (m == Method::Auto && !o.success)
          std::cerr << q.map << " (" << q.start.x_m << ", " << q.start.y_m << ") -> (" << q.goal.x_m << ", "
                    << q.goal.y_m << "): auto failed: " << r.message << "\n";
      }
      const FootprintChecker& checker = planner.checker();
      outcomes["ompl_rrt_star"].push_back(with_ompl ? runOmpl(false, checker, vehicle, q) : Outcome{});
      outcomes["ompl_bit_star"].push_back(with_ompl ? runOmpl(true, checker, vehicle, q) : Outcome{});
      const Bound& b = bounds.back();
      auto describe = [&](const Outcome& o) {
        std::ostringstream d;
        if (o.success)
          d << "ok, " << o.length_ratio << " x Reeds-Shepp, " << o.length_m / b.lower.length_m << " x bound, "
            << o.cusps << " cusps";
        else
          d << "fail";
        return d.str();
      };
      std::cerr << q.map << " (" << q.start.x_m << ", " << q.start.y_m << ") -> (" << q.goal.x_m << ", " << q.goal.y_m
                << "): direct curve " << (b.direct_blocked ? "blocked" : "free") << ", bound "
                << b.lower.length_m / b.lower.reeds_shepp_m << " x Reeds-Shepp; auto "
                << describe(outcomes["auto"].back()) << "; smooth " << describe(outcomes["smooth"].back())
                << "; lattice " << describe(outcomes["lattice"].back()) << "; BIT* "
                << describe(outcomes["ompl_bit_star"].back()) << "\n";
    }
  }

  nlohmann::json results = nlohmann::json::array();
  auto values = [](const std::vector<Outcome>& v, auto field, bool only_success) {
    std::vector<double> x;
    for (const auto& o : v)
      if (!only_success || o.success)
        x.push_back(field(o));
    return x;
  };
  const auto& bit = outcomes["ompl_bit_star"];
  const double bit_solved = static_cast<double>(values(
                                                    bit, [](const Outcome&) { return 1.0; }, true)
                                                    .size());
  // A count as a figure: min = median = max.
  auto count = [](int n) { return bench::Stats{double(n), double(n), double(n)}; };
  const std::string where =
      "Berlin_0_256 + Boston_2_512 (0.1 m per cell, " + std::to_string(SCENARIOS_PER_MAP) +
      " Moving AI scenarios each, start and goal heading = start->goal direction) + corridor_turn "
      "U-turn (0.05 m)";
  for (const auto& [name, v] : outcomes)
  {
    const auto times = values(
        v, [](const Outcome& o) { return o.time_ms; }, false);
    const auto ratios = values(
        v, [](const Outcome& o) { return o.length_ratio; }, true);
    const auto cusps = values(
        v, [](const Outcome& o) { return double(o.cusps); }, true);
    int solved = 0;
    for (const auto& o : v)
      solved += o.success;
    const double bit_time = median(values(
        bit, [](const Outcome& o) { return o.time_ms; }, false));
    const bool is_ompl = name.rfind("ompl", 0) == 0;
    results.push_back(bench::entry(name + ": planning time", "ms", times,
                                   "OMPL BIT* (Reeds-Shepp space, same footprint check, 2 s budget), median time",
                                   bit_time, is_ompl ? "reference" : "a fraction of BIT*'s time",
                                   where + (is_ompl ? "" : "; includes the holonomic planner")));
    results.push_back(bench::entry(name + ": solved", "scenarios", count(solved), v.size(), "OMPL BIT* solved",
                                   bit_solved, "auto solves every scenario BIT* solves",
                                   "success rate = ratio; collision-free under the full footprint"));
    results.back()["ratio"] = double(solved) / std::max<std::size_t>(1, v.size());
    results.push_back(bench::entry(name + ": length / Reeds-Shepp lower bound", "ratio", ratios,
                                   "OMPL BIT* length ratio (solved scenarios)",
                                   median(values(
                                       bit, [](const Outcome& o) { return o.length_ratio; }, true)),
                                   "", "solved scenarios only"));
    // A ratio of cusp counts says nothing (0 / 2 = 0 / 13): no ratio.
    results.push_back(bench::entry(name + ": cusps", "cusps", cusps, "OMPL BIT* cusps (solved scenarios)",
                                   median(values(
                                       bit, [](const Outcome& o) { return double(o.cusps); }, true)),
                                   name == "auto" ? "no more cusps than BIT*" : "", "solved scenarios only"));
    results.back()["ratio"] = 0.0;
  }

  // Scenario by scenario against BIT*: what auto must never miss, and its cusps and length where
  // both solve (the Reeds-Shepp lower bound ignores obstacles, so detours around blocks keep
  // every planner well above it).
  {
    const auto& au = outcomes["auto"];
    int missed = 0, more_cusps = 0, both = 0, longer = 0;
    double worst_length_vs_bit = 0.0;
    for (std::size_t i = 0; i < au.size(); ++i)
    {
      missed += bit[i].success && !au[i].success;
      if (bit[i].success && au[i].success)
      {
        ++both;
        more_cusps += au[i].cusps > bit[i].cusps;
        longer += au[i].length_ratio > bit[i].length_ratio;
        worst_length_vs_bit = std::max(worst_length_vs_bit, au[i].length_ratio / bit[i].length_ratio);
      }
    }
    results.push_back(bench::entry("auto vs BIT*: scenarios BIT* solved and auto did not", "scenarios", count(missed),
                                   au.size(), "scenarios BIT* solved", bit_solved, "0", where));
    results.back()["ratio"] = 0.0;
    results.push_back(bench::entry("auto vs BIT*: scenarios where auto has more cusps", "scenarios", count(more_cusps),
                                   both, "scenarios both solved", both, "0", where));
    results.push_back(bench::entry("auto vs BIT*: scenarios where auto's path is longer", "scenarios", count(longer),
                                   both, "scenarios both solved", both,
                                   "(none; the length target is against the lower bound)",
                                   "worst auto length / BIT* length " + std::to_string(worst_length_vs_bit)));
  }

  // Issue 21's target for smooth (Jiang et al.): no more cusps than lattice where both solve.
  {
    const auto &sm = outcomes["smooth"], &la = outcomes["lattice"];
    int more_cusps = 0, both = 0;
    for (std::size_t i = 0; i < sm.size(); ++i)
      if (sm[i].success && la[i].success)
      {
        ++both;
        more_cusps += sm[i].cusps > la[i].cusps;
      }
    results.push_back(bench::entry("smooth vs lattice: scenarios where smooth has more cusps", "scenarios",
                                   count(more_cusps), both, "scenarios both solved", both, "0",
                                   std::string(more_cusps == 0 ? "target met; " : "target NOT met; ") + where));
  }

  // Where the Reeds-Shepp curve is blocked, the detour is forced: the length against the
  // obstacle-aware lower bound (docs/maneuvers.md, "Lower bound"), and how far that bound lies
  // above the Reeds-Shepp distance, which no path can come within.
  {
    std::vector<double> auto_ratio, bit_ratio, bound_vs_rs, bound_ms;
    int out_of_reach = 0, blocked = 0;
    for (std::size_t i = 0; i < bounds.size(); ++i)
    {
      bound_ms.push_back(bounds[i].time_ms);
      if (!bounds[i].direct_blocked)
        continue;
      ++blocked;
      const double lb = bounds[i].lower.length_m;
      bound_vs_rs.push_back(lb / bounds[i].lower.reeds_shepp_m);
      out_of_reach += bound_vs_rs.back() > 1.1;
      if (outcomes["auto"][i].success)
        auto_ratio.push_back(outcomes["auto"][i].length_m / lb);
      if (outcomes["ompl_bit_star"][i].success)
        bit_ratio.push_back(outcomes["ompl_bit_star"][i].length_m / lb);
    }
    const std::string note = std::to_string(blocked) + " of " + std::to_string(bounds.size()) +
                             " scenarios have the direct curve blocked; " + where;
    results.push_back(bench::entry("auto: length / obstacle-aware lower bound, direct curve blocked", "ratio",
                                   auto_ratio, "OMPL BIT* length / the same bound (median)",
                                   bit_ratio.empty() ? 0.0 : median(bit_ratio),
                                   "<= 1.1 where the direct curve is blocked", note));
    results.push_back(bench::entry("ompl_bit_star: length / obstacle-aware lower bound, direct curve blocked", "ratio",
                                   bit_ratio, "OMPL BIT* length / the same bound (median)",
                                   bit_ratio.empty() ? 0.0 : median(bit_ratio), "", note));
    results.push_back(bench::entry(
        "obstacle-aware lower bound / Reeds-Shepp distance, direct curve blocked", "ratio", bound_vs_rs,
        "Reeds-Shepp distance", 1.0, "",
        "in " + std::to_string(out_of_reach) +
            " scenarios the bound exceeds 1.1 x the Reeds-Shepp distance: no path can be within 1.1 x of it there"));
    results.push_back(bench::entry("obstacle-aware lower bound: computation time", "ms", bound_ms,
                                   "auto: planning time (median)",
                                   median(values(
                                       outcomes["auto"], [](const Outcome& o) { return o.time_ms; }, false)),
                                   "",
                                   "pose-space bound per scenario (windows flood-filled at 1 cm x 1 deg around the "
                                   "path's bends, kept per map for later scenarios), after the map's heading mask"));
    results.push_back(bench::entry("obstacle-aware lower bound: heading mask, per map", "ms", mask_ms,
                                   "auto: planning time (median)",
                                   median(values(
                                       outcomes["auto"], [](const Outcome& o) { return o.time_ms; }, false)),
                                   "",
                                   "cells where the rectangle fits at no heading (1 cm x 2 deg probes, 0.5 cm x 1 deg "
                                   "where needed), once per map"));
  }

  // Open ground (test/data/maneuvers/open_ground.*, also a test): 20 x 20 m at 0.1 m with 2 % of
  // it in scattered 0.3 m blocks, 16 seeded start / goal pose pairs at least 5 m apart.
  {
    const std::string data = std::string(RTA_SOURCE_DIR) + "/test/data/maneuvers/";
    const common::OccupancyGrid g = planning::loadMapServerMap(data + "open_ground.yaml");
    const auto pairs = loadPosePairs(data + "open_ground_pairs.csv");
    planning::PlannerConfig hconfig;
    hconfig.robot_radius_m = vehicle.footprint_half_width_m;
    planning::CellDecompositionPlanner holonomic(hconfig);
    holonomic.setMap(g);
    ManeuverPlanner planner(vehicle, ManeuverPlannerConfig{});
    planner.setMap(g);
    PoseSpaceBound bound(planner.checker(), vehicle);
    std::map<Method, std::vector<double>> ratios;
    std::vector<double> auto_vs_bound;  // direct curve blocked only
    int blocked = 0;
    for (const auto& [start, goal] : pairs)
    {
      const Bound b = boundOf(bound, planner.checker(), vehicle, start, goal);
      blocked += b.direct_blocked;
      const auto paths = holonomicPaths(holonomic, vehicle, start, goal);
      const double lower = b.lower.reeds_shepp_m;
      for (Method m : {Method::Smooth, Method::Lattice, Method::Auto})
      {
        const auto r = planner.plan(m, start, goal, paths);
        ratios[m].push_back(r.error == PlanError::Ok ? r.path.lengthM() / lower : 0.0);
        if (m == Method::Auto && b.direct_blocked)
          auto_vs_bound.push_back(r.error == PlanError::Ok ? r.path.lengthM() / b.lower.length_m : 0.0);
        std::cerr << "open ground (" << start.x_m << ", " << start.y_m << ", " << start.yaw_rad << ") -> (" << goal.x_m
                  << ", " << goal.y_m << ", " << goal.yaw_rad << "): " << toString(m) << " " << ratios[m].back()
                  << " x lower bound, " << r.path.cusps() << " cusps: " << r.message << "\n";
      }
    }
    for (const auto& [m, v] : ratios)
    {
      const int solved = static_cast<int>(std::count_if(v.begin(), v.end(), [](double r) { return r > 0.0; }));
      // smooth's target (issue 21) on the median, and only with every pair solved (a failure
      // counts as 0 and would lower the median).
      const bool met = solved == static_cast<int>(v.size()) && bench::stats(v).median <= 1.3;
      const std::string verdict = m != Method::Smooth ? "" : met ? "target met; " : "target NOT met; ";
      results.push_back(bench::entry(
          std::string(toString(m)) + ": length / Reeds-Shepp lower bound, open ground", "ratio", v,
          "Reeds-Shepp lower bound (obstacle-free shortest path)", 1.0,
          m == Method::Smooth ? "<= 1.3 on open maps" : "",
          verdict + "20 x 20 m at 0.1 m, 2 % in scattered 0.3 m blocks, " + std::to_string(pairs.size()) +
              " random pose pairs >= 5 m apart (test/data/maneuvers/open_ground*); solved " + std::to_string(solved) +
              ", direct curve blocked in " + std::to_string(blocked) + " (a failure counts as 0)"));
    }
    results.push_back(bench::entry("auto: length / obstacle-aware lower bound, open ground, direct curve blocked",
                                   "ratio", auto_vs_bound, "obstacle-aware lower bound", 1.0,
                                   "<= 1.1 where the direct curve is blocked",
                                   "the " + std::to_string(blocked) +
                                       " open ground pairs whose Reeds-Shepp curve "
                                       "is blocked (a failure counts as 0)"));
  }

  // 8 x 8 m at 1 cm: customiser time for a U-shaped route, with and without the holonomic planner.
  {
    common::OccupancyGrid g;
    g.frame_id = "map";
    g.resolution_m = 0.01;
    g.width = g.height = 800;
    g.data.assign(800 * 800, common::OccupancyGrid::FREE);
    for (int cy = 0; cy < 520; ++cy)
      for (int cx = 380; cx < 420; ++cx)
        g.at(cx, cy) = common::OccupancyGrid::LETHAL;  // a wall from the bottom to y = 5.2 m
    planning::PlannerConfig hconfig;
    hconfig.robot_radius_m = vehicle.footprint_half_width_m;
    planning::CellDecompositionPlanner holonomic(hconfig);
    holonomic.setMap(g);
    ManeuverPlanner planner(vehicle, ManeuverPlannerConfig{});
    const auto s0 = Clock::now();
    planner.setMap(g);
    const double set_map_ms = ms(Clock::now() - s0);
    const Pose2 start{2.0, 1.5, M_PI / 2}, goal{6.0, 1.5, -M_PI / 2};
    for (Method m : {Method::Smooth, Method::Lattice, Method::Auto})
    {
      std::vector<double> t;
      bool ok = true;
      for (int rep = 0; rep < 5; ++rep)
      {
        const auto t0 = Clock::now();
        const auto paths = holonomicPaths(holonomic, vehicle, start, goal);
        ok = ok && planner.plan(m, start, goal, paths).error == PlanError::Ok;
        t.push_back(ms(Clock::now() - t0));
      }
      results.push_back(bench::entry(
          std::string(toString(m)) + ": 8 x 8 m map at 1 cm, U-turn around a wall", "ms", t,
          "FootprintChecker construction (distance transform) on the same map", set_map_ms, "<= 50 ms",
          std::string(ok ? "solved" : "NOT solved") + "; holonomic query + customiser, map preprocessing excluded"));
    }
  }

  return bench::writeResults("maneuvers", results, cli->output) ? 0 : 1;
}
