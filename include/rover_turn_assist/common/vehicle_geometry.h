#pragma once
/// @file The rover's geometry, read from the URDF (urdf/outdoor_merlin.urdf) with urdfdom.
#include <Eigen/Geometry>
#include <string>

namespace rover_turn_assist::common
{
/// Everything the nodes need to know about the rover's shape. All lengths in metres, angles in
/// radians, expressed in base_link (rear-axle midpoint on the ground, x forward, z up).
struct VehicleGeometry
{
  double wheelbase_m = 0.0;  ///< rear axle to front steering axis
  double track_m = 0.0;      ///< distance between the left and right wheel centres
  double wheel_radius_m = 0.0;
  double max_steering_rad = 0.0;   ///< smallest magnitude of the steering joint limits
  double footprint_min_x_m = 0.0;  ///< chassis box extent along x (negative: behind the rear axle)
  double footprint_max_x_m = 0.0;
  double footprint_half_width_m = 0.0;
  double ground_clearance_m = 0.0;  ///< lowest point of the chassis box above the ground
  double height_m = 0.0;            ///< highest point of any collision geometry above the ground
  Eigen::Isometry3d T_base_tilt_base = Eigen::Isometry3d::Identity();   ///< servo housing in base_link
  Eigen::Isometry3d T_tilt_base_tilt0 = Eigen::Isometry3d::Identity();  ///< tilt_joint's origin: tilt_link at tilt 0
  Eigen::Vector3d tilt_axis = Eigen::Vector3d::UnitY();                 ///< tilt_joint axis in tilt_link
  Eigen::Isometry3d T_tilt_laser = Eigen::Isometry3d::Identity();       ///< laser in tilt_link (laser_mount_joint)
  double tilt_min_rad = 0.0;
  double tilt_max_rad = 0.0;

  double lengthM() const { return footprint_max_x_m - footprint_min_x_m; }
  double widthM() const { return 2.0 * footprint_half_width_m; }
  /// Minimum turning radius of the rear-axle midpoint, rho = L / tan(phi_max).
  double minTurningRadiusM() const;
  /// Radius of the smallest circle about base_link that contains the footprint.
  double circumscribedRadiusM() const;
  /// Radius of the smallest circle about the footprint centre that contains the footprint.
  double footprintCircleRadiusM() const;
  /// Widest hole (gap between two supporting edges, along the direction of travel) the rover
  /// drives over without touching its bottom and sinking no more than max_sink_m: a wheel of
  /// radius r resting on both edges of a gap g sinks s = r - sqrt(r^2 - g^2/4) between them, so
  /// g = 2 sqrt(2 r s - s^2) with s = min(max_sink_m, ground_clearance_m, r) (the chassis sinks as
  /// much and must stay above the edges). 0 if max_sink_m <= 0. Assumes rigid edges and wheels.
  double crossableGapM(double max_sink_m) const;
  /// Pose of the laser in base_link for a given tilt angle (REP-103, active transform):
  /// T_base_tilt_base * T_tilt_base_tilt0 * R(tilt_axis, tilt_rad) * T_tilt_laser.
  Eigen::Isometry3d laserPose(double tilt_rad) const;
};

/// Parse a URDF document. @throw ConfigError naming the missing link/joint or the bad value.
VehicleGeometry vehicleGeometryFromUrdf(const std::string& urdf_xml);
/// Read and parse a URDF file. @throw ConfigError if the file cannot be read or is invalid.
VehicleGeometry vehicleGeometryFromUrdfFile(const std::string& path);
}  // namespace rover_turn_assist::common
