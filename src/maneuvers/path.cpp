#include "rover_turn_assist/maneuvers/path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rover_turn_assist::maneuvers
{
namespace
{
// Below this a primitive is numerical noise, not motion.
constexpr double MIN_LENGTH_M = 1e-9;
}  // namespace

double wrapAngle(double angle_rad)
{
  double a = std::remainder(angle_rad, 2.0 * M_PI);
  if (a <= -M_PI)
    a += 2.0 * M_PI;
  return a;
}

Pose2 integrate(const Pose2& from, double curvature_1pm, double signed_distance_m)
{
  Pose2 to;
  const double dtheta = curvature_1pm * signed_distance_m;
  to.yaw_rad = wrapAngle(from.yaw_rad + dtheta);
  // The chord form (2 sin(dtheta/2)/k) is exact and well conditioned as k -> 0.
  const double chord = std::abs(dtheta) < 1e-12 ? signed_distance_m : 2.0 * std::sin(0.5 * dtheta) / curvature_1pm;
  const double heading = from.yaw_rad + 0.5 * dtheta;
  to.x_m = from.x_m + chord * std::cos(heading);
  to.y_m = from.y_m + chord * std::sin(heading);
  return to;
}

Pose2 segmentEnd(const Segment& segment)
{
  return integrate(segment.start, segment.curvature_1pm, segment.direction * segment.length_m);
}

double Path::lengthM() const
{
  double sum = 0.0;
  for (const auto& s : segments)
    sum += s.length_m;
  return sum;
}

int Path::cusps() const
{
  int n = 0;
  for (std::size_t i = 1; i < segments.size(); ++i)
    n += segments[i].direction != segments[i - 1].direction;
  return n;
}

double Path::maxAbsCurvature1pm() const
{
  double k = 0.0;
  for (const auto& s : segments)
    k = std::max(k, std::abs(s.curvature_1pm));
  return k;
}

PathBuilder::PathBuilder(const Pose2& start, double wheelbase_m) : pose_(start), wheelbase_m_(wheelbase_m) {}

PathBuilder& PathBuilder::drive(double curvature_1pm, double signed_distance_m)
{
  if (std::abs(signed_distance_m) < MIN_LENGTH_M)
    return *this;
  const int direction = signed_distance_m > 0.0 ? 1 : -1;
  if (!path_.empty() && path_.segments.back().direction == direction &&
      std::abs(path_.segments.back().curvature_1pm - curvature_1pm) < 1e-12)
  {
    path_.segments.back().length_m += std::abs(signed_distance_m);
  }
  else
  {
    Segment s;
    s.type = curvature_1pm == 0.0 ? SegmentType::Straight : SegmentType::Arc;
    s.direction = direction;
    s.curvature_1pm = curvature_1pm;
    s.steering_rad = std::atan(wheelbase_m_ * curvature_1pm);
    s.length_m = std::abs(signed_distance_m);
    s.start = pose_;
    path_.segments.push_back(s);
  }
  // Recompute from the (possibly merged) segment start so no error accumulates over many pieces.
  pose_ = segmentEnd(path_.segments.back());
  return *this;
}

PathBuilder& PathBuilder::append(const Path& path)
{
  for (const auto& s : path.segments)
    drive(s.curvature_1pm, s.direction * s.length_m);
  return *this;
}

std::vector<PathSample> samplePath(const Path& path, double max_step_m)
{
  std::vector<PathSample> out;
  visitSamples(path, max_step_m, [&](const PathSample& s) {
    out.push_back(s);
    return true;
  });
  return out;
}
}  // namespace rover_turn_assist::maneuvers
