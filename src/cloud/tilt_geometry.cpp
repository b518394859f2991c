#include "rover_turn_assist/cloud/tilt_geometry.h"

#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
TiltUnitModel tiltUnitModel(const common::VehicleGeometry& geometry)
{
  TiltUnitModel m;
  const Eigen::Vector3d axis = geometry.tilt_axis.normalized();
  // The closed form is written for the thesis' servo axis y2; any other axis needs a different formula.
  if ((axis - Eigen::Vector3d::UnitY()).norm() < 1e-9)
    m.axis_sign = 1.0;
  else if ((axis + Eigen::Vector3d::UnitY()).norm() < 1e-9)
    m.axis_sign = -1.0;
  else
    throw ConfigError("tilt_joint axis must be +y or -y of its origin frame for the thesis' closed form");
  m.R_base_servo = geometry.T_base_tilt_base.linear() * geometry.T_tilt_base_tilt0.linear();
  m.servo_origin_base_m = geometry.T_base_tilt_base * geometry.T_tilt_base_tilt0.translation();
  m.offset_abc_m = geometry.T_tilt_laser.translation();
  m.R_mount = geometry.T_tilt_laser.linear();
  return m;
}

Eigen::Vector3d closedFormPoint(const TiltUnitModel& model, double range_m, double beam_angle_rad, double tilt_rad)
{
  const double theta = M_PI / 2.0 - beam_angle_rad;
  // The thesis' alpha turns about +y2; a joint axis of -y turns the other way.
  const double alpha = model.axis_sign * tilt_rad;
  const double a = model.offset_abc_m.x(), b = model.offset_abc_m.y(), c = model.offset_abc_m.z();
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  // eq. 3.1 in the sensor frame, then the misaligned sensor's frame turned into the servo's
  // rotating frame (the thesis' T32 of eq. 3.9 and 3.12, inverted).
  const Eigen::Vector3d p = model.R_mount * Eigen::Vector3d(range_m * std::sin(theta), range_m * std::cos(theta), 0.0);
  // eq. 3.4: P2 = T21 * p with T21 = R_y(alpha) * Trans(a, b, c) (eq. 3.2); p.z() is 0 for an
  // aligned sensor, which leaves the thesis' expression.
  const Eigen::Vector3d p2(ca * (p.x() + a) + sa * (p.z() + c), p.y() + b, -sa * (p.x() + a) + ca * (p.z() + c));
  // eq. 3.5 adds h to z; the servo frame's horizontal position and orientation complete the pose.
  return model.R_base_servo * p2 + model.servo_origin_base_m;
}

Eigen::Matrix3d MountCorrection::rotation() const
{
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

MountCorrection MountCorrection::fromRotation(const Eigen::Matrix3d& R, double z_offset_m)
{
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2].
  MountCorrection c;
  c.roll_rad = std::atan2(R(2, 1), R(2, 2));
  c.pitch_rad = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  c.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  c.z_offset_m = z_offset_m;
  return c;
}

common::VehicleGeometry applyMountCorrection(const common::VehicleGeometry& geometry, const MountCorrection& correction)
{
  common::VehicleGeometry g = geometry;
  g.T_tilt_laser.linear() = geometry.T_tilt_laser.linear() * correction.rotation();
  g.T_tilt_base_tilt0.translation().z() += correction.z_offset_m;
  return g;
}

MountCorrection composeCorrection(const MountCorrection& previous, const MountCorrection& error)
{
  return MountCorrection::fromRotation(previous.rotation() * error.rotation(), previous.z_offset_m + error.z_offset_m);
}
}  // namespace rover_turn_assist::cloud
