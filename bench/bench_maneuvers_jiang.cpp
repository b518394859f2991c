// Jiang et al.'s smooth construction (maneuvers/jiang_smooth.h, issue 21) beside today's
// search-based smooth ("lattice" once issue 21 renames it) and auto, on the queries of
// bench_maneuvers: corridor_turn U-turn, Moving AI scenarios on the shared street maps, open ground.
// OMPL's figures on the same queries are bench_maneuvers' (its 2 s budgets are not repeated here).
#include <chrono>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/jiang_smooth.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/pose_pairs.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

#include "bench_stats.h"
#include "maneuver_scenarios.h"

using namespace rover_turn_assist::maneuvers;
using namespace rover_turn_assist;
using Clock = std::chrono::steady_clock;

namespace
{
const char* const NAMES[] = {"jiang", "lattice", "auto"};

struct Outcome
{
  bool success = false;
  double time_ms = 0.0;
  double ratio = 0.0;  // length / Reeds-Shepp distance
  int cusps = 0;
};

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// The three methods on one query; the holonomic planner's time counts for each.
std::vector<Outcome> runQuery(const VehicleModel& v, const ManeuverPlanner& planner,
                              planning::CellDecompositionPlanner& holonomic, const bench::ManeuverQuery& q)
{
  const auto h0 = Clock::now();
  const auto paths = bench::customiserHolonomicPaths(holonomic, v, q.start, q.goal);
  const double holonomic_ms = ms(Clock::now() - h0);
  const double rs = reedsSheppDistance(q.start, q.goal, v.min_radius_m);
  std::vector<Outcome> out;
  {
    const auto t0 = Clock::now();
    const auto r = jiangSmoothAlternatives(v, planner.checker(), q.start, q.goal, paths);
    out.push_back({r.ok, ms(Clock::now() - t0) + holonomic_ms, r.ok ? r.path.lengthM() / rs : 0.0, r.path.cusps()});
    std::cerr << q.map << " (" << q.start.x_m << ", " << q.start.y_m << ", " << q.start.yaw_rad << ") -> ("
              << q.goal.x_m << ", " << q.goal.y_m << ", " << q.goal.yaw_rad << "): " << r.message << "\n";
  }
  for (Method m : {Method::Smooth, Method::Auto})
  {
    const auto r = planner.plan(m, q.start, q.goal, paths);
    const bool ok = r.error == ManeuverError::Ok;
    out.push_back({ok, 1e3 * r.metrics.planning_time_s + holonomic_ms, ok ? r.path.lengthM() / rs : 0.0,
                   r.path.cusps()});
  }
  std::cerr << "   jiang / lattice / auto: ";
  for (const auto& o : out)
    std::cerr << (o.success ? std::to_string(o.ratio).substr(0, 5) + " x RS, " + std::to_string(o.cusps) + " cusps" : "fail")
              << " | ";
  std::cerr << "\n";
  return out;
}

std::vector<double> field(const std::vector<Outcome>& v, double (*f)(const Outcome&), bool only_success)
{
  std::vector<double> x;
  for (const auto& o : v)
    if (!only_success || o.success)
      x.push_back(f(o));
  return x;
}
}  // namespace

int main(int argc, char** argv)
{
  const auto cli = bench::parseArgs(argc, argv, "maneuvers_jiang");
  if (!cli)
    return 2;
  const VehicleModel vehicle = makeVehicleModel(
      common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf"),
      loadVehicleLimits(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml"));
  const std::string data = std::string(RTA_SOURCE_DIR) + "/test/data/maneuvers/";

  auto cases = bench::streetCases(vehicle, RTA_SOURCE_DIR, RTA_BENCH_MAPS_DIR);
  {
    bench::ManeuverCase c{"open ground @0.1 m", planning::loadMapServerMap(data + "open_ground.yaml"), {}};
    for (const auto& [start, goal] : loadPosePairs(data + "open_ground_pairs.csv"))
      c.queries.push_back({c.name, start, goal});
    cases.push_back(c);
  }

  std::map<std::string, std::vector<Outcome>> streets, open;  // key: method name
  int more_cusps = 0, both = 0;
  for (const auto& c : cases)
  {
    auto holonomic = bench::holonomicPlanner(vehicle, c.grid);
    ManeuverPlanner planner(vehicle, ManeuverPlannerConfig{});
    planner.setMap(c.grid);
    const bool is_open = c.name.rfind("open", 0) == 0;
    for (const auto& q : c.queries)
    {
      const auto o = runQuery(vehicle, planner, *holonomic, q);
      for (std::size_t m = 0; m < o.size(); ++m)
        (is_open ? open : streets)[NAMES[m]].push_back(o[m]);
      if (!is_open && o[0].success && o[1].success)
      {
        ++both;
        more_cusps += o[0].cusps > o[1].cusps;
      }
    }
  }

  nlohmann::json results = nlohmann::json::array();
  const std::string where = "corridor_turn U-turn (0.05 m) + Berlin_0_256 + Boston_2_512 (0.1 m per cell, " +
                            std::to_string(bench::STREET_SCENARIOS_PER_MAP) + " Moving AI scenarios each, as bench_maneuvers)";
  const auto& lattice = streets["lattice"];
  for (const char* name : NAMES)
  {
    const auto& v = streets[name];
    const auto solved = field(v, [](const Outcome&) { return 1.0; }, true).size();
    const double lattice_solved = static_cast<double>(field(lattice, [](const Outcome&) { return 1.0; }, true).size());
    results.push_back(bench::entry(std::string(name) + ": solved", "scenarios",
                                   bench::Stats{double(solved), double(solved), double(solved)}, v.size(),
                                   "lattice (today's smooth) solved", lattice_solved, "", where));
    results.push_back(bench::entry(std::string(name) + ": planning time", "ms",
                                   field(v, [](const Outcome& o) { return o.time_ms; }, false),
                                   "lattice, median time", bench::stats(field(lattice, [](const Outcome& o) {
                                     return o.time_ms;
                                   }, false)).median, "", where + "; includes the holonomic planner"));
    results.push_back(bench::entry(std::string(name) + ": length / Reeds-Shepp distance", "ratio",
                                   field(v, [](const Outcome& o) { return o.ratio; }, true), "lattice, median ratio",
                                   bench::stats(field(lattice, [](const Outcome& o) { return o.ratio; }, true)).median,
                                   "", "solved scenarios only"));
    results.push_back(bench::entry(std::string(name) + ": cusps", "cusps",
                                   field(v, [](const Outcome& o) { return double(o.cusps); }, true),
                                   "lattice, median cusps",
                                   bench::stats(field(lattice, [](const Outcome& o) { return double(o.cusps); }, true)).median,
                                   "", "solved scenarios only"));
    results.back()["ratio"] = 0.0;  // a ratio of cusp counts says nothing
    const auto& g = open[name];
    results.push_back(bench::entry(std::string(name) + ": length / Reeds-Shepp distance, open ground", "ratio",
                                   field(g, [](const Outcome& o) { return o.ratio; }, false),
                                   "Reeds-Shepp distance (obstacle-free shortest path)", 1.0,
                                   std::string(name) == "jiang" ? "<= 1.3" : "",
                                   "test/data/maneuvers/open_ground* (20 x 20 m at 0.1 m, 2 % in 0.3 m blocks), " +
                                       std::to_string(g.size()) + " pose pairs; solved " +
                                       std::to_string(field(g, [](const Outcome&) { return 1.0; }, true).size()) +
                                       " (a failure counts as 0)"));
  }
  results.push_back(bench::entry("jiang: scenarios with more cusps than lattice", "scenarios",
                                 bench::Stats{double(more_cusps), double(more_cusps), double(more_cusps)},
                                 static_cast<std::size_t>(both), "scenarios both solve", double(both), "0",
                                 where));
  return bench::writeResults("maneuvers", results, cli->output) ? 0 : 1;
}
