// calibration_mount.test / calibration_no_floor.test: the calibrate_mount service end to end.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "rover_turn_assist/CalibrateMount.h"
#include "rover_turn_assist/cloud/calibration_file.h"
#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rc = rover_turn_assist::cloud;

namespace
{
constexpr double DEG = M_PI / 180.0;

rover_turn_assist::CalibrateMount::Response callCalibrate()
{
  ros::NodeHandle nh;
  EXPECT_TRUE(ros::service::waitForService("calibrate_mount", ros::Duration(60.0)));
  rover_turn_assist::CalibrateMount srv;
  srv.request.write_file = true;
  EXPECT_TRUE(ros::service::call("calibrate_mount", srv));
  return srv.response;
}

std::string calibrationFile()
{
  std::string path;
  ros::NodeHandle("~").getParam("calibration_file", path);
  return path;
}
}  // namespace

TEST(MountCalibration, RecoversRollAndYawAndFlattensTheFloor)
{
  // Keep the latest cloud: the service answers from the sweep after the request.
  sensor_msgs::PointCloud2ConstPtr cloud;
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>(
      "sweep_cloud", 1, [&](const sensor_msgs::PointCloud2ConstPtr& c) { cloud = c; });
  ros::AsyncSpinner spinner(1);
  spinner.start();

  const auto res = callCalibrate();
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_NEAR(res.roll_rad / DEG, 2.0, 0.1);
  EXPECT_NEAR(res.yaw_rad / DEG, 1.5, 0.1);
  EXPECT_NEAR(res.pitch_rad / DEG, 0.0, 0.1);
  EXPECT_NEAR(res.height_error_m, 0.0, 0.005);
  EXPECT_LT(res.residual_rms_m, 0.01);
  EXPECT_GT(res.inlier_count, 5000u);

  // The shipped calibration is zero, so the file holds exactly the correction found.
  const auto written = rc::readMountCorrection(calibrationFile());
  EXPECT_NEAR(written.roll_rad, res.roll_rad, 1e-6 * DEG);
  EXPECT_NEAR(written.pitch_rad, res.pitch_rad, 1e-6 * DEG);
  EXPECT_NEAR(written.yaw_rad, res.yaw_rad, 1e-6 * DEG);
  EXPECT_NEAR(written.z_offset_m, -res.height_error_m, 1e-9);
  std::remove(calibrationFile().c_str());

  // The corrected mount: each ray of the cloud (computed with the old mount) taken back into its
  // laser frame and projected with the corrected one is what the corrected tf gives.
  ASSERT_TRUE(cloud);
  ASSERT_EQ(cloud->header.frame_id, "base_link");
  std::string urdf;
  ASSERT_TRUE(nh.getParam("robot_description", urdf));
  const auto g = rover_turn_assist::common::vehicleGeometryFromUrdf(urdf);
  const auto corrected = rc::applyMountCorrection(g, written);
  const Eigen::Vector3d laser = g.laserPose(0.0).translation();
  double ss_before = 0.0, ss_after = 0.0;
  std::size_t n = 0;
  sensor_msgs::PointCloud2ConstIterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z"), tilt(*cloud, "tilt");
  for (; x != x.end(); ++x, ++y, ++z, ++tilt)
  {
    const Eigen::Vector3d p(*x, *y, *z);
    if (std::hypot(p.x() - laser.x(), p.y() - laser.y()) > 3.0)  // flat_floor: every return is the floor
      continue;
    const Eigen::Vector3d q = corrected.laserPose(*tilt) * (g.laserPose(*tilt).inverse() * p);
    ss_before += p.z() * p.z();
    ss_after += q.z() * q.z();
    ++n;
  }
  ASSERT_GT(n, 5000u);
  EXPECT_GT(std::sqrt(ss_before / n), 0.02);
  EXPECT_LE(std::sqrt(ss_after / n), 0.005);
}

TEST(MountCalibration, NoFloorInRangeFailsAndWritesNothing)
{
  const auto res = callCalibrate();
  EXPECT_FALSE(res.success);
  EXPECT_NE(res.message.find("too few floor points"), std::string::npos) << res.message;
  EXPECT_FALSE(std::ifstream(calibrationFile()).good());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "calibration_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
