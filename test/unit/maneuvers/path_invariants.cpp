#include "path_invariants.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/lower_bound.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers::test
{
VehicleModel roverModel()
{
  const auto geometry = common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  return makeVehicleModel(geometry, loadVehicleLimits(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml"));
}

common::OccupancyGrid freeGrid(double width_m, double height_m, double resolution_m)
{
  common::OccupancyGrid g;
  g.resolution_m = resolution_m;
  g.width = static_cast<int>(std::lround(width_m / resolution_m));
  g.height = static_cast<int>(std::lround(height_m / resolution_m));
  g.data.assign(static_cast<std::size_t>(g.width) * g.height, common::OccupancyGrid::FREE);
  return g;
}

void fillRect(common::OccupancyGrid& g, double x0_m, double y0_m, double x1_m, double y1_m)
{
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      if (x >= x0_m && x <= x1_m && y >= y0_m && y <= y1_m)
        g.at(cx, cy) = common::OccupancyGrid::LETHAL;
    }
}

common::OccupancyGrid corridorGrid()
{
  // config/scenes/corridor_turn.yaml: inner wall faces at y = +-0.65 m, closed end at x = 3.0 m,
  // open end at x = -2.0 m (the map border, so the rover cannot leave the corridor).
  common::OccupancyGrid g = freeGrid(5.1, 1.5, 0.05);
  g.frame_id = "map";
  g.origin_x_m = -2.0;
  g.origin_y_m = -0.75;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (cy < 2 || cy >= 28 || cx >= 100)
        g.at(cx, cy) = common::OccupancyGrid::LETHAL;
  return g;
}

Pose2 corridorStart() { return {1.0, 0.0, 0.0}; }

namespace
{
struct P
{
  double x, y;
};

// Sutherland-Hodgman: clip a convex polygon by the half-plane a*x + b*y <= c.
std::vector<P> clip(const std::vector<P>& poly, double a, double b, double c)
{
  std::vector<P> out;
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const P& p = poly[i];
    const P& q = poly[(i + 1) % poly.size()];
    const double fp = a * p.x + b * p.y - c, fq = a * q.x + b * q.y - c;
    if (fp <= 0)
      out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0))
    {
      const double t = fp / (fp - fq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

double area(const std::vector<P>& poly)
{
  double s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const P& p = poly[i];
    const P& q = poly[(i + 1) % poly.size()];
    s += p.x * q.y - q.x * p.y;
  }
  return 0.5 * std::abs(s);
}
}  // namespace

bool footprintTouchesObstacle(const common::OccupancyGrid& grid, const VehicleModel& v, const Pose2& pose)
{
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  std::vector<P> rect;
  for (auto [lx, ly] : {std::pair{v.footprint_min_x_m, -v.footprint_half_width_m},
                        std::pair{v.footprint_max_x_m, -v.footprint_half_width_m},
                        std::pair{v.footprint_max_x_m, v.footprint_half_width_m},
                        std::pair{v.footprint_min_x_m, v.footprint_half_width_m}})
    rect.push_back({pose.x_m + lx * c - ly * s, pose.y_m + lx * s + ly * c});
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  for (const P& p : rect)
  {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double r = grid.resolution_m;
  const int cx0 = static_cast<int>(std::floor((x0 - grid.origin_x_m) / r)) - 1;
  const int cx1 = static_cast<int>(std::floor((x1 - grid.origin_x_m) / r)) + 1;
  const int cy0 = static_cast<int>(std::floor((y0 - grid.origin_y_m) / r)) - 1;
  const int cy1 = static_cast<int>(std::floor((y1 - grid.origin_y_m) / r)) + 1;
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
    {
      const bool blocked = !grid.inside(cx, cy) || grid.at(cx, cy) < 0 || grid.at(cx, cy) >= 50;
      if (!blocked)
        continue;
      const double ax = grid.origin_x_m + cx * r, ay = grid.origin_y_m + cy * r;
      auto piece = clip(clip(clip(clip(rect, 1, 0, ax + r), -1, 0, -ax), 0, 1, ay + r), 0, -1, -ay);
      // Touching along an edge has zero area; overlap of the interiors is a collision.
      if (piece.size() >= 3 && area(piece) > 1e-10)
        return true;
    }
  return false;
}

std::string pathViolation(const Path& path, const Pose2& start, const Pose2& goal, const common::OccupancyGrid& grid,
                          const VehicleModel& v)
{
  std::ostringstream m;
  const double pos_tol = 0.01, yaw_tol = 0.5 * M_PI / 180.0;
  auto near = [&](const Pose2& a, const Pose2& b) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) <= pos_tol && std::abs(wrapAngle(a.yaw_rad - b.yaw_rad)) <= yaw_tol;
  };
  if (path.empty())
    return near(start, goal) ? "" : "empty path";
  if (!near(path.startPose(), start))
    return "does not start at the start pose";
  if (!near(path.endPose(), goal))
  {
    const Pose2 e = path.endPose();
    m << "ends at (" << e.x_m << ", " << e.y_m << ", " << e.yaw_rad << ") instead of the goal";
    return m.str();
  }
  for (std::size_t i = 0; i < path.segments.size(); ++i)
  {
    const Segment& s = path.segments[i];
    if (!(s.length_m >= 0.0) || (s.direction != 1 && s.direction != -1))
      return "segment " + std::to_string(i) + " has a negative length or a bad direction";
    if (std::abs(s.curvature_1pm) > 1.0 / v.min_radius_m * (1 + 1e-9))
      return "segment " + std::to_string(i) + " exceeds the curvature bound";
    if (std::abs(std::tan(s.steering_rad) / v.wheelbase_m - s.curvature_1pm) > 1e-9 ||
        std::abs(s.steering_rad) > v.max_steering_rad + 1e-9)
      return "segment " + std::to_string(i) + " steering does not match its curvature";
    if ((s.type == SegmentType::Straight) != (s.curvature_1pm == 0.0))
      return "segment " + std::to_string(i) + " type does not match its curvature";
    if (i + 1 < path.segments.size())
    {
      const Pose2 e = segmentEnd(s), n = path.segments[i + 1].start;
      if (std::hypot(e.x_m - n.x_m, e.y_m - n.y_m) > 1e-6 || std::abs(wrapAngle(e.yaw_rad - n.yaw_rad)) > 1e-6)
        return "segments " + std::to_string(i) + " and " + std::to_string(i + 1) + " do not join";
    }
  }
  const double rs = reedsSheppDistance(start, goal, v.min_radius_m);
  if (path.lengthM() < rs - 1e-6)
  {
    m << "length " << path.lengthM() << " m below the Reeds-Shepp distance " << rs << " m";
    return m.str();
  }
  // The obstacle-aware bound is for the exact start and goal; the path's ends may be 1 mm off.
  const double bound = pathLengthLowerBound(FootprintChecker(grid, v), v, start, goal).length_m;
  if (path.lengthM() < bound - 2e-3)
  {
    m << "length " << path.lengthM() << " m below the obstacle-aware lower bound " << bound << " m";
    return m.str();
  }
  for (const auto& sample : samplePath(path, std::min(0.02, 0.5 * grid.resolution_m)))
    if (footprintTouchesObstacle(grid, v, sample.pose))
    {
      m << "footprint collides at (" << sample.pose.x_m << ", " << sample.pose.y_m << ", " << sample.pose.yaw_rad
        << ")";
      return m.str();
    }
  return "";
}

std::string autoPathNoShorterThan(const ManeuverPlanner& planner, const common::OccupancyGrid& grid, const Pose2& start,
                                  const Pose2& goal, const Waypoints& holonomic, double bound_m)
{
  const auto r = planner.plan(Method::Auto, start, goal, {holonomic});
  if (r.error != PlanError::Ok)
    return "no path: " + r.message;
  const std::string violation = pathViolation(r.path, start, goal, grid, planner.vehicle());
  if (!violation.empty())
    return violation;
  if (r.path.lengthM() < bound_m)
    return "length " + std::to_string(r.path.lengthM()) + " m below the bound " + std::to_string(bound_m) + " m";
  return "";
}
}  // namespace rover_turn_assist::maneuvers::test
