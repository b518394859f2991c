#pragma once
/// @file The thesis' closed-form transform of a tilted laser ray (thesis §3.2, eq. 3.1-3.5) and the
/// mount correction that calibration adds to tilt_joint's origin (thesis §3.3.3).
#include <Eigen/Geometry>

#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::cloud
{
/// The tilting unit in the thesis' terms, derived from the URDF.
/// Thesis frame O2 (servo, not rotating) = tilt_joint's origin frame; its y axis is the servo axis.
struct TiltUnitModel
{
  Eigen::Matrix3d R_base_servo = Eigen::Matrix3d::Identity();  ///< orientation of O2 in base_link
  Eigen::Vector3d servo_origin_base_m = Eigen::Vector3d::Zero(); ///< O2 in base_link; z is the thesis' h [m]
  /// Thesis [a, b, c]: laser origin O1 in the rotating servo frame, O2 on the axis [m].
  Eigen::Vector3d offset_abc_m = Eigen::Vector3d::Zero();
  /// +1 if tilt_joint's axis is +y of O2, -1 if it is -y (this rover: positive tilt = pitched up).
  double axis_sign = -1.0;
};

/// Build the thesis model of the rover's tilting unit.
/// @param geometry rover geometry (tilt_joint's origin, including any mount correction).
/// @param offset_abc_m laser origin relative to the servo axis in the rotating frame [m]; the URDF
///        puts the laser link on the joint, so 0 for urdf/outdoor_merlin.urdf.
/// @throw ConfigError if tilt_joint's axis is not the y axis of its origin frame (the thesis' servo axis).
TiltUnitModel tiltUnitModel(const common::VehicleGeometry& geometry,
                            const Eigen::Vector3d& offset_abc_m = Eigen::Vector3d::Zero());

/// Thesis eq. 3.1-3.5: one ray in base_link.
/// @param range_m measured range r [m].
/// @param beam_angle_rad REP-103 beam angle in the laser frame (from +x, counter-clockwise) [rad];
///        the thesis' theta (from +y) is pi/2 - beam_angle_rad.
/// @param tilt_rad tilt_joint position (positive = pitched up) [rad].
/// @return the point in base_link [m].
Eigen::Vector3d closedFormPoint(const TiltUnitModel& model, double range_m, double beam_angle_rad, double tilt_rad);

/// Correction of the laser mount, stored in config/calibration.yaml and applied by
/// scripts/calibrated_urdf to tilt_joint's origin: rotation Rz(yaw) * Rx(roll) applied before the
/// URDF's own origin rotation, and z_offset_m added to the origin's z.
struct MountCorrection
{
  double roll_rad = 0.0;    ///< rotation about tilt_base x [rad]
  double yaw_rad = 0.0;     ///< rotation about tilt_base z [rad]
  double z_offset_m = 0.0;  ///< added to tilt_joint's origin z [m]

  /// Rz(yaw) * Rx(roll).
  Eigen::Matrix3d rotation() const;
};

/// The geometry the URDF would give after scripts/calibrated_urdf applied correction.
common::VehicleGeometry applyMountCorrection(const common::VehicleGeometry& geometry, const MountCorrection& correction);

/// The correction after a calibration measured a further error relative to a geometry that already
/// contained `previous`: rotation Rz(yaw_error) * Rx(roll_error) * previous.rotation() (re-expressed
/// as roll and yaw; the pitch that composing two small rotations creates, of the order of
/// roll * yaw / 2, is dropped), z offset previous.z_offset_m - height_error_m.
/// @param roll_error_rad, yaw_error_rad the misalignment found (see MountCalibrationResult) [rad].
/// @param height_error_m measured floor height minus the expected one [m].
MountCorrection composeCorrection(const MountCorrection& previous, double roll_error_rad, double yaw_error_rad,
                                  double height_error_m);
}  // namespace rover_turn_assist::cloud
