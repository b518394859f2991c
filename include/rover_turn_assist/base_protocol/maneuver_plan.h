#pragma once
/// @file A maneuver as the C167 executes it: validated constant-curvature segments, and the
/// planned pose at a given progress (for the execute_maneuver feedback).
#include <cstdint>
#include <string>
#include <vector>

#include "rover_turn_assist/base_protocol/odometry.h"

namespace rover_turn_assist::base_protocol
{
/// One segment as received (fields of rover_turn_assist/ManeuverSegment, without ROS types).
struct ManeuverSegmentSpec
{
  std::uint8_t type = 0;       ///< 0 = ARC, 1 = STRAIGHT
  std::int8_t direction = 1;   ///< +1 forward, -1 reverse
  double steering_rad = 0.0;   ///< virtual centre-wheel angle
  double curvature_1pm = 0.0;  ///< tan(steering) / wheelbase, signed
  double length_m = 0.0;       ///< >= 0
};

/// A segment ready for the C167.
struct PlannedSegment
{
  double distance_m = 0.0;  ///< signed (reverse < 0), |distance| >= 1 mm
  double steering_rad = 0.0;
  double curvature_1pm = 0.0;  ///< tan(steering_rad) / wheelbase
};

/// Limits a maneuver must respect.
struct ManeuverLimits
{
  double wheelbase_m = 0.4;
  double max_steering_rad = 0.45;  ///< virtual centre wheel
  /// |tan(steering)/wheelbase - curvature| allowed between the two fields of a segment [1/m]
  double curvature_consistency_1pm = 1e-3;
};

/// Check every segment and convert. Segments shorter than 0.5 mm (below the wire resolution) are
/// dropped. @throw DataError naming the first bad segment (index, field, value, limit): non-finite
/// values, negative length, bad type/direction, |steering| or |curvature| above the limits,
/// curvature inconsistent with steering, a STRAIGHT with non-zero steering, or nothing to drive.
std::vector<PlannedSegment> planManeuver(const std::vector<ManeuverSegmentSpec>& segments,
                                         const ManeuverLimits& limits);

/// Total path length of the plan [m].
double planLength(const std::vector<PlannedSegment>& plan);

/// Pose of base_link after driving progress_m [m] (clamped to [0, planLength]) along the plan,
/// relative to the plan's start pose.
PlanarPose plannedPoseAt(const std::vector<PlannedSegment>& plan, double progress_m);
}  // namespace rover_turn_assist::base_protocol
