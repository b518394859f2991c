#include "lattice_search.h"

#include <cmath>
#include <functional>
#include <queue>
#include <unordered_map>
#include <vector>

#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
std::optional<Path> latticeSearch(const PlanningContext& ctx, const Pose2& qa, const Pose2& qb, int max_expansions,
                                  double bound)
{
  const VehicleModel& vehicle = ctx.vehicle;
  const FootprintChecker& checker = ctx.checker;
  const auto& g = checker.grid();
  const double step = std::max(0.1, 1.5 * g.resolution_m);
  const double cell = std::max(0.05, g.resolution_m);
  constexpr int HEADINGS = 72;
  const double k = vehicle.maxCurvature1pm();
  struct Node
  {
    Pose2 pose;
    int parent;
    double curvature, distance;  // primitive from the parent
    double cost;
    bool exact;  // queued with the Reeds-Shepp heuristic (else with the straight-line distance)
  };
  std::vector<Node> nodes{{qa, -1, 0.0, 0.0, 0.0, true}};
  auto key = [&](const Pose2& p) {
    const long ix = std::lround(p.x_m / cell), iy = std::lround(p.y_m / cell);
    const long it = std::lround(wrapAngle(p.yaw_rad) / (2 * M_PI / HEADINGS)) % HEADINGS;
    return (ix * 100003L + iy) * 101L + it;
  };
  auto heuristic = [&](const Pose2& p) { return reedsSheppDistance(p, qb, vehicle.min_radius_m); };
  std::unordered_map<long, double> best{{key(qa), 0.0}};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  open.push({heuristic(qa), 0});
  for (int expansions = 0; !open.empty() && expansions < max_expansions;)
  {
    if (open.top().first >= bound)
      break;
    const int n = open.top().second;
    open.pop();
    // Children are queued with the straight-line distance, never above the Reeds-Shepp distance.
    // The exact heuristic is computed when one reaches the top, and it queues again if that puts
    // it behind another: most children are never expanded and never cost a Reeds-Shepp solution.
    if (!nodes[n].exact)
    {
      nodes[n].exact = true;
      const double f = nodes[n].cost + heuristic(nodes[n].pose);
      if (f >= bound)
        continue;
      if (!open.empty() && f > open.top().first)
      {
        open.push({f, n});
        continue;
      }
    }
    ++expansions;
    const Node cur = nodes[n];
    Path shot = reedsSheppPath(vehicle, cur.pose, qb, vehicle.min_radius_m);
    if (checker.pathFree(shot))
    {
      std::vector<int> chain;
      for (int i = n; i > 0; i = nodes[i].parent)
        chain.push_back(i);
      PathBuilder b(qa, vehicle.wheelbase_m);
      for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        b.drive(nodes[*it].curvature, nodes[*it].distance);
      return b.append(shot).path();
    }
    for (double gear : {1.0, -1.0})
      for (double curvature : {k, 0.0, -k})
      {
        Path prim = PathBuilder(cur.pose, vehicle.wheelbase_m).drive(curvature, gear * step).path();
        const Pose2 end = prim.endPose();
        // Gear changes cost extra, so the search prefers few cusps.
        const bool cusp = cur.parent >= 0 && (cur.distance > 0) != (gear > 0);
        const double cost = cur.cost + step + (cusp ? vehicle.limits.cusp_penalty_m : 0.0);
        const long id = key(end);
        const auto found = best.find(id);
        if ((found != best.end() && found->second <= cost) || !checker.pathFree(prim))
          continue;
        best[id] = cost;
        nodes.push_back({end, n, curvature, gear * step, cost, false});
        const double f = cost + std::hypot(qb.x_m - end.x_m, qb.y_m - end.y_m);
        if (f < bound)
          open.push({f, static_cast<int>(nodes.size()) - 1});
      }
  }
  return std::nullopt;
}
}  // namespace rover_turn_assist::maneuvers
