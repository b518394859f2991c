#pragma once
/// @file Projection of one planar laser scan into a fixed frame with per-ray pose interpolation.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace rover_turn_assist::cloud
{
/// The geometry and ranges of one scan (REP-117: NaN = error, +Inf = no return, -Inf = too close).
struct ScanRays
{
  double angle_min_rad = 0.0;        ///< beam angle of ranges_m[0] in the laser frame [rad]
  double angle_increment_rad = 0.0;  ///< beam angle step [rad]
  double time_increment_s = 0.0;     ///< time between two rays [s]
  double range_min_m = 0.0;          ///< shorter ranges are not points [m]
  double range_max_m = 0.0;          ///< longer ranges are not points [m]
  std::vector<float> ranges_m;
};

/// One point of a sweep cloud.
struct SweepPoint
{
  float x = 0.0f, y = 0.0f, z = 0.0f;  ///< position in the cloud's fixed frame [m]
  float tilt_rad = 0.0f;               ///< tilt_joint position when the ray was measured [rad]
  float time_offset_s = 0.0f;          ///< ray time minus the reference stamp (scan or sweep) [s]
};

/// Laser pose and tilt at the first and the last ray of a scan; rays in between are interpolated
/// linearly in time (translation and tilt linearly, rotation by slerp), as laser_geometry's
/// high-fidelity projection does.
struct ScanPoses
{
  Eigen::Isometry3d T_fixed_laser_first = Eigen::Isometry3d::Identity();  ///< laser in the fixed frame, first ray
  Eigen::Isometry3d T_fixed_laser_last = Eigen::Isometry3d::Identity();   ///< laser in the fixed frame, last ray
  double tilt_first_rad = 0.0;
  double tilt_last_rad = 0.0;
};

/// The laser pose and tilt at one ray of a scan.
struct PoseKnot
{
  std::size_t ray = 0;  ///< index into ScanRays::ranges_m
  Eigen::Isometry3d T_fixed_laser = Eigen::Isometry3d::Identity();
  double tilt_rad = 0.0;
};

/// Mixed pixels (veiling points): where the beam spot straddles a depth edge (a rock's rim
/// against the ground behind it) the URG-04LX reports a range between the two surfaces, a point
/// floating in the air behind the edge, which the elevation map turns into an obstacle beside
/// the real one. Such a point and its neighbouring ray's point lie on a line the laser sees far
/// more grazing than any surface it measures well. As laser_filters' ScanShadowsFilter (window
/// 1): a finite ray is set to NaN where the angle at its point between the way back to the laser
/// and the line to either neighbour's point is below min_angle_rad or above pi - min_angle_rad.
/// Decided on the ranges as given (a dropped ray still counts as the neighbour of the next).
/// Ranges outside [range_min_m, range_max_m] are no neighbours. min_angle_rad 0 drops nothing.
/// @return the number of rays dropped. @throw DataError if min_angle_rad is not in [0, pi/2).
std::size_t dropMixedPixels(ScanRays& scan, double min_angle_rad);

/// Ray indices of the knots for a scan of n rays: every stride-th ray and the last one, so that
/// the pose is looked up at most stride - 1 rays away from any ray. @throw DataError if stride == 0.
std::vector<std::size_t> knotRays(std::size_t n, std::size_t stride);

/// As projectScan(ScanPoses) with the pose known at several rays: rays between two knots are
/// interpolated between those two (translation and tilt linearly, rotation by slerp), so a tilt
/// that changes speed during the scan (a servo starting, stopping, or stepping between set-points)
/// is followed knot by knot.
/// @param knots sorted by ray, strictly increasing, the first at ray 0 and the last at the last ray
///        (one knot for a one-ray scan).
/// @throw DataError if the knots do not cover the scan that way.
std::size_t projectScan(const ScanRays& scan, const std::vector<PoseKnot>& knots, std::vector<SweepPoint>& out);

/// Append the valid rays of a scan to out. Non-finite ranges and ranges outside
/// [range_min_m, range_max_m] are skipped. time_offset_s of a point = index * time_increment_s.
/// @param[in] scan ranges in the laser frame.
/// @param[in] poses laser poses in the fixed frame at the first and last ray.
/// @param[out] out points in the fixed frame (appended).
/// @return the number of points appended.
std::size_t projectScan(const ScanRays& scan, const ScanPoses& poses, std::vector<SweepPoint>& out);
}  // namespace rover_turn_assist::cloud
