#include "rover_turn_assist/cloud/tilt_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rc = rover_turn_assist::cloud;
using rover_turn_assist::ConfigError;
using rover_turn_assist::common::vehicleGeometryFromUrdfFile;

namespace
{
const std::string URDF = std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf";
constexpr double DEG = M_PI / 180.0;

// The thesis' matrices written out: T21 = R_y(alpha) * Trans(a, b, c) (eq. 3.2).
Eigen::Vector3d thesisMatrices(double r, double theta, double alpha, const Eigen::Vector3d& abc)
{
  Eigen::Matrix4d rot;
  rot << std::cos(alpha), 0, std::sin(alpha), 0, 0, 1, 0, 0, -std::sin(alpha), 0, std::cos(alpha), 0, 0, 0, 0, 1;
  Eigen::Matrix4d trans = Eigen::Matrix4d::Identity();
  trans.block<3, 1>(0, 3) = abc;
  const Eigen::Vector4d p(r * std::sin(theta), r * std::cos(theta), 0, 1);
  return (rot * trans * p).head<3>();
}
}  // namespace

TEST(TiltGeometry, ClosedFormMatchesTheLaserPoseOfTheUrdf)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  const auto m = rc::tiltUnitModel(g);
  EXPECT_EQ(m.axis_sign, -1.0);
  EXPECT_NEAR(m.servo_origin_base_m.z(), 0.35, 1e-12);  // the thesis' h
  for (double tilt : {-40.0 * DEG, -12.0 * DEG, 0.0, 10.0 * DEG})
    for (double beam : {-2.0, -0.3, 0.0, 1.1, 2.09})
    {
      const double r = 2.345;
      const Eigen::Vector3d expected = g.laserPose(tilt) * Eigen::Vector3d(r * std::cos(beam), r * std::sin(beam), 0);
      EXPECT_LT((rc::closedFormPoint(m, r, beam, tilt) - expected).norm(), 1e-12);
    }
}

TEST(TiltGeometry, PositiveTiltLooksUp)
{
  const auto m = rc::tiltUnitModel(vehicleGeometryFromUrdfFile(URDF));
  EXPECT_GT(rc::closedFormPoint(m, 1.0, 0.0, 10.0 * DEG).z(), 0.35);
  EXPECT_LT(rc::closedFormPoint(m, 1.0, 0.0, -40.0 * DEG).z(), 0.35);
}

TEST(TiltGeometry, ClosedFormWithOffsetMatchesTheThesisMatrices)
{
  rc::TiltUnitModel m;
  m.axis_sign = 1.0;  // the thesis' own convention: alpha about +y2
  m.offset_abc_m = Eigen::Vector3d(0.03, -0.01, 0.05);
  m.servo_origin_base_m = Eigen::Vector3d(0.0, 0.0, 0.4);
  for (double alpha : {-0.5, 0.0, 0.2})
    for (double theta : {-1.0, 0.0, 0.7})
    {
      const double beam = M_PI / 2 - theta;
      const Eigen::Vector3d expected = thesisMatrices(1.7, theta, alpha, m.offset_abc_m) + Eigen::Vector3d(0, 0, 0.4);
      EXPECT_LT((rc::closedFormPoint(m, 1.7, beam, alpha) - expected).norm(), 1e-12);
    }
}

TEST(TiltGeometry, RejectsAServoAxisOtherThanY)
{
  auto g = vehicleGeometryFromUrdfFile(URDF);
  g.tilt_axis = Eigen::Vector3d::UnitX();
  EXPECT_THROW(rc::tiltUnitModel(g), ConfigError);
}

TEST(TiltGeometry, MountCorrectionIsAppliedAfterTheTilt)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  rc::MountCorrection c;
  c.roll_rad = 2.0 * DEG;
  c.pitch_rad = -0.7 * DEG;
  c.yaw_rad = 1.5 * DEG;
  c.z_offset_m = 0.01;
  const auto gc = rc::applyMountCorrection(g, c);
  const double tilt = -0.3;
  // The sensor is misaligned relative to the servo axis: the correction turns with the tilt.
  const Eigen::Isometry3d expected = g.T_base_tilt_base * Eigen::Translation3d(0, 0, 0.01) *
                                     Eigen::AngleAxisd(tilt, -Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(c.pitch_rad, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(c.roll_rad, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(gc.laserPose(tilt).isApprox(expected, 1e-12));
}

// Thesis eq. 3.1-3.5 with the sensor misaligned on its bracket and offset from the axis.
TEST(TiltGeometry, ClosedFormIncludesTheMountMisalignmentAndOffset)
{
  auto g = vehicleGeometryFromUrdfFile(URDF);
  g.T_tilt_laser.translation() = Eigen::Vector3d(0.03, -0.01, 0.05);
  rc::MountCorrection c;
  c.roll_rad = 2.0 * DEG;
  c.pitch_rad = 0.4 * DEG;
  c.yaw_rad = 1.5 * DEG;
  const auto gc = rc::applyMountCorrection(g, c);
  const auto m = rc::tiltUnitModel(gc);
  EXPECT_TRUE(m.R_mount.isApprox(c.rotation(), 1e-12));
  EXPECT_TRUE(m.offset_abc_m.isApprox(Eigen::Vector3d(0.03, -0.01, 0.05), 1e-12));
  for (double tilt : {-40.0 * DEG, -12.0 * DEG, 10.0 * DEG})
    for (double beam : {-2.0, 0.0, 1.1})
    {
      const double r = 2.345;
      const Eigen::Vector3d expected = gc.laserPose(tilt) * Eigen::Vector3d(r * std::cos(beam), r * std::sin(beam), 0);
      EXPECT_LT((rc::closedFormPoint(m, r, beam, tilt) - expected).norm(), 1e-12);
    }
}

TEST(TiltGeometry, RotationDecomposesIntoUrdfRollPitchYaw)
{
  rc::MountCorrection c;
  c.roll_rad = 0.03;
  c.pitch_rad = -0.01;
  c.yaw_rad = 0.02;
  const auto back = rc::MountCorrection::fromRotation(c.rotation(), 0.004);
  EXPECT_NEAR(back.roll_rad, c.roll_rad, 1e-12);
  EXPECT_NEAR(back.pitch_rad, c.pitch_rad, 1e-12);
  EXPECT_NEAR(back.yaw_rad, c.yaw_rad, 1e-12);
  EXPECT_EQ(back.z_offset_m, 0.004);
}

TEST(TiltGeometry, ComposedCorrectionEqualsApplyingBothInTurn)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  rc::MountCorrection first, second;
  first.roll_rad = 0.03;
  first.pitch_rad = 0.01;
  first.yaw_rad = -0.02;
  first.z_offset_m = 0.004;
  second.roll_rad = -0.005;
  second.pitch_rad = 0.002;
  second.yaw_rad = 0.007;
  second.z_offset_m = -0.001;
  // A calibration run on a robot_description that already holds `first` measures `second`.
  const auto both = rc::applyMountCorrection(rc::applyMountCorrection(g, first), second);
  const auto composed = rc::applyMountCorrection(g, rc::composeCorrection(first, second));
  for (double tilt : {-0.6, 0.0, 0.17})
    EXPECT_TRUE(composed.laserPose(tilt).isApprox(both.laserPose(tilt), 1e-12)) << tilt;
  // Composing a correction with its inverse leaves none.
  const auto inverse = rc::MountCorrection::fromRotation(first.rotation().transpose(), -first.z_offset_m);
  const auto none = rc::composeCorrection(first, inverse);
  EXPECT_NEAR(none.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(none.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(none.yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(none.z_offset_m, 0.0, 1e-12);
}
