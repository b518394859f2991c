#include "planning_context.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rover_turn_assist::maneuvers
{
namespace
{
// How far from a waypoint a turn on the spot may move, and how many places are tried.
constexpr double TURN_SEARCH_M = 1.5;
constexpr std::size_t MAX_TURN_POINTS = 12;
}  // namespace

std::vector<Point2> PlanningContext::turnPoints(const Point2& p, std::optional<double> line_yaw) const
{
  const double res = checker.grid().resolution_m;
  const double step = std::max(res, 0.05);
  const double swing =
      std::hypot(std::max(vehicle.footprint_max_x_m, -vehicle.footprint_min_x_m), vehicle.footprint_half_width_m) +
      0.5 * res;
  std::vector<std::pair<double, Point2>> found;
  auto consider = [&](double x, double y) {
    const double d = std::hypot(x - p.x_m, y - p.y_m);
    if (d > SAME_POINT_M && d <= TURN_SEARCH_M && checker.obstacleDistanceM(x, y) >= swing)
      found.push_back({d, {x, y}});
  };
  const int n = static_cast<int>(TURN_SEARCH_M / step);
  if (line_yaw)
    for (int i = -n; i <= n; ++i)
      consider(p.x_m + i * step * std::cos(*line_yaw), p.y_m + i * step * std::sin(*line_yaw));
  else
    for (int iy = -n; iy <= n; ++iy)
      for (int ix = -n; ix <= n; ++ix)
        consider(p.x_m + ix * step, p.y_m + iy * step);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Point2> out{p};
  for (std::size_t i = 0; i < found.size() && out.size() < MAX_TURN_POINTS; ++i)
    out.push_back(found[i].second);
  return out;
}

std::vector<Point2> legPoints(const Pose2& start, const Pose2& goal, const Waypoints& wp)
{
  std::vector<Point2> pts{{start.x_m, start.y_m}};
  for (std::size_t i = 1; i + 1 < wp.size(); ++i)
    if (std::hypot(wp[i].x_m - pts.back().x_m, wp[i].y_m - pts.back().y_m) > SAME_POINT_M)
      pts.push_back(wp[i]);
  const Point2 g{goal.x_m, goal.y_m};
  if (pts.size() > 1 && std::hypot(g.x_m - pts.back().x_m, g.y_m - pts.back().y_m) <= SAME_POINT_M)
    pts.back() = g;
  else
    pts.push_back(g);
  return pts;
}

std::vector<Pose2> configurations(const Pose2& start, const Pose2& goal, const std::vector<Point2>& pts)
{
  std::vector<Pose2> q{start};
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
  {
    const double in = std::atan2(pts[i].y_m - pts[i - 1].y_m, pts[i].x_m - pts[i - 1].x_m);
    const double out = std::atan2(pts[i + 1].y_m - pts[i].y_m, pts[i + 1].x_m - pts[i].x_m);
    q.push_back({pts[i].x_m, pts[i].y_m, wrapAngle(in + 0.5 * wrapAngle(out - in))});
  }
  q.push_back(goal);
  return q;
}
}  // namespace rover_turn_assist::maneuvers
