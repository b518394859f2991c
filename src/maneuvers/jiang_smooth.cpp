#include "rover_turn_assist/maneuvers/jiang_smooth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
constexpr double TWO_PI = 2.0 * M_PI;
// Waypoints closer than this are one point [m].
constexpr double SAME_POINT_M = 1e-6;
// Steering never drops below this: a transfer always has some radius (0.5 km for the rover) [rad].
constexpr double MIN_STEERING_RAD = 1e-3;
// Laid configurations closer than this to the start or goal are dropped: the transfer to them
// would have to change heading on the spot [m].
constexpr double MIN_CONFIG_GAP_M = 0.05;
// Laid configurations a transfer may skip to (bounds the tries per configuration; a rounded tip
// lays a few dozen).
constexpr std::size_t LOOK_AHEAD = 24;
// Spacing and reach of the configurations laid along the start's and goal's headings [m].
constexpr double APPROACH_STEP_M = 0.25;
constexpr double APPROACH_MAX_M = 2.0;
// Spacing and reach of the configurations laid on the start's and goal's full-lock circles
// (heading change along the arc) [rad].
constexpr double ARC_STEP_RAD = M_PI / 12.0;
constexpr double ARC_MAX_RAD = M_PI / 2.0;

// Angle in [0, 2 pi), with values a rounding error below 2 pi snapped to 0 (no spurious full loops).
double mod2pi(double a)
{
  a = std::fmod(a, TWO_PI);
  if (a < 0.0)
    a += TWO_PI;
  return a > TWO_PI - 1e-9 ? 0.0 : a;
}

bool finite(const Pose2& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad); }

bool samePose(const Pose2& a, const Pose2& b)
{
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) < 1e-6 && std::abs(wrapAngle(a.yaw_rad - b.yaw_rad)) < 1e-6;
}

// One Dubins word in units of the turning radius: turn[i] = +1 left, -1 right, 0 straight.
struct Word
{
  std::array<int, 3> turn;
  std::array<double, 3> length;
};

// The six Dubins words (Shkel & Lumelsky's closed forms, as in A. Walker's dubins.c) between
// normalised configurations: distance d and headings a, b relative to the chord. Infeasible
// words are left out; every word is checked by integration before use.
std::vector<Word> dubinsWords(double d, double a, double b)
{
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b), cab = std::cos(a - b);
  std::vector<Word> words;
  const double lsl = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
  if (lsl >= 0.0)
  {
    const double th = std::atan2(cb - ca, d + sa - sb);
    words.push_back({{1, 0, 1}, {mod2pi(th - a), std::sqrt(lsl), mod2pi(b - th)}});
  }
  const double rsr = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
  if (rsr >= 0.0)
  {
    const double th = std::atan2(ca - cb, d - sa + sb);
    words.push_back({{-1, 0, -1}, {mod2pi(a - th), std::sqrt(rsr), mod2pi(th - b)}});
  }
  const double lsr = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
  if (lsr >= 0.0)
  {
    const double p = std::sqrt(lsr);
    const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    words.push_back({{1, 0, -1}, {mod2pi(th - a), p, mod2pi(th - b)}});
  }
  const double rsl = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
  if (rsl >= 0.0)
  {
    const double p = std::sqrt(rsl);
    const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    words.push_back({{-1, 0, 1}, {mod2pi(a - th), p, mod2pi(b - th)}});
  }
  const double rlr = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
  if (std::abs(rlr) <= 1.0)
  {
    const double p = mod2pi(TWO_PI - std::acos(rlr));
    const double t = mod2pi(a - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
    words.push_back({{-1, 1, -1}, {t, p, mod2pi(a - b - t + p)}});
  }
  const double lrl = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
  if (std::abs(lrl) <= 1.0)
  {
    const double p = mod2pi(TWO_PI - std::acos(lrl));
    const double t = mod2pi(-a - std::atan2(ca - cb, d + sa - sb) + p / 2.0);
    words.push_back({{1, -1, 1}, {t, p, mod2pi(b - a - t + p)}});
  }
  return words;
}

// Every Dubins word from `from` to `to` at radius r, as paths driven in `gear`: forward words
// directly; reverse ones are the forward words from `to` back to `from`, retraced backwards.
// Sorted by length (ties keep the word order: deterministic).
std::vector<Path> dubinsPaths(const VehicleModel& v, const Pose2& from, const Pose2& to, double r, int gear)
{
  const Pose2& a = gear > 0 ? from : to;
  const Pose2& b = gear > 0 ? to : from;
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double chord = std::atan2(dy, dx);
  std::vector<Path> out;
  for (const Word& w : dubinsWords(std::hypot(dx, dy) / r, mod2pi(a.yaw_rad - chord), mod2pi(b.yaw_rad - chord)))
  {
    std::array<int, 3> turn = w.turn;
    std::array<double, 3> len = w.length;
    if (gear < 0)
    {
      std::reverse(turn.begin(), turn.end());
      std::reverse(len.begin(), len.end());
    }
    PathBuilder pb(from, v.wheelbase_m);
    for (int i = 0; i < 3; ++i)
      pb.drive(turn[i] / r, gear * len[i] * r);
    // The closed forms are only trusted where they end at the target.
    if (pb.path().empty() ? samePose(from, to) : samePose(pb.pose(), to))
      out.push_back(pb.path());
  }
  std::stable_sort(out.begin(), out.end(), [](const Path& x, const Path& y) { return x.lengthM() < y.lengthM(); });
  return out;
}

// First free path of a length-sorted list; empty if none.
Path firstFree(const FootprintChecker& checker, const std::vector<Path>& candidates)
{
  for (const Path& p : candidates)
    if (!p.empty() && checker.pathFree(p))
      return p;
  return {};
}

bool hasReverse(const Path& p)
{
  return std::any_of(p.segments.begin(), p.segments.end(), [](const Segment& s) { return s.direction < 0; });
}

// true if the path turns more than half a turn beyond the heading change it makes: a loop, not the
// bend or S-shape a transfer between configurations along a path is meant to be.
bool loops(const Path& p)
{
  double turning = 0.0;
  for (const Segment& s : p.segments)
    turning += std::abs(s.curvature_1pm) * s.length_m;
  return turning > std::abs(wrapAngle(p.endPose().yaw_rad - p.startPose().yaw_rad)) + M_PI + 1e-9;
}

// Kind by the thesis' definition: reverse motion -> reversal; else the sign of the curvature
// (the path's second derivative) along it decides.
TransferKind classify(const Path& p)
{
  if (hasReverse(p))
    return TransferKind::Reversal;
  int sign = 0;
  for (const Segment& s : p.segments)
  {
    const int k = s.curvature_1pm > 0.0 ? 1 : s.curvature_1pm < 0.0 ? -1 : 0;
    if (k == 0 || s.length_m <= 0.0)
      continue;
    if (sign != 0 && k != sign)
      return TransferKind::Indirect;
    sign = k;
  }
  return TransferKind::Direct;
}

// How many steps of signed length step_m the rover swings from `from` at the curvature, up to
// max_steps, before its footprint collides.
int freeSwingSteps(const FootprintChecker& checker, const Pose2& from, double curvature_1pm, double step_m,
                   int max_steps)
{
  int steps = 0;
  while (steps < max_steps && !checker.collides(integrate(from, curvature_1pm, (steps + 1) * step_m)))
    ++steps;
  return steps;
}

// A reversal between two configurations: full-lock swings in alternating gears (each turning the
// heading the same way, as in a K-turn), each as long as the footprint stays free (at most half a
// turn), until a Dubins path at full lock in either gear or the Reeds-Shepp curve reaches the
// target from the current pose or from a quarter, half or three quarters along the next swing. Both turning senses and
// both first gears are tried; the lowest length + cusp_penalty_m * cusps wins. Empty if none works.
Path reversalTransfer(const VehicleModel& v, const FootprintChecker& checker, const Pose2& from, const Pose2& to,
                      int max_swings)
{
  const double rho = v.min_radius_m, step = checker.sampleStepM();
  Path best;
  auto consider = [&](const Path& head, const Path& finish) {
    if (finish.empty())
      return false;
    PathBuilder pb(from, v.wheelbase_m);
    pb.append(head).append(finish);
    const Path& p = pb.path();
    if (!hasReverse(p))
      return false;  // a forward path is not a reversal (and the forward words were refused)
    const double penalty = v.limits.cusp_penalty_m;  // the project's cost of a stop, as in auto
    if (best.empty() || p.lengthM() + penalty * p.cusps() < best.lengthM() + penalty * best.cusps())
      best = p;
    return true;
  };
  // Both gears' shortest free Dubins finish and the Reeds-Shepp curve (itself a reversal where it
  // has a cusp) count; a forward finish only after reverse motion.
  auto finishFrom = [&](const PathBuilder& head) {
    bool found = false;
    for (int gear : {-1, 1})
      found = consider(head.path(), firstFree(checker, dubinsPaths(v, head.pose(), to, rho, gear))) || found;
    return consider(head.path(), firstFree(checker, {reedsSheppPath(v, head.pose(), to, rho)})) || found;
  };
  for (int sense : {1, -1})
    for (int first_gear : {-1, 1})
    {
      PathBuilder head(from, v.wheelbase_m);
      int gear = first_gear;
      for (int swing = 0; swing <= max_swings; ++swing)
      {
        if (finishFrom(head) || swing == max_swings)
          break;
        // heading change = curvature * signed distance = sense * length / rho in either gear
        const double curvature = sense * gear / rho;
        const int max_steps = static_cast<int>(std::floor(M_PI * rho / step));
        const int free_steps = freeSwingSteps(checker, head.pose(), curvature, gear * step, max_steps);
        if (free_steps < 2)
          break;  // wedged: this variant cannot swing
        const double length = free_steps * step;
        bool done = false;
        for (double frac : {0.25, 0.5, 0.75})
        {
          PathBuilder part = head;
          part.drive(curvature, gear * frac * length);
          if ((done = finishFrom(part)))
            break;
        }
        if (done)
          break;
        head.drive(curvature, gear * length);
        gear = -gear;
      }
    }
  return best;
}

// The holonomic path as a polyline with arc lengths and the free width sampled along it.
class HolonomicPath
{
public:
  HolonomicPath(const VehicleModel& v, const FootprintChecker& checker, const Waypoints& wp) : v_(v)
  {
    std::vector<Point2> raw;
    for (const Point2& p : wp)
      if (raw.empty() || std::hypot(p.x_m - raw.back().x_m, p.y_m - raw.back().y_m) > SAME_POINT_M)
        raw.push_back(p);
    pts_ = merged(checker, raw, v.footprint_half_width_m);
    s_.push_back(0.0);
    for (std::size_t i = 0; i + 1 < pts_.size(); ++i)
      s_.push_back(s_.back() + std::hypot(pts_[i + 1].x_m - pts_[i].x_m, pts_[i + 1].y_m - pts_[i].y_m));
    // Beyond the swept width at full lock D_min no longer limits the steering.
    const double cap = sweptWidthM(v, v.max_steering_rad) + checker.grid().resolution_m;
    spacing_ = checker.grid().resolution_m;
    const double march = 0.5 * checker.grid().resolution_m;  // across the path, in half cells
    for (std::size_t i = 0; i + 1 < pts_.size(); ++i)
    {
      const double heading = legHeading(i);
      const int n = std::max(1, static_cast<int>(std::ceil((s_[i + 1] - s_[i]) / spacing_)));
      for (int j = 0; j <= n; ++j)
      {
        const Pose2 p = at(s_[i] + (s_[i + 1] - s_[i]) * j / n);
        samples_.push_back({s_[i] + (s_[i + 1] - s_[i]) * j / n, p.x_m, p.y_m,
                            freeWidthM(checker, p.x_m, p.y_m, -std::sin(heading), std::cos(heading), cap, march)});
      }
    }
    if (samples_.empty())  // start and goal at one point
      samples_.push_back(
          {0.0, pts_[0].x_m, pts_[0].y_m, freeWidthM(checker, pts_[0].x_m, pts_[0].y_m, 0.0, 1.0, cap, march)});
  }

  struct Sample
  {
    double s_m, x_m, y_m, width_m;
  };
  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<Point2>& points() const { return pts_; }
  double pointS(std::size_t i) const { return s_[i]; }
  double length() const { return s_.back(); }
  std::size_t legs() const { return pts_.size() - 1; }
  double legHeading(std::size_t i) const
  {
    return std::atan2(pts_[i + 1].y_m - pts_[i].y_m, pts_[i + 1].x_m - pts_[i].x_m);
  }

  // Pose on the path at arc length s, heading along its leg (the later leg at a corner).
  Pose2 at(double s) const
  {
    if (legs() == 0)
      return {pts_[0].x_m, pts_[0].y_m, 0.0};
    std::size_t i = 0;
    while (i + 1 < legs() && s >= s_[i + 1])
      ++i;
    const double t = std::clamp((s - s_[i]) / std::max(s_[i + 1] - s_[i], SAME_POINT_M), 0.0, 1.0);
    return {pts_[i].x_m + t * (pts_[i + 1].x_m - pts_[i].x_m), pts_[i].y_m + t * (pts_[i + 1].y_m - pts_[i].y_m),
            legHeading(i)};
  }

  // Smallest free width sampled in [s0, s1] (widened by half a spacing so that one sample always counts).
  double minWidth(double s0, double s1) const
  {
    double w = std::numeric_limits<double>::infinity();
    for (const Sample& x : samples_)
      if (x.s_m >= s0 - 0.5 * spacing_ && x.s_m <= s1 + 0.5 * spacing_)
        w = std::min(w, x.width_m);
    return w;
  }

  // Steering limit of the stretch [s0, s1]: the thesis' inequality at its narrowest sample.
  double steering(double s0, double s1) const
  {
    return std::max(MIN_STEERING_RAD, largestSteeringRad(v_, minWidth(s0, s1)));
  }

private:
  // The reduced path: from each kept waypoint the farthest later one whose chord stays as far from
  // the obstacles as the waypoints it replaces (at most clearance_m, the planner's disc), so that
  // the staircase corners of a grid path become one corner (Jiang et al.'s visibility-graph paths
  // have no such steps).
  static std::vector<Point2> merged(const FootprintChecker& checker, const std::vector<Point2>& raw, double clearance_m)
  {
    const double step = 0.5 * checker.grid().resolution_m;
    auto distance = [&](const Point2& p) { return checker.obstacleDistanceM(p.x_m, p.y_m); };
    auto clear = [&](std::size_t i, std::size_t j) {
      double need = clearance_m;
      for (std::size_t k = i; k <= j; ++k)
        need = std::min(need, distance(raw[k]));
      const Point2 &a = raw[i], &b = raw[j];
      const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / step)));
      for (int k = 0; k <= n; ++k)
        if (distance({a.x_m + (b.x_m - a.x_m) * k / n, a.y_m + (b.y_m - a.y_m) * k / n}) < need)
          return false;
      return true;
    };
    std::vector<Point2> out{raw.front()};
    for (std::size_t i = 0; i + 1 < raw.size();)
    {
      std::size_t j = raw.size() - 1;
      while (j > i + 1 && !clear(i, j))
        --j;
      out.push_back(raw[j]);
      i = j;
    }
    return out;
  }

  const VehicleModel& v_;
  std::vector<Point2> pts_;
  std::vector<double> s_;
  double spacing_ = 0.0;
  std::vector<Sample> samples_;
};

// true if the point lies in the footprint at the pose (there the rover stands already).
bool inFootprint(const VehicleModel& v, const Pose2& pose, double x, double y)
{
  const double dx = x - pose.x_m, dy = y - pose.y_m;
  const double along = dx * std::cos(pose.yaw_rad) + dy * std::sin(pose.yaw_rad);
  const double across = -dx * std::sin(pose.yaw_rad) + dy * std::cos(pose.yaw_rad);
  return along >= v.footprint_min_x_m && along <= v.footprint_max_x_m && std::abs(across) <= v.footprint_half_width_m;
}

std::string poseText(const Pose2& p)
{
  std::ostringstream m;
  m.precision(3);
  m << "(" << p.x_m << ", " << p.y_m << ", " << p.yaw_rad * 180.0 / M_PI << " deg)";
  return m.str();
}

class Construction
{
public:
  Construction(const VehicleModel& v, const FootprintChecker& checker, const HolonomicPath& path, const JiangConfig& c)
    : v_(v),
      checker_(checker),
      path_(path),
      config_(c)
  {}

  // Step 3: start, the tangent points of every corner's arc and of every run of close corners
  // (layTurn), in path order, goal.
  std::vector<JiangConfiguration> lay(const Pose2& start, const Pose2& goal) const
  {
    std::vector<JiangConfiguration> q;
    // Each corner on its own, and with the corners that follow it closer together than the
    // full-lock radius as one turn (a grid path rounds an obstacle's tip in many small corners).
    // The cheapest chain picks among them.
    const double full_lock = radiusFor(v_.max_steering_rad);
    for (std::size_t first = 1; first < path_.legs(); ++first)
    {
      layTurn(first, first, q);
      std::size_t m = first;
      while (m + 1 < path_.legs() && path_.pointS(m + 1) - path_.pointS(m) < full_lock)
        ++m;
      if (m > first)
        layTurn(first, m, q);
    }
    std::stable_sort(q.begin(), q.end(),
                     [](const JiangConfiguration& a, const JiangConfiguration& b) { return a.path_s_m < b.path_s_m; });
    q.erase(
        std::unique(q.begin(), q.end(),
                    [](const JiangConfiguration& a, const JiangConfiguration& b) { return samePose(a.pose, b.pose); }),
        q.end());
    q.insert(q.begin(), {start, 0.0, 0.0, 0.0});
    q.push_back({goal, path_.length(), 0.0, 0.0});
    return q;
  }

  // Configurations in the start's and the goal's clearance along their headings: ahead of the
  // start and behind the goal, every APPROACH_STEP_M as far as the footprint stays free (at most
  // APPROACH_MAX_M). Where a street's last corner is far off the goal heading, the bend from the
  // corner into the goal's line may fit where the one into the goal itself scrapes a wall.
  std::vector<JiangConfiguration> approaches(const Pose2& start, const Pose2& goal) const
  {
    std::vector<JiangConfiguration> q;
    const double length = path_.length();
    for (const auto& [end, sense] : {std::pair<Pose2, int>{start, 1}, std::pair<Pose2, int>{goal, -1}})
      for (double d = APPROACH_STEP_M; d <= APPROACH_MAX_M + 1e-9; d += APPROACH_STEP_M)
      {
        const Pose2 p{end.x_m + sense * d * std::cos(end.yaw_rad), end.y_m + sense * d * std::sin(end.yaw_rad),
                      end.yaw_rad};
        if (checker_.collides(p))
          break;
        // Between the start and the goal in path order (the DAG's order), near its own end.
        const double s = std::clamp(sense > 0 ? d : length - d, MIN_CONFIG_GAP_M, length - MIN_CONFIG_GAP_M);
        q.push_back({p, s, 0.0, 0.0});
      }
    return q;
  }

  // A configuration on the start's or the goal's full-lock circle with the arc that joins it to
  // its end (from the start, or into the goal).
  struct TurningArc
  {
    JiangConfiguration q;
    Path arc;
    bool from_start = true;
  };

  // Configurations on the start's and the goal's full-lock circles, both senses and both gears:
  // every ARC_STEP_RAD of heading change, and the longest swing, as far as the footprint stays free
  // (at most ARC_MAX_RAD). Where the start faces away from the path's first leg, or the goal's
  // heading is far off the street the path ends in, no bend joins the end to the configurations
  // laid on the path; a full-lock swing at the end, the arc, may (backing out of the start: one
  // cusp where a K-turn to the first configuration has two).
  std::vector<TurningArc> turningArcs(const Pose2& start, const Pose2& goal) const
  {
    std::vector<TurningArc> out;
    const double rho = v_.min_radius_m, length = path_.length(), step = checker_.sampleStepM();
    const int max_steps = static_cast<int>(std::floor(ARC_MAX_RAD * rho / step));
    const int every = std::max(1, static_cast<int>(std::lround(ARC_STEP_RAD * rho / step)));
    for (const bool from_start : {true, false})
      for (int sense : {1, -1})
        for (int gear : {1, -1})
        {
          // Swinging away from the end (into the goal: its arc driven backwards from the goal).
          const Pose2& end = from_start ? start : goal;
          const double curvature = sense / rho, away = from_start ? gear : -gear;
          const int free_steps = freeSwingSteps(checker_, end, curvature, away * step, max_steps);
          // Every ARC_STEP_RAD; the last one is the longest free swing.
          for (int k = every; k <= free_steps + every - 1; k += every)
          {
            const double distance = gear * std::min(k, free_steps) * step;
            const Pose2 from = from_start ? start : integrate(goal, curvature, -distance);
            PathBuilder arc(from, v_.wheelbase_m);
            arc.drive(curvature, distance);
            if (!checker_.pathFree(arc.path()))  // at the path's own samples
              break;
            // Next to its end in path order (the DAG's order), so that it reaches, or is reached
            // from, every laid configuration.
            const double s = std::clamp(from_start ? MIN_CONFIG_GAP_M : length - MIN_CONFIG_GAP_M, 0.0, length);
            out.push_back({{from_start ? arc.pose() : from, s, 0.0, 0.0}, arc.path(), from_start});
          }
        }
    return out;
  }

  // The tangent points of the turn made by corners first..m, appended to q.
  void layTurn(std::size_t first, std::size_t m, std::vector<JiangConfiguration>& q) const
  {
    double turn = 0.0;
    for (std::size_t k = first; k <= m; ++k)
      turn += wrapAngle(path_.legHeading(k) - path_.legHeading(k - 1));
    const double sk = path_.pointS(first), sm = path_.pointS(m);
    turn = std::abs(turn);
    if (turn < 1e-6)
      return;
    const double reach = 0.5 * std::min(sk - path_.pointS(first - 1), path_.pointS(m + 1) - sm);
    // The window of the arc grows with its radius and the radius with the window's narrowest
    // width: a few rounds reach the fixed point (the radius never shrinks).
    double tangent = 0.0;
    for (int round = 0, last = -1; round < 4; ++round)
    {
      const double radius = radiusFor(path_.steering(sk - tangent, sm + tangent));
      tangent = std::min(reach, turn < M_PI - 1e-6 ? radius * std::tan(0.5 * turn) : reach);
      const int now = static_cast<int>(std::lround(tangent * 1e6));
      if (now == last)
        break;
      last = now;
    }
    for (double s : {sk - tangent, sm + tangent})
    {
      // Along its leg; where that collides (corners hug obstacles), the turn's bisector.
      const double leg = s < sk ? path_.legHeading(first - 1) : path_.legHeading(m);
      const double bisector =
          path_.legHeading(first - 1) + 0.5 * wrapAngle(path_.legHeading(m) - path_.legHeading(first - 1));
      Pose2 p = path_.at(s);
      if (s <= MIN_CONFIG_GAP_M || s >= path_.length() - MIN_CONFIG_GAP_M || !freeHeading(p, {leg, bisector}))
        continue;
      q.push_back({p, s, 0.0, 0.0});
    }
  }

  // Step 4 between a and b: a forward (direct or indirect) transfer at the stretch's steering
  // limit that makes a bend or an S-shape; else halve the stretch at the path's midpoint; else the
  // cheaper of a looping forward transfer and a reversal.
  // a and b by value: q grows (and may move) while they are used. Precondition: q.back() is a.
  bool connect(const JiangConfiguration a, const JiangConfiguration b, int depth, std::vector<JiangConfiguration>& q,
               std::vector<Path>& pieces, std::vector<JiangTransfer>& transfers) const
  {
    double steering = 0.0;
    const Path bend = forwardPath(a, b, steering);
    if (!bend.empty() && !loops(bend))
    {
      add(bend, steering, b, q, pieces, transfers);
      return true;
    }
    // The last resort is built only where its cost decides (a reversal's swings are the dearest
    // footprint checks of a transfer).
    const double bend_steering = steering;
    Path last_resort;
    bool resorted = false;
    const auto lastResort = [&]() -> const Path& {
      if (!resorted)
        last_resort = fallback(a, b, bend, bend_steering, steering);
      resorted = true;
      return last_resort;
    };
    if (depth < config_.max_subdivision_depth && b.path_s_m - a.path_s_m > 2.0 * checker_.grid().resolution_m)
    {
      const double s = 0.5 * (a.path_s_m + b.path_s_m);
      JiangConfiguration mid{path_.at(s), s, 0.0, 0.0};
      // Along the path there, else along the chord a -> b, else the mean of a's and b's headings.
      const double chord = std::atan2(b.pose.y_m - a.pose.y_m, b.pose.x_m - a.pose.x_m);
      const double mean = a.pose.yaw_rad + 0.5 * wrapAngle(b.pose.yaw_rad - a.pose.yaw_rad);
      if (freeHeading(mid.pose, {mid.pose.yaw_rad, chord, mean}))
      {
        const std::size_t nq = q.size(), np = pieces.size();
        if (connect(a, mid, depth + 1, q, pieces, transfers) && connect(mid, b, depth + 1, q, pieces, transfers))
        {
          // The halves are kept unless the last resort here costs less.
          PathBuilder halves(a.pose, v_.wheelbase_m);
          for (std::size_t i = np; i < pieces.size(); ++i)
            halves.append(pieces[i]);
          // A reversal is no shorter than the Reeds-Shepp distance at full lock: halves cheaper than
          // that and than the loop win without building it.
          const double c = cost(halves.path());
          if ((bend.empty() || c <= cost(bend)) && c < reedsSheppDistance(a.pose, b.pose, v_.min_radius_m) - 1e-6)
            return true;
          if (lastResort().empty() || c <= cost(lastResort()))
            return true;
        }
        q.resize(nq);
        pieces.resize(np);
        transfers.resize(np);
      }
    }
    if (lastResort().empty())
      return false;
    add(last_resort, steering, b, q, pieces, transfers);
    return true;
  }

  // No forward transfer from a to b is shorter than this: the shortest Dubins word at the
  // stretch's steering limit (the gentler retries are longer still) [m].
  double forwardLowerBound(const JiangConfiguration& a, const JiangConfiguration& b) const
  {
    const double r = radiusFor(path_.steering(a.path_s_m, b.path_s_m));
    const double dx = b.pose.x_m - a.pose.x_m, dy = b.pose.y_m - a.pose.y_m;
    const double chord = std::atan2(dy, dx);
    double best = std::numeric_limits<double>::infinity();
    for (const Word& w :
         dubinsWords(std::hypot(dx, dy) / r, mod2pi(a.pose.yaw_rad - chord), mod2pi(b.pose.yaw_rad - chord)))
      best = std::min(best, r * (w.length[0] + w.length[1] + w.length[2]));
    return std::max(best == std::numeric_limits<double>::infinity() ? 0.0 : best, std::hypot(dx, dy)) - 1e-9;
  }

  double cost(const Path& p) const { return p.lengthM() + v_.limits.cusp_penalty_m * p.cusps(); }

  // A forward (direct or indirect) transfer from a (= q.back()) to b at the steering limit of the
  // stretch between them, appended if there is one.
  bool forward(const JiangConfiguration& a, const JiangConfiguration& b, std::vector<JiangConfiguration>& q,
               std::vector<Path>& pieces, std::vector<JiangTransfer>& transfers) const
  {
    double steering = 0.0;
    const Path p = forwardPath(a, b, steering);
    if (p.empty())
      return false;
    add(p, steering, b, q, pieces, transfers);
    return true;
  }

  double radiusFor(double steering) const { return std::max(v_.min_radius_m, v_.wheelbase_m / std::tan(steering)); }

  // A turning arc as the transfer from a (= q.back()) to b.
  void arcTransfer(const Path& arc, const JiangConfiguration& b, std::vector<JiangConfiguration>& q,
                   std::vector<Path>& pieces, std::vector<JiangTransfer>& transfers) const
  {
    add(arc, v_.max_steering_rad, b, q, pieces, transfers);
  }

private:
  // The first free forward transfer at the stretch's steering limit, the largest angle first:
  // gentler turns satisfy the inequality too and may miss an obstacle the tighter word meets.
  // steering_rad: the angle its arcs use. Empty if none is free.
  Path forwardPath(const JiangConfiguration& a, const JiangConfiguration& b, double& steering_rad) const
  {
    if (samePose(a.pose, b.pose))
      return {};
    const double radius = radiusFor(path_.steering(a.path_s_m, b.path_s_m));
    for (double scale : {1.0, 1.5, 2.0})
    {
      const Path p = firstFree(checker_, dubinsPaths(v_, a.pose, b.pose, scale * radius, 1));
      if (p.empty())
        continue;
      steering_rad = std::atan(v_.wheelbase_m / (scale * radius));
      return p;
    }
    return {};
  }

  // Where no bend or S-shape fits: the forward transfer with a loop or a reversal, whichever costs
  // less (length + cusp_penalty_m * cusps). Reversals swing at full lock: the inequality bounds a
  // continuous turn's annulus across the passage, which a multi-point turn does not sweep (its
  // swings are checked exactly instead). Empty if neither exists.
  Path fallback(const JiangConfiguration& a, const JiangConfiguration& b, const Path& loop, double loop_steering,
                double& steering_rad) const
  {
    const Path reversal = reversalTransfer(v_, checker_, a.pose, b.pose, config_.max_reversal_swings);
    if (!loop.empty() && (reversal.empty() || cost(loop) <= cost(reversal)))
    {
      steering_rad = loop_steering;
      return loop;
    }
    steering_rad = v_.max_steering_rad;
    return reversal;
  }

  // The holonomic path is the footprint centre's (the planner's disc stands for the body): a
  // configuration on it has its footprint centre on the path, base_link behind it. The first
  // heading whose footprint is free there; where none is (grid paths hug the walls at corners),
  // the footprint centre moves across the path (along the first heading's normal, nearest offset
  // first, up to the rover's half width: still within the path's local free space). false if no
  // placement is free.
  bool freeHeading(Pose2& pose, std::initializer_list<double> headings) const
  {
    const double ahead = 0.5 * (v_.footprint_min_x_m + v_.footprint_max_x_m);
    const double nx = -std::sin(*headings.begin()), ny = std::cos(*headings.begin());
    const double step = 0.5 * checker_.grid().resolution_m;
    const int offsets = static_cast<int>(std::floor(v_.footprint_half_width_m / step));
    for (int k = 0; k <= 2 * offsets; ++k)
    {
      const double offset = (k % 2 == 1 ? 1 : -1) * ((k + 1) / 2) * step;
      for (double h : headings)
      {
        const Pose2 p{pose.x_m + offset * nx - ahead * std::cos(h), pose.y_m + offset * ny - ahead * std::sin(h), h};
        if (!checker_.collides(p))
        {
          pose = p;
          return true;
        }
      }
    }
    return false;
  }

  static void add(const Path& p, double steering, const JiangConfiguration& to, std::vector<JiangConfiguration>& q,
                  std::vector<Path>& pieces, std::vector<JiangTransfer>& transfers)
  {
    transfers.push_back({q.size() - 1, q.size(), classify(p), steering, p.lengthM(), p.cusps()});
    q.push_back(to);
    pieces.push_back(p);
  }

  const VehicleModel& v_;
  const FootprintChecker& checker_;
  const HolonomicPath& path_;
  const JiangConfig& config_;
};

JiangResult fail(JiangResult r, const std::string& reason)
{
  r.ok = false;
  r.path = {};
  r.message = "jiang: " + reason;
  return r;
}
}  // namespace

const char* toString(TransferKind kind)
{
  switch (kind)
  {
    case TransferKind::Direct: return "direct";
    case TransferKind::Indirect: return "indirect";
    case TransferKind::Reversal: return "reversal";
  }
  return "?";
}

void validate(const JiangConfig& c)
{
  if (c.max_subdivision_depth < 0 || c.max_subdivision_depth > 8)
    throw ConfigError("jiang: max_subdivision_depth must be in 0..8");
  if (c.max_reversal_swings < 1 || c.max_reversal_swings > 64)
    throw ConfigError("jiang: max_reversal_swings must be in 1..64");
}

double sweptWidthM(const VehicleModel& v, double steering_rad)
{
  const double b = v.footprint_half_width_m;
  if (steering_rad <= 0.0)
    return 2.0 * b;
  const double l = std::max(v.footprint_max_x_m, -v.footprint_min_x_m);
  const double r = v.wheelbase_m / std::tan(steering_rad);
  return std::hypot(r + b, l) - (r - b);
}

double largestSteeringRad(const VehicleModel& v, double d_min_m)
{
  const double b = v.footprint_half_width_m;
  if (!(d_min_m > 2.0 * b))
    return -1.0;
  if (sweptWidthM(v, v.max_steering_rad) < d_min_m)
    return v.max_steering_rad;
  // sqrt((R + b)^2 + l^2) - (R - b) < D  <=>  R > (l^2 + 2 b D - D^2) / (2 (D - 2 b))  (D > 2b, R > b)
  const double l = std::max(v.footprint_max_x_m, -v.footprint_min_x_m);
  const double radius = (l * l + 2.0 * b * d_min_m - d_min_m * d_min_m) / (2.0 * (d_min_m - 2.0 * b));
  // The inequality is strict: a hair wider than the bound.
  return std::atan(v.wheelbase_m / (std::max(radius, b) * (1.0 + 1e-9) + 1e-9));
}

double freeWidthM(const FootprintChecker& checker, double x_m, double y_m, double nx, double ny, double cap_m,
                  double step_m)
{
  const auto& g = checker.grid();
  double width = 0.0;
  for (double side : {1.0, -1.0})
  {
    double d = 0.0;
    for (; d < cap_m; d += step_m)
    {
      int cx, cy;
      g.worldToCell(x_m + side * d * nx, y_m + side * d * ny, cx, cy);
      if (checker.blocked(cx, cy))
        break;
    }
    width += std::min(d, cap_m);
  }
  return width;
}

Path forwardTransfer(const VehicleModel& v, const FootprintChecker& checker, const Pose2& from, const Pose2& to,
                     double radius_m)
{
  if (samePose(from, to))
    return {};
  return firstFree(checker, dubinsPaths(v, from, to, std::max(radius_m, v.min_radius_m), 1));
}

JiangResult jiangSmooth(const VehicleModel& v, const FootprintChecker& checker, const Pose2& start, const Pose2& goal,
                        const Waypoints& holonomic, const JiangConfig& config)
{
  validate(config);
  if (!finite(start) || !finite(goal))
    throw DataError("jiang: start and goal must be finite");
  if (holonomic.size() < 2)
    throw DataError("jiang: a holonomic path needs at least 2 points");
  for (const Point2& p : holonomic)
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m))
      throw DataError("jiang: holonomic waypoints must be finite");
  JiangResult r;
  if (checker.collides(start))
    return fail(r, "the start footprint collides");
  if (checker.collides(goal))
    return fail(r, "the goal footprint collides");

  // Step 2: local free-space evaluation. Straight motion needs D_min - 2b > 0 wherever the rover
  // is not standing already (the start and goal footprints were checked exactly).
  const HolonomicPath path(v, checker, holonomic);
  const double width = 2.0 * v.footprint_half_width_m;
  for (const auto& x : path.samples())
    if (x.width_m <= width && !inFootprint(v, start, x.x_m, x.y_m) && !inFootprint(v, goal, x.x_m, x.y_m))
    {
      std::ostringstream m;
      m.precision(3);
      m << "local free space " << x.width_m << " m <= rover width " << width << " m at (" << x.x_m << ", " << x.y_m
        << ")";
      return fail(r, m.str());
    }

  // Steps 3 and 4. As few configurations as the free space needs, at the lowest cost: from each
  // laid configuration a forward transfer to any of the next LOOK_AHEAD, and any transfer (connect)
  // to the first later one it reaches (the adjacent one unless that is wedged against an obstacle);
  // the cheapest chain (length + cusp_penalty_m * cusps, a change of gear
  // between transfers a cusp too) from start to goal is kept. Laid configurations are in path
  // order, so this is a shortest path in a DAG.
  const Construction construction(v, checker, path, config);
  // Every configuration in path order: the laid ones, and the approaches and turning arcs
  // (extra), joined by forward transfers (and a turning arc to its end by its arc) only; the DAG
  // over the laid configurations keeps every edge it had, so the cheapest chain can only get
  // cheaper.
  struct Node
  {
    JiangConfiguration q;
    bool extra = false;
    const Construction::TurningArc* arc = nullptr;  ///< the turning arc it lies on, if any
  };
  std::vector<Node> nodes;
  for (const JiangConfiguration& q : construction.lay(start, goal))
    nodes.push_back({q});
  const auto arcs = construction.turningArcs(start, goal);
  {
    std::vector<Node> more;
    for (const JiangConfiguration& q : construction.approaches(start, goal))
      more.push_back({q, true});
    for (const auto& a : arcs)
      more.push_back({a.q, true, &a});
    nodes.insert(nodes.end() - 1, more.begin(), more.end());
    std::stable_sort(nodes.begin() + 1, nodes.end() - 1,
                     [](const Node& x, const Node& y) { return x.q.path_s_m < y.q.path_s_m; });
  }
  const std::size_t goal_i = nodes.size() - 1;
  struct Chain
  {
    std::vector<JiangConfiguration> q;  // from the edge's first configuration on
    std::vector<Path> pieces;
    std::vector<JiangTransfer> transfers;
    double cost = 0.0;
    int first_gear = 1, last_gear = 1;
  };
  constexpr double NONE = std::numeric_limits<double>::infinity();
  const double penalty = v.limits.cusp_penalty_m;
  // best[i][g]: cheapest chain start -> nodes[i].q whose last motion is in gear g (index 0: reverse).
  std::vector<std::array<double, 2>> best(nodes.size(), {NONE, NONE});
  std::vector<std::array<std::pair<std::size_t, int>, 2>> parent(nodes.size());
  std::vector<std::map<std::size_t, Chain>> edges(nodes.size());
  best[0] = {0.0, 0.0};
  // No chain through nodes[j].q reaches the goal for less than this: its arc into the goal, else the
  // Reeds-Shepp distance at full lock (no path within the curvature bound is shorter).
  std::vector<double> to_goal(nodes.size());
  for (std::size_t j = 0; j < nodes.size(); ++j)
    to_goal[j] = std::max(0.0, (nodes[j].arc && !nodes[j].arc->from_start
                                    ? nodes[j].arc->arc.lengthM()
                                    : reedsSheppDistance(nodes[j].q.pose, goal, v.min_radius_m)) -
                                   1e-9);
  std::size_t reached = 0;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
  {
    if (best[i][0] == NONE && best[i][1] == NONE)
      continue;
    reached = i;
    bool connected = false;  // by connect() to the first configuration it reaches
    for (std::size_t j = i + 1, ahead = 0; j < nodes.size(); ++j)
    {
      if (!nodes[j].extra && ++ahead > LOOK_AHEAD)
        break;
      Chain e;
      e.q.push_back(nodes[i].q);
      // A turning arc is joined to its own end by its arc, to everything else by forward transfers.
      const bool arc_edge = (i == 0 && nodes[j].arc && nodes[j].arc->from_start) ||
                            (j == goal_i && nodes[i].arc && !nodes[i].arc->from_start);
      if (arc_edge)
        construction.arcTransfer(nodes[i == 0 ? j : i].arc->arc, nodes[j].q, e.q, e.pieces, e.transfers);
      else if ((nodes[j].arc && nodes[j].arc->from_start) || (nodes[i].arc && !nodes[i].arc->from_start))
        continue;
      else if (!connected && !nodes[i].extra && !nodes[j].extra)
        connected = construction.connect(nodes[i].q, nodes[j].q, 0, e.q, e.pieces, e.transfers);
      // A forward transfer ends in forward gear: where even its lower bound cannot beat the
      // cheapest forward arrival at nodes[j].q so far, or the cheapest arrival at the goal with what
      // remains after nodes[j].q, its footprint checks are skipped (same result).
      else if (const double lb =
                   std::min(best[i][0], best[i][1]) + construction.forwardLowerBound(nodes[i].q, nodes[j].q);
               lb >= best[j][1] || lb + to_goal[j] >= std::min(best[goal_i][0], best[goal_i][1]) ||
               !construction.forward(nodes[i].q, nodes[j].q, e.q, e.pieces, e.transfers))
        continue;
      if (e.pieces.empty() && e.q.size() == 1)
        continue;
      PathBuilder joined(nodes[i].q.pose, v.wheelbase_m);
      for (const Path& p : e.pieces)
        joined.append(p);
      e.cost = construction.cost(joined.path());
      if (!joined.path().empty())
      {
        e.first_gear = joined.path().segments.front().direction;
        e.last_gear = joined.path().segments.back().direction;
      }
      for (int g : {0, 1})
      {
        if (best[i][g] == NONE)
          continue;
        const double c = best[i][g] + e.cost + (i > 0 && (g == 1) != (e.first_gear > 0) ? penalty : 0.0);
        const int to = e.last_gear > 0 ? 1 : 0;
        if (c < best[j][to])
        {
          best[j][to] = c;
          parent[j][to] = {i, g};
        }
      }
      edges[i][j] = std::move(e);
    }
  }
  if (best[goal_i][0] == NONE && best[goal_i][1] == NONE)
    return fail(r, "no direct, indirect or reversal transfer from " + poseText(nodes[reached].q.pose) + " to " +
                       poseText(nodes[reached + 1].q.pose));
  std::vector<std::size_t> chain{goal_i};
  for (int g = best[goal_i][1] <= best[goal_i][0] ? 1 : 0; chain.back() != 0;)
  {
    const auto [i, gi] = parent[chain.back()][g];
    chain.push_back(i);
    g = gi;
  }
  std::reverse(chain.begin(), chain.end());
  std::vector<Path> pieces;
  auto& q = r.report.configurations;
  q.push_back(nodes.front().q);
  for (std::size_t k = 0; k + 1 < chain.size(); ++k)
  {
    const Chain& e = edges[chain[k]].at(chain[k + 1]);
    const std::size_t base = q.size() - 1;
    q.insert(q.end(), e.q.begin() + 1, e.q.end());
    pieces.insert(pieces.end(), e.pieces.begin(), e.pieces.end());
    for (JiangTransfer t : e.transfers)
    {
      t.from += base;
      t.to += base;
      r.report.transfers.push_back(t);
    }
  }

  // Each configuration's steering angle from the narrowest width halfway to its neighbours.
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    const double s0 = i == 0 ? q[i].path_s_m : 0.5 * (q[i - 1].path_s_m + q[i].path_s_m);
    const double s1 = i + 1 == q.size() ? q[i].path_s_m : 0.5 * (q[i].path_s_m + q[i + 1].path_s_m);
    q[i].d_min_m = path.minWidth(s0, s1);
    q[i].steering_rad = path.steering(s0, s1);
  }

  PathBuilder out(start, v.wheelbase_m);
  for (const Path& p : pieces)
    out.append(p);
  r.path = out.path();
  if (r.path.empty() && !samePose(start, goal))
    return fail(r, "no transfer reaches the goal");
  // Joining can merge segments, which moves the samples: the joined path is checked once more.
  if (!r.path.empty() && (!checker.pathFree(r.path) || !samePose(r.path.endPose(), goal)))
    return fail(r, "the joined transfers collide or miss the goal");
  int count[3] = {0, 0, 0};
  for (const auto& t : r.report.transfers)
    ++count[static_cast<int>(t.kind)];
  std::ostringstream m;
  m << "jiang: " << count[0] << " direct, " << count[1] << " indirect, " << count[2] << " reversal, " << r.path.cusps()
    << " cusps";
  r.message = m.str();
  r.ok = true;
  return r;
}

JiangResult jiangSmoothAlternatives(const VehicleModel& v, const FootprintChecker& checker, const Pose2& start,
                                    const Pose2& goal, const std::vector<Waypoints>& holonomic_paths,
                                    const JiangConfig& config)
{
  JiangResult r;
  r.message = "jiang: no holonomic path";
  std::string reasons;
  for (std::size_t i = 0; i < holonomic_paths.size(); ++i)
  {
    r = jiangSmooth(v, checker, start, goal, holonomic_paths[i], config);
    r.holonomic_index = i;
    const std::string which = "holonomic path " + std::to_string(i + 1) + "/" + std::to_string(holonomic_paths.size());
    if (r.ok)
    {
      r.message = "jiang: " + which + ", " + r.message.substr(7);
      return r;
    }
    reasons += (reasons.empty() ? "" : "; ") + which + ": " + r.message.substr(7);
  }
  if (!reasons.empty())
    r.message = "jiang: " + reasons;
  return r;
}
}  // namespace rover_turn_assist::maneuvers
