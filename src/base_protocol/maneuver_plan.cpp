#include "rover_turn_assist/base_protocol/maneuver_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
namespace
{
constexpr double MIN_SEGMENT_M = 0.0005;
// Quantisation of the steering on the wire is 1e-4 rad; limits are compared with that slack.
constexpr double LIMIT_SLACK_RAD = 0.5e-4;

[[noreturn]] void reject(std::size_t index, const std::string& what)
{
  throw DataError("maneuver segment " + std::to_string(index) + ": " + what);
}

std::string num(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::vector<PlannedSegment> planManeuver(const std::vector<ManeuverSegmentSpec>& segments, const ManeuverLimits& limits)
{
  if (!(limits.wheelbase_m > 0.0) || !(limits.max_steering_rad > 0.0) || !(limits.max_steering_rad < M_PI / 2))
    throw ConfigError("maneuver limits: wheelbase and steering limit must be positive, steering below pi/2");
  const double max_curvature = std::tan(limits.max_steering_rad + LIMIT_SLACK_RAD) / limits.wheelbase_m;
  std::vector<PlannedSegment> plan;
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const ManeuverSegmentSpec& s = segments[i];
    if (!std::isfinite(s.steering_rad) || !std::isfinite(s.curvature_1pm) || !std::isfinite(s.length_m))
      reject(i, "a value is not finite");
    if (s.length_m < 0.0)
      reject(i, "length_m = " + num(s.length_m) + " is negative");
    if (s.type > 1)
      reject(i, "unknown type " + std::to_string(s.type));
    if (s.direction != 1 && s.direction != -1)
      reject(i, "direction must be +1 or -1, got " + std::to_string(s.direction));
    if (std::abs(s.steering_rad) > limits.max_steering_rad + LIMIT_SLACK_RAD)
      reject(i, "|steering_rad| = " + num(std::abs(s.steering_rad)) + " exceeds the limit " +
                    num(limits.max_steering_rad));
    if (std::abs(s.curvature_1pm) > max_curvature)
      reject(i, "|curvature_1pm| = " + num(std::abs(s.curvature_1pm)) + " exceeds the limit " + num(max_curvature));
    const double implied = std::tan(s.steering_rad) / limits.wheelbase_m;
    if (std::abs(implied - s.curvature_1pm) > limits.curvature_consistency_1pm)
      reject(i,
             "curvature_1pm = " + num(s.curvature_1pm) + " disagrees with tan(steering)/wheelbase = " + num(implied));
    if (s.type == 1 && std::abs(s.steering_rad) > LIMIT_SLACK_RAD)
      reject(i, "a STRAIGHT with steering_rad = " + num(s.steering_rad));
    if (s.length_m < MIN_SEGMENT_M)
      continue;
    PlannedSegment p;
    p.distance_m = s.direction * s.length_m;
    p.steering_rad = s.type == 1 ? 0.0 : s.steering_rad;
    p.curvature_1pm = std::tan(p.steering_rad) / limits.wheelbase_m;
    plan.push_back(p);
  }
  if (plan.empty())
    throw DataError("maneuver has nothing to drive (no segment of at least 0.5 mm)");
  return plan;
}

double planLength(const std::vector<PlannedSegment>& plan)
{
  double total = 0.0;
  for (const auto& s : plan)
    total += std::abs(s.distance_m);
  return total;
}

PlanarPose plannedPoseAt(const std::vector<PlannedSegment>& plan, double progress_m)
{
  PlanarPose pose;
  double left = std::max(0.0, progress_m);
  for (const auto& s : plan)
  {
    const double len = std::abs(s.distance_m);
    const double part = std::min(len, left);
    pose = driveArc(pose, std::copysign(part, s.distance_m), s.curvature_1pm);
    left -= part;
    if (left <= 0.0)
      break;
  }
  return pose;
}
}  // namespace rover_turn_assist::base_protocol
