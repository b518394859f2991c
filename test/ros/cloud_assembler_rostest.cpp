// cloud_assembler.test: one sweep of corridor_turn (rover at x = 1 m facing the closed end) must
// give a cloud whose wall returns lie within 2 cm of the walls' inner faces.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <cmath>

namespace
{
sensor_msgs::PointCloud2ConstPtr waitForCloud(double timeout_s)
{
  sensor_msgs::PointCloud2ConstPtr cloud;
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>(
      "sweep_cloud", 1, [&](const sensor_msgs::PointCloud2ConstPtr& c) { cloud = c; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!cloud && ros::ok() && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  return cloud;
}
}  // namespace

TEST(CloudAssembler, CorridorWallReturnsLieWithin2cmOfTheWalls)
{
  tf2_ros::Buffer tf(ros::Duration(300.0));  // the cloud's stamp is the start of a sweep of ~20 s
  tf2_ros::TransformListener listener(tf);
  const auto cloud = waitForCloud(150.0);
  ASSERT_TRUE(cloud) << "no sweep_cloud";
  EXPECT_EQ(cloud->header.frame_id, "odom");
  ASSERT_EQ(cloud->fields.size(), 5u);
  EXPECT_EQ(cloud->fields[3].name, "tilt");
  EXPECT_EQ(cloud->fields[4].name, "time_offset");
  ASSERT_GT(cloud->width, 10000u);

  std::string error;
  ASSERT_TRUE(tf.canTransform("base_link", "odom", cloud->header.stamp, ros::Duration(5.0), &error)) << error;
  const Eigen::Isometry3d T_base_odom =
      tf2::transformToEigen(tf.lookupTransform("base_link", "odom", cloud->header.stamp));
  // corridor_turn in base_link (rover at world x = 1 m): side walls' inner faces at y = +-0.65 m,
  // end wall's inner face at x = 2.0 m, walls 0.5 m high.
  std::size_t wall = 0, beyond = 0, tilts_out = 0;
  double ss = 0.0, tilt_min = 1e9, tilt_max = -1e9;
  sensor_msgs::PointCloud2ConstIterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z"), t(*cloud, "tilt");
  for (; x != x.end(); ++x, ++y, ++z, ++t)
  {
    ASSERT_TRUE(std::isfinite(*x) && std::isfinite(*y) && std::isfinite(*z));
    tilt_min = std::min(tilt_min, double(*t));
    tilt_max = std::max(tilt_max, double(*t));
    if (*t < -0.70 || *t > 0.18)
      ++tilts_out;
    const Eigen::Vector3d p = T_base_odom * Eigen::Vector3d(*x, *y, *z);
    if (p.z() < 0.03 || p.z() > 0.5)
      continue;
    const double d = std::min(std::abs(std::abs(p.y()) - 0.65), std::abs(p.x() - 2.0));
    ++wall;
    ss += d * d;
    if (d > 0.02)
      ++beyond;
  }
  EXPECT_EQ(tilts_out, 0u);
  EXPECT_LT(tilt_min, -0.6);  // the sweep covered the tilt range
  EXPECT_GT(tilt_max, 0.1);
  EXPECT_GT(wall, 3000u);
  // 5 mm Gaussian range noise: 2 cm is 4 sigma, exceeded by about 6e-5 of the returns.
  EXPECT_LE(beyond, wall / 1000) << beyond << " of " << wall << " wall returns beyond 2 cm";
  EXPECT_LT(std::sqrt(ss / wall), 0.008);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "cloud_assembler_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
