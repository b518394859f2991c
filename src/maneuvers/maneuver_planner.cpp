#include "rover_turn_assist/maneuvers/maneuver_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_map>
#include <sstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/atomic_maneuvers.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// Waypoints closer than this are one point: a leg that short has no direction.
constexpr double SAME_POINT_M = 1e-3;
// Turn needs the goal on the start position and shift the goal on the start heading; the
// invariant tolerances (1 cm, 0.5 deg) are looser than these.
constexpr double TURN_POSITION_TOL_M = 1e-3;
constexpr double SHIFT_HEADING_TOL_RAD = 1e-3;
// smooth: most distance between consecutive configurations along a leg [m].
constexpr double CONFIG_SPACING_M = 1.0;
// seven_atomic: how far from a waypoint a turn on the spot may move, and how many places are tried.
constexpr double TURN_SEARCH_M = 1.5;
constexpr std::size_t MAX_TURN_POINTS = 12;
// reeds_shepp: lattice search expansions where the direct curve is blocked, at 0.1 m per cell.
constexpr double SEARCH_EXPANSIONS_AT_10CM = 8000.0;

struct MethodName
{
  Method method;
  const char* name;
};
constexpr MethodName METHOD_NAMES[] = {{Method::Turn, "turn"},
                                       {Method::Shift, "shift"},
                                       {Method::SixAtomic, "six_atomic"},
                                       {Method::SevenAtomic, "seven_atomic"},
                                       {Method::Smooth, "smooth"},
                                       {Method::ReedsShepp, "reeds_shepp"},
                                       {Method::Auto, "auto"}};

bool finitePose(const Pose2& p)
{
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

// A candidate or the reason there is none.
struct Attempt
{
  std::optional<Path> path;
  std::string reason;
  Waypoints holonomic;
  std::string detail;  // method-specific note for the result message
};
}  // namespace

const char* toString(Method method)
{
  for (const auto& m : METHOD_NAMES)
    if (m.method == method)
      return m.name;
  return "unknown";
}

bool parseMethod(const std::string& name, Method& method)
{
  for (const auto& m : METHOD_NAMES)
    if (name == m.name)
    {
      method = m.method;
      return true;
    }
  return false;
}

const char* toString(ManeuverError error)
{
  switch (error)
  {
    case ManeuverError::Ok:
      return "ok";
    case ManeuverError::StartInvalid:
      return "start invalid";
    case ManeuverError::GoalInvalid:
      return "goal invalid";
    case ManeuverError::StartInObstacle:
      return "start in obstacle";
    case ManeuverError::GoalInObstacle:
      return "goal in obstacle";
    case ManeuverError::GoalUnknown:
      return "goal unknown";
    case ManeuverError::NoPath:
      return "no path";
    case ManeuverError::NoMap:
      return "no map";
  }
  return "unknown";
}

void validate(const ManeuverPlannerConfig& config)
{
  if (config.checker.lethal_threshold < 1 || config.checker.lethal_threshold > 100)
    throw ConfigError("lethal_threshold must be in 1..100");
  if (config.max_turn_pieces < 1 || config.max_turn_pieces > 64)
    throw ConfigError("max_turn_pieces must be in 1..64");
  if (config.max_subdivision_depth < 0 || config.max_subdivision_depth > 8)
    throw ConfigError("max_subdivision_depth must be in 0..8");
}

struct ManeuverPlanner::Impl
{
  // Copies, so the planner can be moved without leaving dangling references.
  const VehicleModel vehicle;
  const ManeuverPlannerConfig config;
  std::optional<FootprintChecker> checker;

  Impl(const VehicleModel& v, const ManeuverPlannerConfig& c) : vehicle(v), config(c) {}

  // ---- shared pieces ------------------------------------------------------------------------

  // What auto minimises.
  double cost(const Path& p) const { return p.lengthM() + vehicle.limits.cusp_penalty_m * p.cusps(); }

  // A lattice search expansion costs about the footprint's cell count, so search budgets scale
  // with the cell area: (resolution / reference)^2.
  double cellAreaRelativeTo(double reference_resolution_m) const
  {
    const double r = checker->grid().resolution_m / reference_resolution_m;
    return r * r;
  }

  // Turning maneuver to target_yaw at the pose's position: fewest repetitions first, both gears.
  std::optional<Path> rotateTo(const Pose2& pose, double target_yaw) const
  {
    const double delta = wrapAngle(target_yaw - pose.yaw_rad);
    if (std::abs(delta) < 1e-9)
      return Path{};
    for (int pieces = 1; pieces <= config.max_turn_pieces; ++pieces)
      for (bool reverse_arcs : {false, true})
      {
        Path p = turnManeuver(vehicle, pose, delta, pieces, reverse_arcs);
        if (checker->pathFree(p))
          return p;
      }
    return std::nullopt;
  }

  // start, the interior waypoints, goal; coincident points merged (the goal may coincide with the
  // start: then the only leg has zero length).
  static std::vector<Point2d> legPoints(const Pose2& start, const Pose2& goal, const Waypoints& wp)
  {
    std::vector<Point2d> pts{{start.x_m, start.y_m}};
    for (std::size_t i = 1; i + 1 < wp.size(); ++i)
      if (std::hypot(wp[i].x_m - pts.back().x_m, wp[i].y_m - pts.back().y_m) > SAME_POINT_M)
        pts.push_back(wp[i]);
    const Point2d g{goal.x_m, goal.y_m};
    if (pts.size() > 1 && std::hypot(g.x_m - pts.back().x_m, g.y_m - pts.back().y_m) <= SAME_POINT_M)
      pts.back() = g;
    else
      pts.push_back(g);
    return pts;
  }

  // Configurations along the path: start, waypoints heading along the bisector of their legs, goal.
  static std::vector<Pose2> configurations(const Pose2& start, const Pose2& goal, const std::vector<Point2d>& pts)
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

  // ---- methods ------------------------------------------------------------------------------

  Attempt turn(const Pose2& start, const Pose2& goal) const
  {
    Attempt a;
    if (std::hypot(goal.x_m - start.x_m, goal.y_m - start.y_m) > TURN_POSITION_TOL_M)
    {
      a.reason = "turn only changes the heading: the goal must be at the start position";
      return a;
    }
    a.path = rotateTo(start, goal.yaw_rad);
    if (!a.path)
      a.reason = "turn: no free space for up to " + std::to_string(config.max_turn_pieces) + " repetitions";
    return a;
  }

  std::optional<Path> shiftTo(const Pose2& pose, const Point2d& target) const
  {
    const double dx = target.x_m - pose.x_m, dy = target.y_m - pose.y_m;
    const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
    const double forward = dx * c + dy * s, left = -dx * s + dy * c;
    for (bool straight_first : {true, false})
      for (bool reverse_arcs : {false, true})
      {
        Path p = shiftManeuver(vehicle, pose, forward, std::abs(left) < 1e-9 ? 0.0 : left, reverse_arcs, straight_first);
        if (checker->pathFree(p))
          return p;
      }
    return std::nullopt;
  }

  Attempt shift(const Pose2& start, const Pose2& goal) const
  {
    Attempt a;
    if (std::abs(wrapAngle(goal.yaw_rad - start.yaw_rad)) > SHIFT_HEADING_TOL_RAD)
    {
      a.reason = "shift keeps the heading: the goal heading must equal the start heading";
      return a;
    }
    a.path = shiftTo(start, {goal.x_m, goal.y_m});
    if (a.path)
      a.path = PathBuilder(start, vehicle.wheelbase_m).append(*a.path).path();
    else
      a.reason = "shift: every variant collides";
    return a;
  }

  // Heading to drive a leg with: along it or reversed, whichever needs the smaller rotation first.
  static std::vector<double> legHeadings(double yaw, double psi)
  {
    const double back = wrapAngle(psi + M_PI);
    if (std::abs(wrapAngle(psi - yaw)) <= std::abs(wrapAngle(back - yaw)))
      return {psi, back};
    return {back, psi};
  }

  // Where to turn on the spot instead of at p: p itself, then points within TURN_SEARCH_M whose
  // free disc lets the footprint swing round base_link, nearest first. A holonomic corner hugs an
  // obstacle, so the turn usually fits only further into the crossing. With line_yaw the points
  // lie on the line through p along that heading (the rover reaches them without turning).
  std::vector<Point2d> turnPoints(const Point2d& p, std::optional<double> line_yaw) const
  {
    const double res = checker->grid().resolution_m;
    const double step = std::max(res, 0.05);
    const double swing = std::hypot(std::max(vehicle.footprint_max_x_m, -vehicle.footprint_min_x_m),
                                    vehicle.footprint_half_width_m) + 0.5 * res;
    std::vector<std::pair<double, Point2d>> found;
    auto consider = [&](double x, double y) {
      const double d = std::hypot(x - p.x_m, y - p.y_m);
      if (d > SAME_POINT_M && d <= TURN_SEARCH_M && checker->obstacleDistanceM(x, y) >= swing)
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
    std::vector<Point2d> out{p};
    for (std::size_t i = 0; i < found.size() && out.size() < MAX_TURN_POINTS; ++i)
      out.push_back(found[i].second);
    return out;
  }

  // Straight from the pose's position to `to` with the given heading (the gear follows).
  Path straightTo(const Pose2& from, double heading, const Point2d& to) const
  {
    const double dist = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
    const double along = (to.x_m - from.x_m) * std::cos(heading) + (to.y_m - from.y_m) * std::sin(heading);
    return PathBuilder({from.x_m, from.y_m, heading}, vehicle.wheelbase_m).drive(0.0, along >= 0 ? dist : -dist).path();
  }

  // Turn at the pose to face `to` (or its reverse) and drive there; empty if every variant collides.
  std::optional<Path> turnAndDrive(const Pose2& from, const Point2d& to) const
  {
    if (std::hypot(to.x_m - from.x_m, to.y_m - from.y_m) <= SAME_POINT_M)
      return Path{};
    for (double heading : legHeadings(from.yaw_rad, std::atan2(to.y_m - from.y_m, to.x_m - from.x_m)))
    {
      if (!checker->pathFree(straightTo(from, heading, to)))  // cheaper than the turn: test it first
        continue;
      const auto rot = rotateTo(from, heading);
      if (!rot)
        continue;
      Path straight = straightTo(rot->empty() ? from : rot->endPose(), heading, to);
      if (checker->pathFree(straight))
        return PathBuilder(from, vehicle.wheelbase_m).append(*rot).append(straight).path();
    }
    return std::nullopt;
  }

  // Per leg: turn on the spot to face the next turn point, drive straight to it. Turn points are
  // the waypoints or, where a turn does not fit there, roomier points near them (turnPoints); the
  // start and the goal may move along their heading for the same reason.
  Attempt sevenAtomic(const Pose2& start, const Pose2& goal, const Waypoints& wp, double bound) const
  {
    Attempt a;
    const auto pts = legPoints(start, goal, wp);
    // The leg from `from` to a turn point of pts[i]; the last one ends turned to the goal heading
    // and, from a turn point on the goal's line, a straight to the goal.
    auto legTo = [&](const Pose2& from, std::size_t i) -> std::optional<Path> {
      const bool last = i + 1 == pts.size();
      for (const Point2d& next : turnPoints(pts[i], last ? std::optional<double>(goal.yaw_rad) : std::nullopt))
      {
        auto leg = turnAndDrive(from, next);
        if (!leg)
          continue;
        if (!last)
          return leg;
        const Pose2 at = leg->empty() ? from : leg->endPose();
        const auto rot = rotateTo(at, goal.yaw_rad);
        if (!rot)
          continue;
        Path tail = straightTo(rot->empty() ? at : rot->endPose(), goal.yaw_rad, {goal.x_m, goal.y_m});
        if (checker->pathFree(tail))
          return PathBuilder(from, vehicle.wheelbase_m).append(*leg).append(*rot).append(tail).path();
      }
      return std::nullopt;
    };
    PathBuilder b(start, vehicle.wheelbase_m);
    // The first turn point may lie on the start's line; each later leg greedily takes the first
    // turn point that works.
    bool started = false;
    for (const Point2d& first : turnPoints({start.x_m, start.y_m}, start.yaw_rad))
    {
      Path lead = straightTo(start, start.yaw_rad, first);
      if (!checker->pathFree(lead))
        continue;
      const auto leg = legTo(lead.empty() ? start : lead.endPose(), 1);
      if (leg)
      {
        b.append(lead).append(*leg);
        started = true;
        break;
      }
    }
    if (!started)
    {
      a.reason = "seven_atomic: no free turn + straight towards waypoint 1";
      return a;
    }
    for (std::size_t i = 2; i < pts.size(); ++i)
    {
      if (cost(b.path()) >= bound)
      {
        a.reason = "seven_atomic: costlier than a path already found";
        return a;
      }
      const auto leg = legTo(b.pose(), i);
      if (!leg)
      {
        a.reason = "seven_atomic: no free turn + straight towards waypoint " + std::to_string(i);
        return a;
      }
      b.append(*leg);
    }
    a.path = b.path();
    return a;
  }

  // Turn on the spot to face `to` or its reverse (the heading kept if `to` is at the pose).
  std::optional<Path> turnToFace(const Pose2& at, const Point2d& to) const
  {
    if (std::hypot(to.x_m - at.x_m, to.y_m - at.y_m) <= SAME_POINT_M)
      return Path{};
    for (double t : legHeadings(at.yaw_rad, std::atan2(to.y_m - at.y_m, to.x_m - at.x_m)))
      if (auto rot = rotateTo(at, t))
        return rot;
    return std::nullopt;
  }

  // Per leg: shift to the next turn point (heading unchanged), turn there to face the next leg.
  // Turn points as in sevenAtomic; away from the start the rover first drives along its heading
  // and turns to face waypoint 1 where the start has no room for the shift.
  Attempt sixAtomic(const Pose2& start, const Pose2& goal, const Waypoints& wp, double bound) const
  {
    Attempt a;
    const auto pts = legPoints(start, goal, wp);
    // Shift from `from` to a turn point of pts[i] and turn there; the last leg turns to the goal
    // heading and, from a turn point on the goal's line, drives straight to the goal.
    auto legTo = [&](const Pose2& from, std::size_t i) -> std::optional<Path> {
      const bool last = i + 1 == pts.size();
      for (const Point2d& next : turnPoints(pts[i], last ? std::optional<double>(goal.yaw_rad) : std::nullopt))
      {
        const auto sh = shiftTo(from, next);
        if (!sh)
          continue;
        PathBuilder b(from, vehicle.wheelbase_m);
        b.append(*sh);
        const auto rot = last ? rotateTo(b.pose(), goal.yaw_rad) : turnToFace(b.pose(), pts[i + 1]);
        if (!rot)
          continue;
        b.append(*rot);
        if (!last)
          return b.path();
        Path tail = straightTo(b.pose(), goal.yaw_rad, {goal.x_m, goal.y_m});
        if (checker->pathFree(tail))
          return b.append(tail).path();
      }
      return std::nullopt;
    };
    PathBuilder b(start, vehicle.wheelbase_m);
    bool started = false;
    for (const Point2d& first : turnPoints({start.x_m, start.y_m}, start.yaw_rad))
    {
      PathBuilder lead(start, vehicle.wheelbase_m);
      lead.append(straightTo(start, start.yaw_rad, first));
      if (!checker->pathFree(lead.path()))
        continue;
      if (!lead.path().empty())
      {
        const auto rot = turnToFace(lead.pose(), pts[1]);
        if (!rot)
          continue;
        lead.append(*rot);
      }
      if (const auto leg = legTo(lead.pose(), 1))
      {
        b.append(lead.path()).append(*leg);
        started = true;
        break;
      }
    }
    if (!started)
    {
      a.reason = "six_atomic: no free shift + turn at waypoint 1";
      return a;
    }
    for (std::size_t i = 2; i < pts.size(); ++i)
    {
      if (cost(b.path()) >= bound)
      {
        a.reason = "six_atomic: costlier than a path already found";
        return a;
      }
      const auto leg = legTo(b.pose(), i);
      if (!leg)
      {
        a.reason = "six_atomic: no free shift + turn at waypoint " + std::to_string(i);
        return a;
      }
      b.append(*leg);
    }
    a.path = b.path();
    return a;
  }

  // D_min of the thesis: distance between the obstacles on either side of (x, y) along the unit
  // normal (nx, ny) of the path, marched cell by cell. Each side stops at the swept width at full
  // lock: beyond it D_min no longer changes the steering (radiusForFreeWidth gives rho).
  double freeWidth(double x, double y, double nx, double ny) const
  {
    const auto& g = checker->grid();
    const double step = g.resolution_m, cap = sweptWidth(vehicle.max_steering_rad) + step;
    double width = 0.0;
    for (double side : {1.0, -1.0})
    {
      double d = 0.0;
      for (; d < cap; d += step)
      {
        int cx, cy;
        g.worldToCell(x + side * d * nx, y + side * d * ny, cx, cy);
        if (checker->blocked(cx, cy))
          break;
      }
      width += d;
    }
    return width;
  }

  // Swept width of the turning rover at steering alpha (planning.md 2.6) [m].
  double sweptWidth(double alpha) const
  {
    const double b = vehicle.footprint_half_width_m;
    const double l = std::max(vehicle.footprint_max_x_m, -vehicle.footprint_min_x_m);
    const double r = vehicle.wheelbase_m / std::tan(alpha);
    return std::hypot(r + b, l) - (r - b);
  }

  // Largest steering with D_min - w_s(alpha) > 0 (the thesis' inequality), as a turning radius.
  double radiusForFreeWidth(double d_min) const
  {
    if (sweptWidth(vehicle.max_steering_rad) < d_min)
      return vehicle.min_radius_m;
    double lo = 1e-3, hi = vehicle.max_steering_rad;  // w_s grows with alpha
    for (int i = 0; i < 40; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (sweptWidth(mid) < d_min ? lo : hi) = mid;
    }
    return vehicle.wheelbase_m / std::tan(lo);
  }

  enum class Transfer
  {
    Direct,
    Indirect,
    Reversal
  };
  static Transfer classify(const Path& p)
  {
    if (p.cusps() > 0)
      return Transfer::Reversal;
    int sign = 0;
    for (const auto& s : p.segments)
    {
      const int k = (s.curvature_1pm > 0) - (s.curvature_1pm < 0);
      if (k != 0 && sign != 0 && k != sign)
        return Transfer::Indirect;
      if (k != 0)
        sign = k;
    }
    return Transfer::Direct;
  }

  // Reeds-Shepp transfer at the given radius, then at the minimum radius; a blocked transfer is
  // split at an intermediate configuration (mean position and heading) up to `depth` times.
  bool transfer(const Pose2& qa, const Pose2& qb, double radius, int depth, PathBuilder& out, int counts[3]) const
  {
    for (double r : {radius, vehicle.min_radius_m})
    {
      Path p = reedsSheppPath(vehicle, qa, qb, r);
      if (checker->pathFree(p))
      {
        ++counts[static_cast<int>(classify(p))];
        out.append(p);
        return true;
      }
      if (r == vehicle.min_radius_m)
        break;
    }
    if (depth == 0)
      return false;
    // Split at the midpoint; its heading is the mean of the two, or along / against the chord
    // (the first fits turns in open space, the others narrow streets).
    const double mx = 0.5 * (qa.x_m + qb.x_m), my = 0.5 * (qa.y_m + qb.y_m);
    std::vector<double> headings{wrapAngle(qa.yaw_rad + 0.5 * wrapAngle(qb.yaw_rad - qa.yaw_rad))};
    if (std::hypot(qb.x_m - qa.x_m, qb.y_m - qa.y_m) > SAME_POINT_M)
    {
      const double chord = std::atan2(qb.y_m - qa.y_m, qb.x_m - qa.x_m);
      for (double h : {chord, wrapAngle(chord + M_PI)})
        if (std::abs(wrapAngle(h - headings.front())) > 1e-6)
          headings.push_back(h);
    }
    for (double h : headings)
    {
      const Pose2 qm{mx, my, h};
      if (checker->collides(qm))
        continue;
      // Reassembling the halves from out's pose keeps the path exactly continuous.
      PathBuilder trial = out;
      int trial_counts[3] = {counts[0], counts[1], counts[2]};
      if (transfer(qa, qm, radius, depth - 1, trial, trial_counts) &&
          transfer(trial.pose(), qb, radius, depth - 1, trial, trial_counts))
      {
        out = trial;
        std::copy(trial_counts, trial_counts + 3, counts);
        return true;
      }
    }
    return false;
  }

  // Bounded local search for a transfer the Reeds-Shepp curves cannot make: A* over exact
  // primitives (arcs at full lock and straights, both gears) on a grid of poses, with the
  // Reeds-Shepp distance as heuristic and a Reeds-Shepp shot to qb as the last piece.
  // bound: nothing costing this much or more is wanted (A* stops there).
  std::optional<Path> localSearch(const Pose2& qa, const Pose2& qb, int max_expansions = 4000,
                                  double bound = std::numeric_limits<double>::infinity()) const
  {
    const auto& g = checker->grid();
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
      if (checker->pathFree(shot))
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
          if ((found != best.end() && found->second <= cost) || !checker->pathFree(prim))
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

  // Costs of segments i..j-1 of path and of mid in their place (mid joins their ends), the cusps
  // at both joins included.
  std::pair<double, double> replacementCosts(const Path& path, std::size_t i, std::size_t j, const Path& mid) const
  {
    const double penalty = vehicle.limits.cusp_penalty_m;
    const auto& segs = path.segments;
    auto joins = [&](int first_dir, int last_dir) {
      return (i > 0 && segs[i - 1].direction != first_dir) + (j < segs.size() && segs[j].direction != last_dir);
    };
    double old_cost = penalty * joins(segs[i].direction, segs[j - 1].direction);
    for (std::size_t k = i; k < j; ++k)
      old_cost += segs[k].length_m + (k > i && segs[k].direction != segs[k - 1].direction ? penalty : 0.0);
    const double new_cost =
        mid.lengthM() + penalty * (mid.cusps() + joins(mid.segments.front().direction, mid.segments.back().direction));
    return {old_cost, new_cost};
  }

  // path with segments i..j-1 replaced by mid.
  Path splice(const Path& path, std::size_t i, std::size_t j, const Path& mid) const
  {
    const auto& segs = path.segments;
    PathBuilder b(path.startPose(), vehicle.wheelbase_m);
    for (std::size_t k = 0; k < i; ++k)
      b.drive(segs[k].curvature_1pm, segs[k].direction * segs[k].length_m);
    b.append(mid);
    for (std::size_t k = j; k < segs.size(); ++k)
      b.drive(segs[k].curvature_1pm, segs[k].direction * segs[k].length_m);
    return b.path();
  }

  // Jiang's configurations are laid locally; afterwards a single Reeds-Shepp curve often joins two
  // of them directly. Greedily replace a stretch between segment boundaries by that curve when it
  // is collision-free and lowers length + cusp penalty.
  Path shortcut(const Path& path) const
  {
    // Looking at most this many segments ahead bounds the work at O(n) Reeds-Shepp solutions.
    constexpr std::size_t WINDOW = 16;
    Path best = path;
    for (std::size_t i = 0; i + 1 < best.segments.size(); ++i)
    {
      const auto& segs = best.segments;
      for (std::size_t j = std::min(segs.size(), i + 1 + WINDOW); j > i + 1; --j)
      {
        const Pose2 to = j == segs.size() ? best.endPose() : segs[j].start;
        const Path rs = reedsSheppPath(vehicle, segs[i].start, to, vehicle.min_radius_m);
        if (rs.empty())
          continue;
        const auto [old_cost, new_cost] = replacementCosts(best, i, j, rs);
        if (new_cost >= old_cost - 1e-9 || !checker->pathFree(rs))
          continue;
        best = splice(best, i, j, rs);
        break;
      }
    }
    return best;
  }

  Path shortcutAll(Path path) const
  {
    // A shortcut leaves new segment boundaries that may be joined again: repeat while it pays.
    for (Path next = shortcut(path); cost(next) < cost(path) - 1e-9; next = shortcut(path))
      path = next;
    return path;
  }

  // A reversal transfer leaves a cusp where a wider forward swing would do, which no single
  // Reeds-Shepp curve between segment boundaries finds. Search the stretch around each cusp
  // again (the lattice search, whose cost counts the cusp penalty) and keep what is cheaper.
  // The number of cusps searched again is bounded by what the searches cost: a path with more is
  // a multi-point turn in a tight space, where such a swing does not exist.
  Path repairCusps(const Path& path) const
  {
    constexpr double REACH_M = 2.0;  // path searched again on each side of a cusp
    constexpr int EXPANSIONS = 1000;
    // A search costs about the footprint's cell count: ~0.1 s at 1 cm (3 cusps), ~1 ms at 0.1 m
    // (10 cusps).
    const int max_cusps = static_cast<int>(std::clamp(3.0 * cellAreaRelativeTo(0.01), 3.0, 10.0));
    if (path.cusps() > max_cusps)
      return path;
    Path best = path;
    for (std::size_t c = 1; c < best.segments.size(); ++c)
    {
      const auto& segs = best.segments;
      if (segs[c].direction == segs[c - 1].direction)
        continue;
      std::size_t i = c, j = c;
      for (double back = 0.0; i > 0 && back < REACH_M;)
        back += segs[--i].length_m;
      for (double ahead = 0.0; j < segs.size() && ahead < REACH_M;)
        ahead += segs[j++].length_m;
      const Pose2 to = j == segs.size() ? best.endPose() : segs[j].start;
      const auto local = localSearch(segs[i].start, to, EXPANSIONS);
      if (!local || local->segments.empty())
        continue;
      const auto [old_cost, new_cost] = replacementCosts(best, i, j, *local);
      if (new_cost >= old_cost - 1e-9)
        continue;
      best = splice(best, i, j, *local);
      c = i;  // the stretch changed: look again from its start
    }
    return best;
  }

  Attempt smooth(const Pose2& start, const Pose2& goal, const Waypoints& wp) const
  {
    Attempt a;
    const auto pts = legPoints(start, goal, wp);
    const double res = checker->grid().resolution_m;
    const double b2 = 2.0 * vehicle.footprint_half_width_m;
    // Local free-space evaluation: D_min, the free width across the path, at every cell along it.
    std::vector<double> d_min(pts.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    {
      const double dx = pts[i + 1].x_m - pts[i].x_m, dy = pts[i + 1].y_m - pts[i].y_m;
      const double len = std::hypot(dx, dy);
      if (len <= SAME_POINT_M)
        continue;
      const int n = std::max(1, static_cast<int>(std::ceil(len / res)));
      for (int j = 0; j <= n; ++j)
      {
        const double t = static_cast<double>(j) / n;
        const double x = pts[i].x_m + t * dx, y = pts[i].y_m + t * dy;
        const double d = freeWidth(x, y, -dy / len, dx / len);
        // The start and goal footprints were checked exactly; the test matters between them.
        if (d - b2 <= 0.0 && !((i == 0 && j == 0) || (i + 2 == pts.size() && j == n)))
        {
          std::ostringstream m;
          m << "smooth: local free space " << d << " m < rover width " << b2 << " m at (" << x << ", " << y << ")";
          a.reason = m.str();
          return a;
        }
        d_min[i] = std::min(d_min[i], d);
        d_min[i + 1] = std::min(d_min[i + 1], d);
      }
    }
    auto q = configurations(start, goal, pts);
    // Lay configurations along the legs too (heading along the leg), at most CONFIG_SPACING_M apart,
    // so each transfer is local.
    std::vector<Pose2> dense{q.front()};
    std::vector<double> dense_dmin{d_min.front()};
    for (std::size_t i = 0; i + 1 < q.size(); ++i)
    {
      const double dx = q[i + 1].x_m - q[i].x_m, dy = q[i + 1].y_m - q[i].y_m;
      const int n = static_cast<int>(std::ceil(std::hypot(dx, dy) / CONFIG_SPACING_M));
      const double along = std::atan2(dy, dx);
      for (int j = 1; j < n; ++j)
      {
        dense.push_back({q[i].x_m + dx * j / n, q[i].y_m + dy * j / n, along});
        dense_dmin.push_back(std::min(d_min[i], d_min[i + 1]));
      }
      dense.push_back(q[i + 1]);
      dense_dmin.push_back(d_min[i + 1]);
    }
    // A configuration must be free: try the headings of its incoming and outgoing legs before
    // dropping it (start and goal were checked already).
    q.clear();
    d_min.clear();
    for (std::size_t i = 0; i < dense.size(); ++i)
    {
      Pose2 c = dense[i];
      if (i > 0 && i + 1 < dense.size() && checker->collides(c))
      {
        const double in = std::atan2(c.y_m - dense[i - 1].y_m, c.x_m - dense[i - 1].x_m);
        const double out = std::atan2(dense[i + 1].y_m - c.y_m, dense[i + 1].x_m - c.x_m);
        bool found = false;
        for (double h : {in, out})
          if (!found && !checker->collides({c.x_m, c.y_m, h}))
          {
            c.yaw_rad = h;
            found = true;
          }
        if (!found)
          continue;
      }
      q.push_back(c);
      d_min.push_back(dense_dmin[i]);
    }
    PathBuilder out(start, vehicle.wheelbase_m);
    int counts[3] = {0, 0, 0};
    // A blocked transfer may skip a few configurations and aim at a later one instead.
    constexpr std::size_t MAX_SKIP = 3;
    for (std::size_t i = 0; i + 1 < q.size();)
    {
      bool ok = false;
      for (std::size_t next = i + 1; !ok && next < q.size() && next <= i + 1 + MAX_SKIP; ++next)
      {
        const double radius = std::max(radiusForFreeWidth(d_min[i]), radiusForFreeWidth(d_min[next]));
        if (transfer(out.pose(), q[next], radius, config.max_subdivision_depth, out, counts))
        {
          ok = true;
          i = next;
        }
      }
      for (std::size_t next = i + 1; !ok && next < q.size() && next <= i + 1 + MAX_SKIP; ++next)
      {
        const auto p = localSearch(out.pose(), q[next]);
        if (p)
        {
          ++counts[static_cast<int>(classify(*p))];
          out.append(*p);
          ok = true;
          i = next;
        }
      }
      if (!ok)
      {
        a.reason = "smooth: no collision-free transfer from configuration " + std::to_string(i);
        return a;
      }
    }
    Path best = shortcutAll(out.path());
    const int cusps_before = best.cusps();
    const Path repaired = repairCusps(best);
    if (cost(repaired) < cost(best) - 1e-9)
      best = shortcutAll(repaired);
    a.path = best;
    a.detail = std::to_string(counts[0]) + " direct, " + std::to_string(counts[1]) + " indirect, " +
               std::to_string(counts[2]) + " reversal transfers before the shortcut, " +
               std::to_string(cusps_before - best.cusps()) + " cusps searched away";
    return a;
  }

  // Where small obstacles block the direct curve, the lattice search with Reeds-Shepp shots from
  // start to goal comes within a few percent of the direct curve's length. An expansion costs
  // about the footprint's cell count, so the budget shrinks with the cells: 8000 expansions at
  // 0.1 m, 80 at 1 cm. bound: the best cost so far; nothing costlier is searched for.
  Attempt searchAround(const Pose2& start, const Pose2& goal, double bound) const
  {
    Attempt a;
    const int expansions =
        static_cast<int>(std::lround(SEARCH_EXPANSIONS_AT_10CM * std::min(1.0, cellAreaRelativeTo(0.1))));
    if (auto searched = localSearch(start, goal, expansions, bound))
    {
      a.path = shortcutAll(*searched);
      a.detail = "lattice search with Reeds-Shepp shots";
    }
    else
      a.reason = "the lattice search found no path" +
                 std::string(std::isfinite(bound) ? " cheaper than the best so far" : "") + " in " +
                 std::to_string(expansions) + " expansions";
    return a;
  }

  // search: whether to run searchAround() where the direct curve is blocked (auto runs it last,
  // bounded by the other methods' best cost).
  Attempt reedsShepp(const Pose2& start, const Pose2& goal, const std::vector<Waypoints>& paths, bool search) const
  {
    Attempt a;
    Path direct = reedsSheppPath(vehicle, start, goal, vehicle.min_radius_m);
    if (checker->pathFree(direct))
    {
      a.path = direct;
      a.detail = "direct";
      return a;
    }
    if (search)
      a = searchAround(start, goal, std::numeric_limits<double>::infinity());
    for (const auto& wp : paths)
    {
      const auto q = configurations(start, goal, legPoints(start, goal, wp));
      PathBuilder out(start, vehicle.wheelbase_m);
      bool ok = true;
      for (std::size_t i = 0; ok && i + 1 < q.size(); ++i)
      {
        Path p = reedsSheppPath(vehicle, out.pose(), q[i + 1], vehicle.min_radius_m);
        ok = checker->pathFree(p);
        out.append(p);
      }
      if (!ok)
        continue;
      if (!a.path || cost(out.path()) < cost(*a.path))
      {
        a.path = out.path();
        a.holonomic = wp;
        a.detail = "through the waypoints";
      }
      break;
    }
    // a.reason is the search's, if it ran and failed.
    if (!a.path)
      a.reason = "reeds_shepp: the direct curve collides, " + (a.reason.empty() ? std::string() : a.reason + ", ") +
                 (paths.empty() ? "there is no holonomic path" : "every waypoint chain collides");
    return a;
  }

  // Try a waypoint method on each holonomic path, shortest first (Jiang's "next shortest path").
  template <typename F>
  Attempt overPaths(const char* name, const std::vector<Waypoints>& paths, F method) const
  {
    Attempt a;
    if (paths.empty())
    {
      a.reason = std::string(name) + " needs a holonomic path and there is none";
      return a;
    }
    std::string reasons;
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
      Attempt t = method(paths[i]);
      if (t.path)
      {
        t.holonomic = paths[i];
        t.detail = "holonomic path " + std::to_string(i + 1) + "/" + std::to_string(paths.size()) +
                   (t.detail.empty() ? "" : ", " + t.detail);
        return t;
      }
      reasons += (reasons.empty() ? "" : "; ") + t.reason;
    }
    a.reason = reasons;
    return a;
  }

  // bound: the cost of the best path found so far (auto); the atomic methods stop once their
  // partial path costs as much, since length and cusps only grow.
  Attempt run(Method method, const Pose2& start, const Pose2& goal, const std::vector<Waypoints>& paths,
              double bound, bool for_auto) const
  {
    switch (method)
    {
      case Method::Turn:
        return turn(start, goal);
      case Method::Shift:
        return shift(start, goal);
      case Method::SixAtomic:
        return overPaths("six_atomic", paths, [&](const Waypoints& w) { return sixAtomic(start, goal, w, bound); });
      case Method::SevenAtomic:
        return overPaths("seven_atomic", paths, [&](const Waypoints& w) { return sevenAtomic(start, goal, w, bound); });
      case Method::Smooth:
        return overPaths("smooth", paths, [&](const Waypoints& w) { return smooth(start, goal, w); });
      case Method::ReedsShepp:
        return reedsShepp(start, goal, paths, !for_auto);
      case Method::Auto:
        break;
    }
    return {};
  }

  // The guarantees of plan(), checked on every candidate so a wrong path is never returned.
  std::string violation(const Path& p, const Pose2& start, const Pose2& goal) const
  {
    if (p.empty())
      return std::hypot(goal.x_m - start.x_m, goal.y_m - start.y_m) < 1e-6 &&
                     std::abs(wrapAngle(goal.yaw_rad - start.yaw_rad)) < 1e-6
                 ? ""
                 : "empty path";
    const Pose2 s = p.startPose(), e = p.endPose();
    if (std::hypot(s.x_m - start.x_m, s.y_m - start.y_m) > 1e-6 || std::abs(wrapAngle(s.yaw_rad - start.yaw_rad)) > 1e-6)
      return "path does not start at the start pose";
    if (std::hypot(e.x_m - goal.x_m, e.y_m - goal.y_m) > 1e-3 || std::abs(wrapAngle(e.yaw_rad - goal.yaw_rad)) > 1e-3)
      return "path does not end at the goal pose";
    if (p.maxAbsCurvature1pm() > vehicle.maxCurvature1pm() * (1.0 + 1e-9))
      return "curvature above 1/rho";
    if (!checker->pathFree(p))
      return "footprint collides";
    return "";
  }
};

ManeuverPlanner::ManeuverPlanner(const VehicleModel& vehicle, const ManeuverPlannerConfig& config)
  : vehicle_(vehicle), config_(config)
{
  validate(config_);
  validate(vehicle_.limits);
  if (!(vehicle_.min_radius_m > 0.0 && vehicle_.wheelbase_m > 0.0))
    throw ConfigError("vehicle model: wheelbase and minimum radius must be > 0");
  impl_ = std::make_unique<Impl>(vehicle_, config_);
}

ManeuverPlanner::~ManeuverPlanner() = default;
ManeuverPlanner::ManeuverPlanner(ManeuverPlanner&&) noexcept = default;

void ManeuverPlanner::setMap(const common::OccupancyGrid& grid)
{
  impl_->checker.emplace(grid, vehicle_, config_.checker);
}

bool ManeuverPlanner::hasMap() const
{
  return impl_->checker.has_value();
}

const FootprintChecker& ManeuverPlanner::checker() const
{
  return *impl_->checker;
}

ManeuverResult ManeuverPlanner::plan(Method method, const Pose2& start, const Pose2& goal,
                                     const std::vector<Waypoints>& holonomic_paths) const
{
  const auto t0 = std::chrono::steady_clock::now();
  ManeuverResult r;
  r.method = method;
  auto fail = [&](ManeuverError e, const std::string& msg) {
    r.error = e;
    r.message = msg;
    r.metrics.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!hasMap())
    return fail(ManeuverError::NoMap, "no occupancy grid received yet");
  const auto& grid = impl_->checker->grid();
  auto inside = [&](const Pose2& p) {
    int cx, cy;
    grid.worldToCell(p.x_m, p.y_m, cx, cy);
    return grid.inside(cx, cy);
  };
  if (!finitePose(start))
    return fail(ManeuverError::StartInvalid, "start pose is not finite");
  if (!finitePose(goal))
    return fail(ManeuverError::GoalInvalid, "goal pose is not finite");
  if (!inside(start))
    return fail(ManeuverError::StartInvalid, "start is outside the map");
  if (!inside(goal))
    return fail(ManeuverError::GoalInvalid, "goal is outside the map");
  if (impl_->checker->collides(start))
    return fail(ManeuverError::StartInObstacle, "the rover's footprint at the start touches an obstacle");
  if (impl_->checker->collides(goal))
  {
    // Unseen ground is a reason to sweep, an obstacle a reason to pick another goal.
    const FootprintContact c = impl_->checker->contact(goal);
    if (c.unknown && !c.lethal && !c.outside)
      return fail(ManeuverError::GoalUnknown, "the rover's footprint at the goal is on ground not seen yet");
    return fail(ManeuverError::GoalInObstacle, "the rover's footprint at the goal touches an obstacle");
  }

  std::vector<Method> methods{method};
  if (method == Method::Auto)
    methods = {Method::Turn, Method::Shift, Method::ReedsShepp, Method::Smooth, Method::SevenAtomic, Method::SixAtomic};
  double best_cost = std::numeric_limits<double>::infinity();
  std::string reasons;
  auto consider = [&](Method m, Attempt a) {
    if (a.path)
    {
      const std::string bad = impl_->violation(*a.path, start, goal);
      if (!bad.empty())
      {
        a.reason = std::string(toString(m)) + ": internal check failed: " + bad;
        a.path.reset();
      }
    }
    if (!a.path)
    {
      reasons += (reasons.empty() ? "" : "; ") + a.reason;
      return;
    }
    const double cost = impl_->cost(*a.path);
    if (cost < best_cost)
    {
      best_cost = cost;
      r.method = m;
      r.path = *a.path;
      r.holonomic = a.holonomic;
      r.message = std::string(toString(m)) + (a.detail.empty() ? "" : ": " + a.detail);
    }
  };
  for (Method m : methods)
    consider(m, impl_->run(m, start, goal, holonomic_paths, best_cost, method == Method::Auto));
  // reeds_shepp's lattice search last, bounded by the best cost so far (it stops there at once
  // where the direct curve was free).
  if (method == Method::Auto)
  {
    Attempt a = impl_->searchAround(start, goal, best_cost);
    if (!a.path)
      a.reason = "reeds_shepp: " + a.reason;
    consider(Method::ReedsShepp, a);
  }
  if (!std::isfinite(best_cost))
    return fail(ManeuverError::NoPath, reasons);

  r.error = ManeuverError::Ok;
  r.metrics.length_m = r.path.lengthM();
  r.metrics.cusps = r.path.cusps();
  r.metrics.max_curvature_1pm = r.path.maxAbsCurvature1pm();
  r.metrics.duration_s = r.metrics.length_m / vehicle_.limits.maneuver_speed_mps;
  double clearance = impl_->checker->clearanceM(start);
  for (const auto& s : samplePath(r.path, impl_->checker->sampleStepM()))
    clearance = std::min(clearance, impl_->checker->clearanceM(s.pose));
  r.metrics.min_clearance_m = clearance;
  r.metrics.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}
}  // namespace rover_turn_assist::maneuvers

namespace rover_turn_assist::maneuvers
{
Point2d holonomicPoint(const VehicleModel& vehicle, const Pose2& pose)
{
  const double ahead_m = 0.5 * (vehicle.footprint_min_x_m + vehicle.footprint_max_x_m);
  return {pose.x_m + ahead_m * std::cos(pose.yaw_rad), pose.y_m + ahead_m * std::sin(pose.yaw_rad)};
}

Waypoints toBaseLinkWaypoints(Waypoints centre_path, const Pose2& start, const Pose2& goal)
{
  if (centre_path.size() < 2)
    throw DataError("a holonomic path needs a start and a goal, got " + std::to_string(centre_path.size()) + " points");
  centre_path.front() = {start.x_m, start.y_m};
  centre_path.back() = {goal.x_m, goal.y_m};
  return centre_path;
}
}  // namespace rover_turn_assist::maneuvers
