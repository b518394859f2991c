#include "rover_turn_assist/common/vehicle_geometry.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::common
{
namespace
{
Eigen::Isometry3d toEigen(const urdf::Pose& p)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return T;
}

urdf::JointConstSharedPtr requireJoint(const urdf::ModelInterface& model, const std::string& name)
{
  auto joint = model.getJoint(name);
  if (!joint)
    throw ConfigError("URDF: joint '" + name + "' is missing");
  return joint;
}

// Link poses in base_link at zero joint positions: the geometry is what matters, not the motion.
std::map<std::string, Eigen::Isometry3d> linkPoses(const urdf::ModelInterface& model)
{
  std::map<std::string, Eigen::Isometry3d> poses;
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& T) {
        poses[link->name] = T;
        for (const auto& child : link->child_links)
          walk(child, T * toEigen(child->parent_joint->parent_to_joint_origin_transform));
      };
  auto base = model.getLink("base_link");
  if (!base)
    throw ConfigError("URDF: link 'base_link' is missing");
  walk(base, Eigen::Isometry3d::Identity());
  return poses;
}

// Axis-aligned z extent of one collision geometry placed at T (boxes, cylinders, spheres).
bool zExtent(const urdf::Collision& c, const Eigen::Isometry3d& T_base_link, double& zmin, double& zmax)
{
  const Eigen::Isometry3d T = T_base_link * toEigen(c.origin);
  std::vector<Eigen::Vector3d> corners;
  if (c.geometry->type == urdf::Geometry::BOX)
  {
    const auto& b = static_cast<const urdf::Box&>(*c.geometry);
    for (int i = 0; i < 8; ++i)
      corners.emplace_back((i & 1 ? 0.5 : -0.5) * b.dim.x, (i & 2 ? 0.5 : -0.5) * b.dim.y,
                           (i & 4 ? 0.5 : -0.5) * b.dim.z);
  }
  else if (c.geometry->type == urdf::Geometry::CYLINDER)
  {
    const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
    for (int i = 0; i < 8; ++i)
      corners.emplace_back((i & 1 ? 1 : -1) * cy.radius, (i & 2 ? 1 : -1) * cy.radius,
                           (i & 4 ? 0.5 : -0.5) * cy.length);
  }
  else if (c.geometry->type == urdf::Geometry::SPHERE)
  {
    const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
    corners.emplace_back(0, 0, -s.radius);
    corners.emplace_back(0, 0, s.radius);
  }
  else
    return false;
  for (const auto& p : corners)
  {
    const double z = (T * p).z();
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  return true;
}
}  // namespace

double VehicleGeometry::minTurningRadiusM() const { return wheelbase_m / std::tan(max_steering_rad); }

double VehicleGeometry::circumscribedRadiusM() const
{
  const double x = std::max(std::abs(footprint_min_x_m), std::abs(footprint_max_x_m));
  return std::hypot(x, footprint_half_width_m);
}

double VehicleGeometry::footprintCircleRadiusM() const { return std::hypot(0.5 * lengthM(), footprint_half_width_m); }

double VehicleGeometry::crossableGapM(double max_sink_m) const
{
  const double r = wheel_radius_m;
  const double sink = std::min({max_sink_m, ground_clearance_m, r});
  if (!(sink > 0.0))
    return 0.0;
  return 2.0 * std::sqrt(2.0 * r * sink - sink * sink);
}

Eigen::Isometry3d VehicleGeometry::laserPose(double tilt_rad) const
{
  return T_base_tilt_base * T_tilt_base_tilt0 * Eigen::Isometry3d(Eigen::AngleAxisd(tilt_rad, tilt_axis)) *
         T_tilt_laser;
}

VehicleGeometry vehicleGeometryFromUrdf(const std::string& urdf_xml)
{
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model)
    throw ConfigError("URDF: the document does not parse as a robot description");
  const auto poses = linkPoses(*model);

  VehicleGeometry g;
  const auto fl = requireJoint(*model, "front_left_steering_joint");
  const auto fr = requireJoint(*model, "front_right_steering_joint");
  const auto rl = requireJoint(*model, "rear_left_wheel_joint");
  for (const auto& j : {fl, fr})
    if (j->type != urdf::Joint::REVOLUTE || !j->limits)
      throw ConfigError("URDF: joint '" + j->name + "' must be revolute with limits");
  const Eigen::Vector3d p_fl = poses.at(fl->child_link_name).translation();
  const Eigen::Vector3d p_fr = poses.at(fr->child_link_name).translation();
  const Eigen::Vector3d p_rl = poses.at(rl->child_link_name).translation();
  g.wheelbase_m = 0.5 * (p_fl.x() + p_fr.x()) - p_rl.x();
  g.track_m = std::abs(p_fl.y() - p_fr.y());
  g.max_steering_rad = std::min({std::abs(fl->limits->lower), std::abs(fl->limits->upper), std::abs(fr->limits->lower),
                                 std::abs(fr->limits->upper)});
  if (!(g.wheelbase_m > 0.0) || !(g.track_m > 0.0))
    throw ConfigError("URDF: wheelbase and track must be positive (front steering joints ahead of the rear axle)");
  if (!(g.max_steering_rad > 0.0) || g.max_steering_rad >= M_PI / 2)
    throw ConfigError("URDF: steering joint limits must lie in (0, pi/2)");

  auto wheel = model->getLink("rear_left_wheel");
  if (wheel && wheel->collision && wheel->collision->geometry->type == urdf::Geometry::CYLINDER)
    g.wheel_radius_m = static_cast<const urdf::Cylinder&>(*wheel->collision->geometry).radius;
  else
    throw ConfigError("URDF: link 'rear_left_wheel' needs a cylinder collision geometry (the wheel radius)");

  auto chassis = model->getLink("chassis");
  if (!chassis || !chassis->collision || chassis->collision->geometry->type != urdf::Geometry::BOX)
    throw ConfigError("URDF: link 'chassis' needs a box collision geometry (the footprint)");
  {
    const auto& box = static_cast<const urdf::Box&>(*chassis->collision->geometry);
    const Eigen::Isometry3d T = poses.at("chassis") * toEigen(chassis->collision->origin);
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymax = 0.0, zmin = xmin, zmax = -xmin;
    for (int i = 0; i < 8; ++i)
    {
      const Eigen::Vector3d p = T * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * box.dim.x, (i & 2 ? 0.5 : -0.5) * box.dim.y,
                                                    (i & 4 ? 0.5 : -0.5) * box.dim.z);
      xmin = std::min(xmin, p.x());
      xmax = std::max(xmax, p.x());
      ymax = std::max(ymax, std::abs(p.y()));
      zmin = std::min(zmin, p.z());
      zmax = std::max(zmax, p.z());
    }
    g.footprint_min_x_m = xmin;
    g.footprint_max_x_m = xmax;
    g.footprint_half_width_m = ymax;
    g.ground_clearance_m = zmin;
  }

  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (const auto& [name, T] : poses)
  {
    auto link = model->getLink(name);
    for (const auto& c : link->collision_array)
      zExtent(*c, T, zmin, zmax);
  }
  g.height_m = zmax;

  const auto tilt = requireJoint(*model, "tilt_joint");
  if (tilt->type != urdf::Joint::REVOLUTE || !tilt->limits)
    throw ConfigError("URDF: joint 'tilt_joint' must be revolute with limits");
  if (tilt->parent_link_name != "tilt_base")
    throw ConfigError("URDF: joint 'tilt_joint' must have tilt_base as its parent");
  const auto mount = requireJoint(*model, "laser_mount_joint");
  if (mount->type != urdf::Joint::FIXED || mount->parent_link_name != tilt->child_link_name ||
      mount->child_link_name != "laser")
    throw ConfigError("URDF: joint 'laser_mount_joint' must be fixed and connect tilt_joint's child link to laser");
  g.T_base_tilt_base = poses.at("tilt_base");
  g.T_tilt_base_tilt0 = toEigen(tilt->parent_to_joint_origin_transform);
  g.T_tilt_laser = toEigen(mount->parent_to_joint_origin_transform);
  g.tilt_axis = Eigen::Vector3d(tilt->axis.x, tilt->axis.y, tilt->axis.z).normalized();
  g.tilt_min_rad = tilt->limits->lower;
  g.tilt_max_rad = tilt->limits->upper;
  if (!(g.tilt_min_rad < g.tilt_max_rad))
    throw ConfigError("URDF: tilt_joint lower limit must be below its upper limit");
  return g;
}

VehicleGeometry vehicleGeometryFromUrdfFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw ConfigError("URDF: cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return vehicleGeometryFromUrdf(ss.str());
}
}  // namespace rover_turn_assist::common
