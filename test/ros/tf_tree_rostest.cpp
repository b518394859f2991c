// The URDF's tf tree as robot_state_publisher publishes it next to rover_sim: this node publishes
// joint_states for the movable joints and compares every link's transform in base_link with the
// one computed here from robot_description (origins and axes), and checks rover_sim's ptys.
#include <gtest/gtest.h>

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <urdf/model.h>

#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <map>
#include <string>

namespace
{
// Joint positions chosen so that every movable joint is away from zero (a sign error shows).
const std::map<std::string, double> POSITIONS = {
    {"tilt_joint", -0.3},
    {"front_left_steering_joint", 0.25},
    {"front_right_steering_joint", 0.2},
    {"rear_left_wheel_joint", 0.7},
    {"rear_right_wheel_joint", -0.4},
    {"front_left_wheel_joint", 1.1},
    {"front_right_wheel_joint", 0.9},
};

Eigen::Isometry3d toEigen(const urdf::Pose& p)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return T;
}

// T_base_link for every link below base_link, at POSITIONS (revolute/continuous joints turn about their axis).
void expectedPoses(const urdf::Model& model, const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& T,
                   std::map<std::string, Eigen::Isometry3d>& out)
{
  out[link->name] = T;
  for (const auto& child : link->child_links)
  {
    const auto& joint = child->parent_joint;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS)
    {
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      motion = Eigen::AngleAxisd(POSITIONS.at(joint->name), axis.normalized());
    }
    expectedPoses(model, child, T * toEigen(joint->parent_to_joint_origin_transform) * motion, out);
  }
}

void expectPty(const std::string& link_path)
{
  ASSERT_FALSE(link_path.empty());
  struct stat st
  {};
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (::lstat(link_path.c_str(), &st) != 0 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  ASSERT_EQ(::lstat(link_path.c_str(), &st), 0) << link_path << " never appeared";
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << link_path;
  char target[256] = {0};
  ASSERT_GT(::readlink(link_path.c_str(), target, sizeof(target) - 1), 0);
  EXPECT_EQ(std::string(target).rfind("/dev/pts/", 0), 0u) << target;
  ASSERT_EQ(::stat(link_path.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << target;
}
}  // namespace

TEST(TfTree, RoverSimExposesBothPtys)
{
  ros::NodeHandle pnh("~");
  std::string urg, c167;
  pnh.getParam("urg_link", urg);
  pnh.getParam("c167_link", c167);
  expectPty(urg);
  expectPty(c167);
}

TEST(TfTree, EveryLinkMatchesTheUrdf)
{
  ros::NodeHandle nh;
  urdf::Model model;
  ASSERT_TRUE(model.initParam("robot_description"));
  std::map<std::string, Eigen::Isometry3d> expected;
  expectedPoses(model, model.getLink("base_link"), Eigen::Isometry3d::Identity(), expected);
  for (const char* name :
       {"chassis", "tilt_base", "laser", "rear_left_wheel", "rear_right_wheel", "front_left_steering_link",
        "front_right_steering_link", "front_left_wheel", "front_right_wheel"})
    ASSERT_TRUE(expected.count(name)) << name << " is not below base_link in the URDF";

  ros::Publisher joints = nh.advertise<sensor_msgs::JointState>("joint_states", 1);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  sensor_msgs::JointState js;
  for (const auto& [name, q] : POSITIONS)
  {
    js.name.push_back(name);
    js.position.push_back(q);
  }
  // Publish until every transform is available at the published positions (bounded wait).
  std::map<std::string, Eigen::Isometry3d> actual;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (actual.size() < expected.size() - 1 && ros::WallTime::now() < deadline)
  {
    js.header.stamp = ros::Time::now();
    joints.publish(js);
    ros::WallDuration(0.1).sleep();
    for (const auto& [name, T] : expected)
    {
      if (name == "base_link" || actual.count(name))
        continue;
      try
      {
        const auto msg = buffer.lookupTransform("base_link", name, ros::Time(0));
        const Eigen::Isometry3d got = tf2::transformToEigen(msg);
        // Moving links may still show the zero position from an earlier message: wait for ours.
        if (got.isApprox(T, 1e-6))
          actual[name] = got;
      }
      catch (const tf2::TransformException&)
      {}
    }
  }
  for (const auto& [name, T] : expected)
  {
    if (name == "base_link")
      continue;
    SCOPED_TRACE(name);
    ASSERT_TRUE(actual.count(name)) << "no transform base_link -> " << name << " matching the URDF";
    EXPECT_TRUE(actual[name].translation().isApprox(T.translation(), 1e-6));
  }
  // A negative tilt pitches the laser down (the convention every node relies on).
  EXPECT_LT((actual["laser"].linear() * Eigen::Vector3d::UnitX()).z(), -0.2);
  // Fixed joints carry the URDF's placeholder dimensions (spot check of the file itself).
  EXPECT_NEAR(actual["tilt_base"].translation().x(), 0.45, 1e-9);
  EXPECT_NEAR(actual["tilt_base"].translation().z(), 0.35, 1e-9);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "tf_tree_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
