#pragma once
/// @file Laser mount calibration from one sweep of a flat horizontal floor (thesis §3.3.3).
///
/// Model: the real tilt_joint origin rotation is R_err * R_model with R_err = Rz(yaw) * Rx(roll), a
/// rotation about tilt_joint's origin before the tilt. A cloud computed with R_model is then the
/// true scene rotated by R_err^-1 about that origin, so
///  - roll (thesis alpha, eq. 3.10) follows from the fitted floor normal n (in tilt_base):
///    roll = atan2(n_y, n_z);
///  - yaw (thesis beta, eq. 3.11) turns the cloud about the vertical, which leaves an unbounded
///    floor unchanged: it is only observable from a straight edge where non-floor returns begin
///    (a wall or step ahead, perpendicular to base_link x). After levelling, the edge's direction d
///    in the horizontal plane gives yaw = atan2(d_x, d_y).
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::cloud
{
struct MountCalibrationConfig
{
  double max_range_m = 3.0;               ///< floor points farther than this from the laser (horizontally) are ignored [m]
  double floor_search_height_m = 0.3;     ///< floor candidates lie within +-this of z = 0 in base_link [m]
  double floor_threshold_m = 0.02;        ///< RANSAC inlier distance from the floor plane [m]
  double max_floor_tilt_rad = 0.17;       ///< largest angle between the floor normal and tilt_base z [rad]
  std::size_t min_floor_points = 500;     ///< fewer floor inliers: failure
  double min_floor_fraction = 0.6;        ///< floor inliers / points within edge_min_height_m of the plane below this: "not planar"
  double max_residual_rms_m = 0.01;       ///< RMS of the inliers from the plane above this: "not planar" [m]
  bool estimate_yaw = true;               ///< false: yaw is reported as 0 and needs no edge
  double edge_min_height_m = 0.05;        ///< edge points lie this far above the floor at least [m]
  double edge_max_height_m = 0.5;         ///< ... and at most [m]
  double max_edge_distance_m = 4.0;       ///< edge points lie at most this far ahead of the laser [m]
  double edge_threshold_m = 0.02;         ///< RANSAC inlier distance from the edge line [m]
  double max_yaw_rad = 0.17;              ///< largest angle between the edge and base_link y [rad]
  std::size_t min_edge_points = 100;      ///< fewer edge inliers: failure (yaw unobservable)
  int max_iterations = 2000;              ///< RANSAC iterations (plane and line)
};

/// Outcome of one calibration (fields as in srv/CalibrateMount.srv).
struct MountCalibrationResult
{
  bool success = false;
  std::string message;          ///< why it failed, or a summary
  double roll_rad = 0.0;        ///< misalignment about tilt_base x [rad]
  double yaw_rad = 0.0;         ///< misalignment about tilt_base z [rad]
  double pitch_rad = 0.0;       ///< floor tilt about y, i.e. a tilt zero offset (reported, not corrected) [rad]
  double height_error_m = 0.0;  ///< floor height in base_link (after levelling) minus 0 [m]
  double residual_rms_m = 0.0;  ///< RMS distance of the floor inliers from the fitted plane [m]
  std::size_t inlier_count = 0; ///< floor inliers
  std::size_t edge_inlier_count = 0;
};

/// @throw ConfigError naming the first invalid field.
void validate(const MountCalibrationConfig& config);

/// Estimate the mount misalignment from a sweep taken with the rover standing still on a flat
/// horizontal floor. Bad data never throws: it yields success = false with the reason.
/// @param points_base sweep points in base_link [m] (non-finite points are ignored).
/// @param geometry the geometry the cloud was computed with (tilt_joint origin = tilt_base -> laser at tilt 0).
/// @throw ConfigError if config is invalid.
MountCalibrationResult calibrateMount(const std::vector<Eigen::Vector3d>& points_base,
                                      const common::VehicleGeometry& geometry, const MountCalibrationConfig& config);
}  // namespace rover_turn_assist::cloud
