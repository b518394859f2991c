#pragma once
/// @file Laser mount calibration from one sweep of a flat horizontal floor (thesis §3.3.3).
///
/// Model (thesis Fig. 3.6, 3.8): the sensor is misaligned relative to the servo axis, i.e. the true
/// laser frame is the modelled one turned by R = Rz(yaw) * Ry(pitch) * Rx(roll) after the tilt
/// (laser_mount_joint), and the servo axis may sit higher or lower than modelled. Seen through the
/// model, the scan at depression delta puts the floor at, to first order,
///   z = -y (roll cos(delta) + yaw sin(delta)) + pitch x + e
/// (x, y from the laser, e the height error): roll tilts the floor sideways (thesis eq. 3.10), yaw
/// adds a sideways tilt that grows with the depression, pitch (a tilt zero offset) tilts it along
/// x. The sweep covers many depressions, so all three angles and the height follow from the floor
/// alone. They are found exactly (no small-angle approximation) by least squares of the floor
/// points' z over the tilted scans: every point is taken back into its scan's modelled laser frame
/// and projected again with the candidate correction.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::cloud
{
struct MountCalibrationConfig
{
  double max_range_m = 3.0;            ///< floor points farther than this from the laser (horizontally) are ignored [m]
  double floor_search_height_m = 0.3;  ///< floor candidates lie within +-this of z = 0 in base_link [m]
  double floor_threshold_m = 0.02;     ///< inlier distance from the floor [m]
  double max_floor_tilt_rad = 0.17;    ///< largest angle between the uncorrected floor's normal and base_link z [rad]
  std::size_t min_floor_points = 500;  ///< fewer floor inliers: failure
  double floor_band_m = 0.05;          ///< candidates within this of the floor count as floor level [m]
  double min_floor_fraction = 0.6;     ///< floor inliers / floor-level candidates below this: "not planar"
  double max_residual_rms_m = 0.01;    ///< RMS of the inliers from the floor above this: "not planar" [m]
  double max_angle_std_rad = 5e-4;     ///< standard deviation of roll, pitch or yaw above this: "unobservable" [rad]
  int max_iterations = 2000;           ///< RANSAC iterations of the initial plane
};

/// One return of the sweep: the point as the cloud was computed and the tilt it was measured at.
struct TiltedPoint
{
  Eigen::Vector3d point_base = Eigen::Vector3d::Zero();  ///< in base_link [m]
  double tilt_rad = 0.0;                                 ///< tilt_joint position [rad]
};

/// Outcome of one calibration (fields as in srv/CalibrateMount.srv).
struct MountCalibrationResult
{
  bool success = false;
  std::string message;          ///< why it failed, or a summary
  double roll_rad = 0.0;        ///< misalignment about the laser's x axis (thesis alpha) [rad]
  double pitch_rad = 0.0;       ///< misalignment about the laser's y axis (a tilt zero offset) [rad]
  double yaw_rad = 0.0;         ///< misalignment about the laser's z axis (thesis beta) [rad]
  double height_error_m = 0.0;  ///< floor height seen through the model minus 0 (the servo axis is this much lower) [m]
  double residual_rms_m = 0.0;  ///< RMS distance of the floor inliers from the floor after the correction [m]
  std::size_t inlier_count = 0;  ///< floor inliers

  /// The correction to compose with the model's (composeCorrection).
  MountCorrection correction() const;
};

/// @throw ConfigError naming the first invalid field.
void validate(const MountCalibrationConfig& config);

/// Estimate the mount misalignment from a sweep taken with the rover standing still on a flat
/// horizontal floor (z = 0 in base_link). Bad data never throws: it yields success = false with the reason.
/// @param points sweep returns (non-finite ones are ignored).
/// @param geometry the geometry the cloud was computed with.
/// @throw ConfigError if config is invalid.
MountCalibrationResult calibrateMount(const std::vector<TiltedPoint>& points, const common::VehicleGeometry& geometry,
                                      const MountCalibrationConfig& config);
}  // namespace rover_turn_assist::cloud
