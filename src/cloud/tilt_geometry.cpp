#include "rover_turn_assist/cloud/tilt_geometry.h"

#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
TiltUnitModel tiltUnitModel(const common::VehicleGeometry& geometry, const Eigen::Vector3d& offset_abc_m)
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
  m.R_base_servo = geometry.T_base_tilt_base.linear() * geometry.T_tilt_base_laser0.linear();
  m.servo_origin_base_m = geometry.T_base_tilt_base * geometry.T_tilt_base_laser0.translation();
  m.offset_abc_m = offset_abc_m;
  return m;
}

Eigen::Vector3d closedFormPoint(const TiltUnitModel& model, double range_m, double beam_angle_rad, double tilt_rad)
{
  const double theta = M_PI / 2.0 - beam_angle_rad;
  // The thesis' alpha turns about +y2; a joint axis of -y turns the other way.
  const double alpha = model.axis_sign * tilt_rad;
  const double r = range_m, a = model.offset_abc_m.x(), b = model.offset_abc_m.y(), c = model.offset_abc_m.z();
  const double sa = std::sin(alpha), ca = std::cos(alpha), st = std::sin(theta), ct = std::cos(theta);
  // eq. 3.4: P2 = T21 * P with P = (r sin(theta), r cos(theta), 0) (eq. 3.1)
  const Eigen::Vector3d p2(r * st * ca + a * ca + c * sa, r * ct + b, -r * st * sa - a * sa + c * ca);
  // eq. 3.5 adds h to z; the servo frame's horizontal position and orientation complete the pose.
  return model.R_base_servo * p2 + model.servo_origin_base_m;
}

Eigen::Matrix3d MountCorrection::rotation() const
{
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

common::VehicleGeometry applyMountCorrection(const common::VehicleGeometry& geometry, const MountCorrection& correction)
{
  common::VehicleGeometry g = geometry;
  g.T_tilt_base_laser0.linear() = correction.rotation() * geometry.T_tilt_base_laser0.linear();
  g.T_tilt_base_laser0.translation().z() += correction.z_offset_m;
  return g;
}

MountCorrection composeCorrection(const MountCorrection& previous, double roll_error_rad, double yaw_error_rad,
                                  double height_error_m)
{
  MountCorrection error;
  error.roll_rad = roll_error_rad;
  error.yaw_rad = yaw_error_rad;
  const Eigen::Matrix3d R = error.rotation() * previous.rotation();
  // URDF rpy convention R = Rz(yaw) Ry(pitch) Rx(roll).
  MountCorrection out;
  out.roll_rad = std::atan2(R(2, 1), R(2, 2));
  out.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  out.z_offset_m = previous.z_offset_m - height_error_m;
  return out;
}
}  // namespace rover_turn_assist::cloud
