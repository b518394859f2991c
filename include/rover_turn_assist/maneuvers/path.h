#pragma once
/// @file Ackermann path primitives (arcs and straights, forward or reverse) with exact end poses.
/// Poses are of base_link (rear-axle midpoint) in the grid's frame: x, y [m], yaw [rad], REP-103.
#include <string>
#include <vector>

namespace rover_turn_assist::maneuvers
{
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
  int direction = 1;            ///< +1 forward, -1 reverse
  double steering_rad = 0.0;    ///< virtual centre-wheel angle, positive = left, atan(wheelbase * curvature)
  double curvature_1pm = 0.0;   ///< signed path curvature [1/m], positive = turning left when driving forward
  double length_m = 0.0;        ///< >= 0 [m]
  Pose2 start;                  ///< pose at the segment start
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

/// Samples every segment at spacing <= max_step_m, including both ends of every segment.
/// @throw std::invalid_argument if max_step_m <= 0
std::vector<PathSample> samplePath(const Path& path, double max_step_m);
}  // namespace rover_turn_assist::maneuvers
