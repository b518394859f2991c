#pragma once
/// @file The thesis' closed-form transform of a tilted laser ray (thesis §3.2, eq. 3.1-3.5, with the
/// mount misalignment of §3.3.3) and the mount correction that calibration adds to the URDF.
#include <Eigen/Geometry>

#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::cloud
{
/// The tilting unit in the thesis' terms, derived from the URDF.
/// Thesis frame O2 (servo, not rotating) = tilt_joint's origin frame; its y axis is the servo axis.
/// Thesis frame O1 (sensor, rotating) = the laser frame, on laser_mount_joint.
struct TiltUnitModel
{
  Eigen::Matrix3d R_base_servo = Eigen::Matrix3d::Identity();     ///< orientation of O2 in base_link
  Eigen::Vector3d servo_origin_base_m = Eigen::Vector3d::Zero();  ///< O2 in base_link; z is the thesis' h [m]
  /// Thesis [a, b, c]: laser origin O1 in the rotating servo frame (laser_mount_joint's xyz) [m].
  Eigen::Vector3d offset_abc_m = Eigen::Vector3d::Zero();
  /// Misalignment of the sensor relative to the servo axis (laser_mount_joint's rotation; thesis
  /// eq. 3.9 and 3.12 undo it): laser frame -> rotating servo frame.
  Eigen::Matrix3d R_mount = Eigen::Matrix3d::Identity();
  /// +1 if tilt_joint's axis is +y of O2, -1 if it is -y (this rover: positive tilt = pitched up).
  double axis_sign = -1.0;
};

/// Build the thesis model of the rover's tilting unit (tilt_joint and laser_mount_joint).
/// @throw ConfigError if tilt_joint's axis is not the y axis of its origin frame (the thesis' servo axis).
TiltUnitModel tiltUnitModel(const common::VehicleGeometry& geometry);

/// Thesis eq. 3.1-3.5: one ray in base_link.
/// @param range_m measured range r [m].
/// @param beam_angle_rad REP-103 beam angle in the laser frame (from +x, counter-clockwise) [rad];
///        the thesis' theta (from +y) is pi/2 - beam_angle_rad.
/// @param tilt_rad tilt_joint position (positive = pitched up) [rad].
/// @return the point in base_link [m].
Eigen::Vector3d closedFormPoint(const TiltUnitModel& model, double range_m, double beam_angle_rad, double tilt_rad);

/// Correction of the laser mount, stored in config/calibration.yaml and applied by
/// scripts/calibrated_urdf: the rotation Rz(yaw) * Ry(pitch) * Rx(roll) (URDF rpy order) is applied
/// after laser_mount_joint's own origin rotation, i.e. about the axes of the laser frame, and
/// z_offset_m is added to tilt_joint's origin z (the height of the servo axis).
struct MountCorrection
{
  double roll_rad = 0.0;    ///< about the laser's x axis (thesis alpha) [rad]
  double pitch_rad = 0.0;   ///< about the laser's y axis, parallel to the servo axis: a tilt zero offset [rad]
  double yaw_rad = 0.0;     ///< about the laser's z axis (thesis beta) [rad]
  double z_offset_m = 0.0;  ///< added to tilt_joint's origin z [m]

  /// Rz(yaw) * Ry(pitch) * Rx(roll).
  Eigen::Matrix3d rotation() const;
  /// The correction with this rotation (decomposed into URDF roll, pitch, yaw) and z offset.
  static MountCorrection fromRotation(const Eigen::Matrix3d& rotation, double z_offset_m);
};

/// The geometry the URDF would give after scripts/calibrated_urdf applied correction.
common::VehicleGeometry applyMountCorrection(const common::VehicleGeometry& geometry,
                                             const MountCorrection& correction);

/// The correction after a calibration measured a further error relative to a geometry that already
/// contained `previous`: rotation previous.rotation() * error.rotation() (the error is measured in
/// the corrected laser frame), z offset previous.z_offset_m + error.z_offset_m.
MountCorrection composeCorrection(const MountCorrection& previous, const MountCorrection& error);
}  // namespace rover_turn_assist::cloud
