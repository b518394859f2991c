#include "rover_turn_assist/cloud/calibration_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rc = rover_turn_assist::cloud;

namespace
{
std::string tempPath(const char* name) { return "/tmp/cloud_test_" + std::to_string(getpid()) + "_" + name; }

// Runs scripts/calibrated_urdf on the shipped URDF; returns its exit status (stderr not captured).
int calibratedUrdf(const std::string& calibration, std::string& urdf)
{
  const std::string src = RTA_SOURCE_DIR;
  const std::string cmd = "/usr/bin/python3 " + src + "/scripts/calibrated_urdf " + src + "/urdf/outdoor_merlin.urdf " +
                          calibration + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe)
    return -1;
  urdf.clear();
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;)
    urdf.append(buf, n);
  return pclose(pipe);
}
}  // namespace

TEST(CalibrationFile, ShippedFileHasZeroCorrection)
{
  const auto c = rc::readMountCorrection(std::string(RTA_SOURCE_DIR) + "/config/calibration.yaml");
  EXPECT_EQ(c.roll_rad, 0.0);
  EXPECT_EQ(c.pitch_rad, 0.0);
  EXPECT_EQ(c.yaw_rad, 0.0);
  EXPECT_EQ(c.z_offset_m, 0.0);
}

TEST(CalibrationFile, WriteThenReadRoundTrips)
{
  const std::string path = tempPath("roundtrip.yaml");
  rc::MountCorrection c;
  c.roll_rad = -0.0349065850398866;
  c.pitch_rad = 0.00523598775598;
  c.yaw_rad = 0.0261799387799149;
  c.z_offset_m = -0.0042;
  rc::writeMountCorrection(path, c, "test");
  const auto r = rc::readMountCorrection(path);
  EXPECT_NEAR(r.roll_rad, c.roll_rad, 1e-12);
  EXPECT_NEAR(r.pitch_rad, c.pitch_rad, 1e-12);
  EXPECT_NEAR(r.yaw_rad, c.yaw_rad, 1e-12);
  EXPECT_NEAR(r.z_offset_m, c.z_offset_m, 1e-12);
  std::remove(path.c_str());
}

TEST(CalibrationFile, BadFilesAreConfigErrors)
{
  EXPECT_THROW(rc::readMountCorrection("/nonexistent/calibration.yaml"), rover_turn_assist::ConfigError);
  const std::string path = tempPath("bad.yaml");
  const std::string mount = "laser_mount_joint: {roll_rad: 0.01}\n";
  for (const std::string& text : std::vector<std::string>{
           // "tilt_joint\n", a scalar document, used to leak YAML::BadSubscript (calibration_file_fuzz)
           "other: 1\n", "tilt_joint\n", mount, mount + "tilt_joint: 3\n", "tilt_joint: {z_offset_m: 0}\n",
           mount + "tilt_joint: {z_offset_m: abc}\n", "laser_mount_joint: {yaw_rad: .nan}\ntilt_joint: {}\n",
           // the misalignment no longer sits in tilt_joint's origin: an old file must not read as zero
           "laser_mount_joint: {}\ntilt_joint: {roll_rad: 0.03, z_offset_m: 0}\n", mount + "tilt_joint: [\n"})
  {
    std::ofstream(path) << text;
    EXPECT_THROW(rc::readMountCorrection(path), rover_turn_assist::ConfigError) << text;
  }
  std::remove(path.c_str());
}

TEST(CalibrationFile, UnwritablePathIsAnIoError)
{
  EXPECT_THROW(rc::writeMountCorrection("/nonexistent/dir/c.yaml", rc::MountCorrection{}, "x"),
               rover_turn_assist::IoError);
}

// scripts/calibrated_urdf (what the launch files load as robot_description) and
// applyMountCorrection must describe the same laser pose.
TEST(CalibrationFile, CalibratedUrdfScriptMatchesApplyMountCorrection)
{
  const std::string src = RTA_SOURCE_DIR;
  const std::string cal = tempPath("script.yaml");
  rc::MountCorrection c;
  c.roll_rad = 0.035;
  c.pitch_rad = 0.012;
  c.yaw_rad = -0.026;
  c.z_offset_m = 0.007;
  rc::writeMountCorrection(cal, c, "test");
  std::string urdf;
  ASSERT_EQ(calibratedUrdf(cal, urdf), 0);
  const auto from_script = rover_turn_assist::common::vehicleGeometryFromUrdf(urdf);
  const auto expected = rc::applyMountCorrection(
      rover_turn_assist::common::vehicleGeometryFromUrdfFile(src + "/urdf/outdoor_merlin.urdf"), c);
  for (double tilt : {-0.6, 0.0, 0.17})
    EXPECT_TRUE(from_script.laserPose(tilt).isApprox(expected.laserPose(tilt), 1e-12)) << tilt;

  // The script reads the file as strictly as readMountCorrection.
  std::ofstream(cal) << "laser_mount_joint: {}\ntilt_joint: {roll_rad: 0.03}\n";
  EXPECT_NE(calibratedUrdf(cal, urdf), 0);
  std::remove(cal.c_str());
}
