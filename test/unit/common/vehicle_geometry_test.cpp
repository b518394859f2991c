#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

using rover_turn_assist::ConfigError;
using rover_turn_assist::common::vehicleGeometryFromUrdf;
using rover_turn_assist::common::vehicleGeometryFromUrdfFile;

namespace
{
const std::string URDF = std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf";
}

TEST(VehicleGeometry, ReadsThePlaceholderDimensions)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  EXPECT_NEAR(g.wheelbase_m, 0.40, 1e-9);
  EXPECT_NEAR(g.track_m, 0.36, 1e-9);
  EXPECT_NEAR(g.lengthM(), 0.62, 1e-9);
  EXPECT_NEAR(g.widthM(), 0.44, 1e-9);
  EXPECT_NEAR(g.max_steering_rad, 0.45, 1e-9);
  EXPECT_NEAR(g.minTurningRadiusM(), 0.40 / std::tan(0.45), 1e-9);
  EXPECT_NEAR(g.tilt_min_rad, -40.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(g.tilt_max_rad, 10.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(g.T_base_tilt_base.translation().x(), 0.45, 1e-9);
  EXPECT_NEAR(g.T_base_tilt_base.translation().z(), 0.35, 1e-9);
  EXPECT_GT(g.height_m, 0.35);
  EXPECT_NEAR(g.ground_clearance_m, 0.10, 1e-9);
}

TEST(VehicleGeometry, NegativeTiltLooksDown)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  const Eigen::Vector3d forward = g.laserPose(-0.5).linear() * Eigen::Vector3d::UnitX();
  EXPECT_LT(forward.z(), -0.4);
  EXPECT_GT(forward.x(), 0.8);
}

TEST(VehicleGeometry, RejectsBadDocuments)
{
  EXPECT_THROW(vehicleGeometryFromUrdf("<robot"), ConfigError);
  EXPECT_THROW(vehicleGeometryFromUrdf("<robot name='r'><link name='base_link'/></robot>"), ConfigError);
  EXPECT_THROW(vehicleGeometryFromUrdfFile("/nonexistent.urdf"), ConfigError);
}

namespace
{
std::string shippedUrdf()
{
  std::ifstream in(URDF);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shipped URDF with one joint's opening tag through its origin replaced.
std::string withJoint(const std::string& name, const std::string& replacement)
{
  std::string text = shippedUrdf();
  const auto j = text.find("<joint name=\"" + name + "\"");
  const auto e = text.find("</joint>", j);
  text.replace(j, e + 8 - j, replacement);
  return text;
}
}  // namespace

TEST(VehicleGeometry, LaserPoseIncludesTheLaserMount)
{
  // The thesis' sensor frame sits on the servo's bracket: offset and misalignment follow the tilt.
  const auto g = vehicleGeometryFromUrdf(
      withJoint("laser_mount_joint",
                "<joint name=\"laser_mount_joint\" type=\"fixed\"><parent link=\"tilt_link\"/>"
                "<child link=\"laser\"/><origin xyz=\"0.02 0 0.03\" rpy=\"0.1 0 0.2\"/></joint>"));
  const Eigen::Isometry3d mount = Eigen::Translation3d(0.02, 0, 0.03) *
                                  Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(g.T_tilt_laser.isApprox(mount, 1e-9));
  const Eigen::Isometry3d expected =
      Eigen::Translation3d(0.45, 0, 0.35) * Eigen::AngleAxisd(-0.5, -Eigen::Vector3d::UnitY()) * mount;
  EXPECT_TRUE(g.laserPose(-0.5).isApprox(expected, 1e-9));
}

TEST(VehicleGeometry, LaserMustHangOnAFixedJointFromTheTiltLink)
{
  EXPECT_THROW(vehicleGeometryFromUrdf(withJoint("laser_mount_joint", "")), ConfigError);
  EXPECT_THROW(
      vehicleGeometryFromUrdf(withJoint("laser_mount_joint",
                                        "<joint name=\"laser_mount_joint\" type=\"fixed\"><parent link=\"tilt_base\"/>"
                                        "<child link=\"laser\"/></joint>")),
      ConfigError);
}

TEST(VehicleGeometry, CrossableGapFromTheWheelRadius)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  // Wheel radius 0.075 m, sinking at most the 0.05 m step: 2 sqrt(2 * 0.075 * 0.05 - 0.05^2).
  EXPECT_NEAR(g.crossableGapM(0.05), 2.0 * std::sqrt(0.005), 1e-12);
  // A wheel resting on both edges of the gap sinks exactly the allowed depth.
  const double gap = g.crossableGapM(0.03), r = g.wheel_radius_m;
  EXPECT_NEAR(r - std::sqrt(r * r - gap * gap / 4.0), 0.03, 1e-12);
  // The chassis (0.10 m clearance) and the wheel diameter cap the sink.
  EXPECT_NEAR(g.crossableGapM(1.0), 2.0 * r, 1e-12);
  EXPECT_EQ(g.crossableGapM(0.0), 0.0);
}
