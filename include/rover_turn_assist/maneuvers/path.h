#pragma once
/// @file Ackermann path primitives (arcs and straights, forward or reverse) with exact end poses.
/// Poses are of base_link (rear-axle midpoint) in the grid's frame: x, y [m], yaw [rad], REP-103.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "rover_turn_assist/common/point2.h"

namespace rover_turn_assist::maneuvers
{
/// A point of the grid's frame [m]; the holonomic planner's waypoints are the same type.
using common::Point2;

/// Planar pose of base_link [m, m, rad].
struct Pose2
{
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// Wrap an angle to (-pi, pi] [rad].
double wrapAngle(double angle_rad);

enum class SegmentType
{
  Arc,
  Straight
};

/// One primitive: the rear-axle midpoint moves length_m along a circle of curvature curvature_1pm
/// (0 for a straight), forward (direction +1) or in reverse (-1).
struct Segment
{
  SegmentType type = SegmentType::Straight;
  int direction = 1;           ///< +1 forward, -1 reverse
  double steering_rad = 0.0;   ///< virtual centre-wheel angle, positive = left, atan(wheelbase * curvature)
  double curvature_1pm = 0.0;  ///< signed path curvature [1/m], positive = turning left when driving forward
  double length_m = 0.0;       ///< >= 0 [m]
  Pose2 start;                 ///< pose at the segment start
};

/// Pose reached after driving a signed distance along a circle of curvature from `from` (exact, closed form).
/// @param[in] signed_distance_m  positive forward, negative reverse [m]
Pose2 integrate(const Pose2& from, double curvature_1pm, double signed_distance_m);
/// Pose at the end of a segment (exact).
Pose2 segmentEnd(const Segment& segment);

/// A maneuver: consecutive segments, each starting where the previous one ends.
struct Path
{
  std::vector<Segment> segments;

  bool empty() const { return segments.empty(); }
  /// Start pose. Precondition: not empty.
  Pose2 startPose() const { return segments.front().start; }
  /// End pose (exact). Precondition: not empty.
  Pose2 endPose() const { return segmentEnd(segments.back()); }
  double lengthM() const;
  /// Number of direction changes between consecutive segments.
  int cusps() const;
  double maxAbsCurvature1pm() const;
};

/// Builds a Path primitive by primitive from a start pose; zero-length primitives are dropped and
/// consecutive primitives with the same curvature and gear are merged.
class PathBuilder
{
public:
  /// @param[in] wheelbase_m  to derive steering angles from curvatures [m]
  PathBuilder(const Pose2& start, double wheelbase_m);
  /// Drive a signed distance [m] at curvature [1/m] (0 = straight).
  PathBuilder& drive(double curvature_1pm, double signed_distance_m);
  /// Append an existing path that starts at the current pose (its start poses are recomputed).
  PathBuilder& append(const Path& path);
  const Pose2& pose() const { return pose_; }
  const Path& path() const { return path_; }

private:
  Pose2 pose_;
  double wheelbase_m_;
  Path path_;
};

/// One sample of a path: pose plus the gear it is driven in.
struct PathSample
{
  Pose2 pose;
  int direction = 1;
};

/// Visits the samples of every segment at spacing <= max_step_m, both ends of every segment
/// included, in order, until visit returns false.
/// @return false if visit stopped the walk.
/// @throw std::invalid_argument if max_step_m <= 0
template <typename Visit>
bool visitSamples(const Path& path, double max_step_m, Visit&& visit)
{
  if (!(max_step_m > 0.0))
    throw std::invalid_argument("path samples: max_step_m must be > 0");
  for (const auto& s : path.segments)
  {
    const int n = std::max(1, static_cast<int>(std::ceil(s.length_m / max_step_m)));
    for (int i = 0; i <= n; ++i)
      if (!visit(PathSample{integrate(s.start, s.curvature_1pm, s.direction * s.length_m * i / n), s.direction}))
        return false;
  }
  return true;
}

/// The samples visitSamples() visits, as a list.
/// @throw std::invalid_argument if max_step_m <= 0
std::vector<PathSample> samplePath(const Path& path, double max_step_m);
}  // namespace rover_turn_assist::maneuvers
