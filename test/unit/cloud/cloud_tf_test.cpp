// The ROS layer's projection through tf2 (filled by hand like robot_state_publisher and the base
// bridge would) against the thesis' closed form and against laser_geometry. No roscore needed.
#include <gtest/gtest.h>
#include <laser_geometry/laser_geometry.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/buffer_core.h>
#include <tf2_eigen/tf2_eigen.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/cloud_assembler_node.h"
#include "rover_turn_assist/nodes/mount_calibration_node.h"
#include "tf_stamped.h"
#include "synthetic_sweep.h"

namespace rc = rover_turn_assist::cloud;
namespace rn = rover_turn_assist::nodes;
using rover_turn_assist::cloud::test::stamped;

namespace
{
constexpr double DEG = M_PI / 180.0;

std::string readUrdf(double roll_rad, double yaw_rad)
{
  std::ifstream in(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // A misaligned laser on its bracket, as scripts/calibrated_urdf would write it.
  const std::string joint = "<joint name=\"laser_mount_joint\"";
  const auto j = text.find(joint);
  const auto o = text.find("<origin", j);
  const auto e = text.find("/>", o);
  text.replace(o, e + 2 - o,
               "<origin xyz=\"0 0 0\" rpy=\"" + std::to_string(roll_rad) + " 0 " + std::to_string(yaw_rad) + "\"/>");
  return text;
}

tf2::Transform origin(const urdf::Pose& p)
{
  return tf2::Transform(tf2::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                        tf2::Vector3(p.position.x, p.position.y, p.position.z));
}

// tf as the running system provides it: odom -> base_link (bridge), the URDF joints (robot_state_publisher).
struct Rig
{
  explicit Rig(const std::string& urdf_text) : model(urdf::parseURDF(urdf_text))
  {
    for (const char* name : {"tilt_base_joint", "laser_mount_joint"})
    {
      const auto j = model->getJoint(name);
      tf.setTransform(
          stamped(origin(j->parent_to_joint_origin_transform), j->parent_link_name, j->child_link_name, ros::Time(0)),
          "urdf", true);
    }
  }
  void setBase(double t, double x, double y, double yaw)
  {
    tf.setTransform(stamped(tf2::Transform(tf2::Quaternion(tf2::Vector3(0, 0, 1), yaw), tf2::Vector3(x, y, 0)), "odom",
                            "base_link", ros::Time(t)),
                    "bridge");
  }
  void setTilt(double t, double tilt_rad)
  {
    const auto j = model->getJoint("tilt_joint");
    const tf2::Transform motion(tf2::Quaternion(tf2::Vector3(j->axis.x, j->axis.y, j->axis.z), tilt_rad));
    tf.setTransform(
        stamped(origin(j->parent_to_joint_origin_transform) * motion, "tilt_base", j->child_link_name, ros::Time(t)),
        "rsp");
  }
  urdf::ModelInterfaceSharedPtr model;
  tf2::BufferCore tf{ros::Duration(1000.0)};
};

sensor_msgs::LaserScan toMsg(const rc::ScanRays& rays, double stamp)
{
  sensor_msgs::LaserScan s;
  s.header.frame_id = "laser";
  s.header.stamp = ros::Time(stamp);
  s.angle_min = static_cast<float>(rays.angle_min_rad);
  s.angle_increment = static_cast<float>(rays.angle_increment_rad);
  s.angle_max = static_cast<float>(rays.angle_min_rad + (rays.ranges_m.size() - 1) * rays.angle_increment_rad);
  s.time_increment = static_cast<float>(rays.time_increment_s);
  s.scan_time = 0.1f;
  s.range_min = static_cast<float>(rays.range_min_m);
  s.range_max = static_cast<float>(rays.range_max_m);
  s.ranges = rays.ranges_m;
  return s;
}
}  // namespace

TEST(CloudTf, TfPathAndClosedFormAgreeWithin1mmForEveryRayOfASweep)
{
  const std::string urdf = readUrdf(2.0 * DEG, 1.5 * DEG);
  const auto g = rover_turn_assist::common::vehicleGeometryFromUrdf(urdf);
  const auto model = rc::tiltUnitModel(g);
  const auto tilt_ref = rn::TiltReference::fromGeometry(g);
  Rig rig(urdf);
  const double x = 1.0, y = -0.5, yaw = 0.4;
  rig.setBase(90.0, x, y, yaw);
  rig.setBase(200.0, x, y, yaw);
  const Eigen::Isometry3d T_odom_base =
      Eigen::Translation3d(x, y, 0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());

  const auto sweep = rc::test::synthesiseSweep(g, 91, {{3.0, -3.0, 3.0, 1.0}});
  std::size_t rays = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < sweep.size(); ++k)
  {
    // Stop-and-scan: the servo rests at the scan's angle from before the first to after the last ray.
    const double t = 100.0 + 0.2 * k;
    rig.setTilt(t - 0.04, sweep[k].tilt_rad);
    rig.setTilt(t + 0.14, sweep[k].tilt_rad);
    const auto msg = toMsg(sweep[k].rays, t);
    std::vector<rc::SweepPoint> pts;
    rn::projectLaserScan(msg, rig.tf, "odom", tilt_ref, pts);
    std::size_t p = 0;
    for (std::size_t i = 0; i < msg.ranges.size(); ++i)
    {
      if (!std::isfinite(msg.ranges[i]))
        continue;
      const Eigen::Vector3d expected =
          T_odom_base *
          rc::closedFormPoint(model, msg.ranges[i], msg.angle_min + i * double(msg.angle_increment), sweep[k].tilt_rad);
      ASSERT_LT(p, pts.size());
      const double err = (Eigen::Vector3d(pts[p].x, pts[p].y, pts[p].z) - expected).norm();
      worst = std::max(worst, err);
      EXPECT_NEAR(pts[p].tilt_rad, sweep[k].tilt_rad, 1e-6);
      ++p;
      ++rays;
    }
    EXPECT_EQ(p, pts.size());
  }
  EXPECT_GT(rays, 30000u);
  EXPECT_LT(worst, 0.001) << "largest tf/closed-form difference over " << rays << " rays";
}

TEST(CloudTf, MovingRoverMatchesLaserGeometryHighFidelityProjection)
{
  const std::string urdf = readUrdf(0.0, 0.0);
  const auto g = rover_turn_assist::common::vehicleGeometryFromUrdf(urdf);
  Rig rig(urdf);
  // The rover drives and turns during the scan; the servo is at rest.
  rig.setBase(10.0, 0.0, 0.0, 0.0);
  rig.setBase(10.1, 0.05, 0.01, 0.1);
  rig.setTilt(9.9, -20.0 * DEG);
  rig.setTilt(10.2, -20.0 * DEG);
  const auto sweep = rc::test::synthesiseSweep(g, 1, {{2.0, -3.0, 3.0, 1.0}});
  auto msg = toMsg(sweep[0].rays, 10.0);
  msg.ranges[5] = std::numeric_limits<float>::quiet_NaN();
  std::vector<rc::SweepPoint> ours;
  rn::projectLaserScan(msg, rig.tf, "odom", rn::TiltReference::fromGeometry(g), ours);

  laser_geometry::LaserProjection projector;
  sensor_msgs::PointCloud2 reference;
  projector.transformLaserScanToPointCloud("odom", msg, reference, rig.tf, -1.0, laser_geometry::channel_option::Index);
  ASSERT_EQ(reference.width * reference.height, ours.size());
  sensor_msgs::PointCloud2ConstIterator<float> rx(reference, "x"), ry(reference, "y"), rz(reference, "z");
  // Exact: tf looked up at every ray's own time. laser_geometry slerps the composed laser pose
  // from the first to the last ray, which cuts the chord of the laser's arc about the turning
  // base (sagitta 0.45 m x 0.1^2 / 8 = 0.6 mm); the look-ups every 16 rays follow the arc.
  double worst = 0.0, worst_lg = 0.0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < msg.ranges.size(); ++i)
  {
    if (!std::isfinite(msg.ranges[i]))
      continue;
    const ros::Time t = msg.header.stamp + ros::Duration(i * double(msg.time_increment));
    const Eigen::Isometry3d T = tf2::transformToEigen(rig.tf.lookupTransform("odom", msg.header.frame_id, t));
    const double a = msg.angle_min + i * double(msg.angle_increment);
    const Eigen::Vector3d exact = T * Eigen::Vector3d(msg.ranges[i] * std::cos(a), msg.ranges[i] * std::sin(a), 0.0);
    const Eigen::Vector3d p(ours[k].x, ours[k].y, ours[k].z);
    worst = std::max(worst, (p - exact).norm());
    worst_lg = std::max(worst_lg, (p - Eigen::Vector3d(*rx, *ry, *rz)).norm());
    ++k, ++rx, ++ry, ++rz;
  }
  ASSERT_EQ(k, ours.size());
  EXPECT_LT(worst, 1e-4) << "against tf per ray";
  EXPECT_LT(worst_lg, 1e-3) << "against laser_geometry's first/last-ray slerp";
  // The motion matters: the same scan without interpolation would be centimetres off at the end.
  EXPECT_GT((Eigen::Vector3d(ours.back().x, ours.back().y, ours.back().z) -
             Eigen::Vector3d(ours.front().x, ours.front().y, ours.front().z))
                .norm(),
            1.0);
}

TEST(CloudTf, MissingTransformThrowsAndAddsNothing)
{
  const std::string urdf = readUrdf(0.0, 0.0);
  const auto g = rover_turn_assist::common::vehicleGeometryFromUrdf(urdf);
  Rig rig(urdf);
  rig.setBase(10.0, 0, 0, 0);
  rig.setTilt(9.9, 0.0);
  rig.setTilt(10.02, 0.0);  // ends before the scan's last ray
  const auto sweep = rc::test::synthesiseSweep(g, 1, {});
  std::vector<rc::SweepPoint> pts;
  EXPECT_THROW(
      rn::projectLaserScan(toMsg(sweep[0].rays, 10.0), rig.tf, "odom", rn::TiltReference::fromGeometry(g), pts),
      tf2::TransformException);
  EXPECT_TRUE(pts.empty());
}

TEST(CloudTf, TiltIsRecoveredFromAMisalignedJoint)
{
  const auto g = rover_turn_assist::common::vehicleGeometryFromUrdf(readUrdf(3.0 * DEG, -2.0 * DEG));
  const auto ref = rn::TiltReference::fromGeometry(g);
  for (double tilt : {-40.0 * DEG, -0.5 * DEG, 0.0, 10.0 * DEG})
  {
    const Eigen::Matrix3d R = g.T_tilt_base_tilt0.linear() * Eigen::AngleAxisd(tilt, g.tilt_axis).toRotationMatrix() *
                              g.T_tilt_laser.linear();
    EXPECT_NEAR(ref.tiltOf(R), tilt, 1e-12);
  }
}

TEST(CloudTf, PointCloud2HasTheDocumentedFields)
{
  rc::AssembledSweep sweep;
  sweep.spec.start_ns = 1500000000ull;
  sweep.points.resize(2);
  sweep.points[1].x = 1.5f;
  sweep.points[1].y = -2.0f;
  sweep.points[1].z = 0.25f;
  sweep.points[1].tilt_rad = -0.3f;
  sweep.points[1].time_offset_s = 0.75f;
  const auto msg = rn::toPointCloud2(sweep, "odom");
  EXPECT_EQ(msg.header.frame_id, "odom");
  EXPECT_EQ(msg.header.stamp, ros::Time(1, 500000000));
  ASSERT_EQ(msg.fields.size(), 5u);
  const char* names[] = {"x", "y", "z", "tilt", "time_offset"};
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(msg.fields[i].name, names[i]);
    EXPECT_EQ(msg.fields[i].datatype, sensor_msgs::PointField::FLOAT32);
  }
  EXPECT_EQ(msg.width, 2u);
  sensor_msgs::PointCloud2ConstIterator<float> tilt(msg, "tilt"), dt(msg, "time_offset"), x(msg, "x");
  ++tilt;
  ++dt;
  ++x;
  EXPECT_FLOAT_EQ(*tilt, -0.3f);
  EXPECT_FLOAT_EQ(*dt, 0.75f);
  EXPECT_FLOAT_EQ(*x, 1.5f);
  const auto back = rn::cloudPoints(msg, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1)));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[1].point_base.z(), 1.25, 1e-6);
  EXPECT_FLOAT_EQ(back[1].tilt_rad, -0.3f);
}

TEST(CloudTf, CloudWithoutZOrTiltIsADataError)
{
  rc::AssembledSweep sweep;
  sweep.points.resize(2);
  auto msg = rn::toPointCloud2(sweep, "odom");
  msg.fields.pop_back();  // time_offset: not needed
  EXPECT_EQ(rn::cloudPoints(msg, Eigen::Isometry3d::Identity()).size(), 2u);
  for (const char* name : {"z", "tilt"})
  {
    auto without = msg;
    for (auto& f : without.fields)
      if (f.name == name)
        f.name = "other";
    EXPECT_THROW(rn::cloudPoints(without, Eigen::Isometry3d::Identity()), rover_turn_assist::DataError) << name;
  }
}
