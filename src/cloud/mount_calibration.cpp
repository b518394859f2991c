#include "rover_turn_assist/cloud/mount_calibration.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
namespace
{
// Least-squares plane (normal = smallest principal axis) through points; normal has n_z >= 0.
void fitPlane(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& normal, double& d)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts)
    c += p;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts)
    cov += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  normal = es.eigenvectors().col(0);
  if (normal.z() < 0)
    normal = -normal;
  d = -normal.dot(c);
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3d>& pts)
{
  // As PCL allocates it: Debian's PCL (C++14) frees a cloud it owns last with Eigen's class
  // operator delete, which a plain C++17 `new` bypasses (ASan: alloc-dealloc-mismatch).
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(pts.size());
  for (const auto& p : pts)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return cloud;
}

std::string fmt(double v)
{
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}
}  // namespace

void validate(const MountCalibrationConfig& c)
{
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw ConfigError(std::string(name) + " must be a positive number");
  };
  positive(c.max_range_m, "max_range_m");
  positive(c.floor_search_height_m, "floor_search_height_m");
  positive(c.floor_threshold_m, "floor_threshold_m");
  positive(c.max_floor_tilt_rad, "max_floor_tilt_rad");
  positive(c.max_residual_rms_m, "max_residual_rms_m");
  positive(c.edge_max_height_m, "edge_max_height_m");
  positive(c.max_edge_distance_m, "max_edge_distance_m");
  positive(c.edge_threshold_m, "edge_threshold_m");
  positive(c.max_yaw_rad, "max_yaw_rad");
  if (c.max_floor_tilt_rad >= M_PI / 2 || c.max_yaw_rad >= M_PI / 2)
    throw ConfigError("max_floor_tilt_rad and max_yaw_rad must be below pi/2");
  // Points below edge_min_height_m count as floor level for the planarity test, so it must exceed
  // the inlier distance.
  if (!(c.edge_min_height_m > c.floor_threshold_m) || c.edge_min_height_m >= c.edge_max_height_m)
    throw ConfigError("edge_min_height_m must be in (floor_threshold_m, edge_max_height_m)");
  if (!(c.min_floor_fraction >= 0.0 && c.min_floor_fraction <= 1.0))
    throw ConfigError("min_floor_fraction must be in [0, 1]");
  if (c.min_floor_points < 3 || c.min_edge_points < 2)
    throw ConfigError("min_floor_points must be >= 3 and min_edge_points >= 2");
  if (c.max_iterations < 1)
    throw ConfigError("max_iterations must be >= 1");
}

MountCalibrationResult calibrateMount(const std::vector<Eigen::Vector3d>& points_base,
                                      const common::VehicleGeometry& geometry, const MountCalibrationConfig& config)
{
  validate(config);
  MountCalibrationResult res;
  const Eigen::Isometry3d T_tb_base = geometry.T_base_tilt_base.inverse();
  const Eigen::Vector3d joint_tb = geometry.T_tilt_base_laser0.translation();
  const Eigen::Vector3d joint_base = geometry.T_base_tilt_base * joint_tb;

  // Work in tilt_base: the misalignment is a rotation about tilt_joint's origin in that frame.
  std::vector<Eigen::Vector3d> all_tb, candidates;
  all_tb.reserve(points_base.size());
  for (const auto& p : points_base)
  {
    if (!p.allFinite())
      continue;
    all_tb.push_back(T_tb_base * p);
    const double horizontal = std::hypot(p.x() - joint_base.x(), p.y() - joint_base.y());
    if (horizontal <= config.max_range_m && std::abs(p.z()) <= config.floor_search_height_m)
      candidates.push_back(all_tb.back());
  }
  if (all_tb.empty())
  {
    res.message = "the sweep has no valid rays";
    return res;
  }
  if (candidates.size() < config.min_floor_points)
  {
    res.message = "too few floor points: " + std::to_string(candidates.size()) + " candidates within " +
                  fmt(config.max_range_m) + " m and +-" + fmt(config.floor_search_height_m) + " m of z = 0, need " +
                  std::to_string(config.min_floor_points);
    return res;
  }

  const Eigen::Matrix3d R_tb_base = T_tb_base.linear();
  const Eigen::Vector3d up_tb = R_tb_base * Eigen::Vector3d::UnitZ();
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(up_tb.cast<float>());
  seg.setEpsAngle(config.max_floor_tilt_rad);
  seg.setDistanceThreshold(config.floor_threshold_m);
  seg.setMaxIterations(config.max_iterations);
  seg.setInputCloud(toPcl(candidates));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (inliers.indices.size() < config.min_floor_points)
  {
    res.message = "too few floor points: " + std::to_string(inliers.indices.size()) + " on a plane within " +
                  fmt(config.max_floor_tilt_rad) + " rad of horizontal, need " + std::to_string(config.min_floor_points);
    return res;
  }

  // RANSAC's plane comes from three points; refine by least squares on the inliers, twice, so the
  // inlier set follows the refined plane.
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  double d = coefficients.values[3];
  n /= n.norm();
  d /= Eigen::Vector3d(coefficients.values[0], coefficients.values[1], coefficients.values[2]).norm();
  std::vector<Eigen::Vector3d> floor;
  for (int iteration = 0; iteration < 2; ++iteration)
  {
    floor.clear();
    for (const auto& p : candidates)
      if (std::abs(n.dot(p) + d) <= config.floor_threshold_m)
        floor.push_back(p);
    if (floor.size() < config.min_floor_points)
      break;
    fitPlane(floor, n, d);
  }
  if (n.dot(up_tb) < 0)
  {
    n = -n;
    d = -d;
  }
  double ss = 0.0;
  for (const auto& p : floor)
    ss += (n.dot(p) + d) * (n.dot(p) + d);
  res.inlier_count = floor.size();
  res.residual_rms_m = floor.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(floor.size()));
  // Walls and obstacles standing on the floor are not evidence against planarity: compare the
  // inliers with the points at floor level only (below the height of an edge).
  std::size_t floor_level = 0;
  for (const auto& p : candidates)
    if (std::abs(n.dot(p) + d) < config.edge_min_height_m)
      ++floor_level;
  const double fraction =
      floor_level == 0 ? 0.0 : static_cast<double>(floor.size()) / static_cast<double>(floor_level);
  if (floor.size() < config.min_floor_points)
  {
    res.message = "too few floor points after refinement: " + std::to_string(floor.size());
    return res;
  }
  if (fraction < config.min_floor_fraction)
  {
    res.message = "the floor is not planar: only " + fmt(100.0 * fraction) + " % of the points within " + fmt(config.edge_min_height_m) + " m of the best plane lie within " +
                  fmt(config.floor_threshold_m) + " m of it";
    return res;
  }
  if (res.residual_rms_m > config.max_residual_rms_m)
  {
    res.message = "the floor is not planar: residual RMS " + fmt(res.residual_rms_m) + " m > " +
                  fmt(config.max_residual_rms_m) + " m";
    return res;
  }

  // n = R_err^-1 * z with R_err = Rz(yaw) Ry(pitch) Rx(roll) gives n = (-sin p, sin r cos p, cos r cos p).
  res.roll_rad = std::atan2(n.y(), n.z());
  res.pitch_rad = std::atan2(-n.x(), std::hypot(n.y(), n.z()));
  const double joint_height = n.dot(joint_tb) + d;
  res.height_error_m = joint_base.z() - joint_height;

  if (config.estimate_yaw)
  {
    const Eigen::Matrix3d R_level = (Eigen::AngleAxisd(res.pitch_rad, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(res.roll_rad, Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
    std::vector<Eigen::Vector3d> edge;
    for (const auto& p : all_tb)
    {
      const double h = n.dot(p) + d;
      if (h < config.edge_min_height_m || h > config.edge_max_height_m)
        continue;
      const Eigen::Vector3d q = R_level * (p - joint_tb);
      if (q.x() <= 0.0 || q.x() > config.max_edge_distance_m)
        continue;
      edge.emplace_back(q.x(), q.y(), 0.0);
    }
    if (edge.size() < config.min_edge_points)
    {
      res.message = "no straight edge ahead (" + std::to_string(edge.size()) + " returns " +
                    fmt(config.edge_min_height_m) + "-" + fmt(config.edge_max_height_m) +
                    " m above the floor, need " + std::to_string(config.min_edge_points) +
                    "): yaw is unobservable on a featureless floor";
      return res;
    }
    pcl::SACSegmentation<pcl::PointXYZ> line_seg;
    line_seg.setModelType(pcl::SACMODEL_PARALLEL_LINE);
    line_seg.setMethodType(pcl::SAC_RANSAC);
    line_seg.setAxis(Eigen::Vector3f::UnitY());
    line_seg.setEpsAngle(config.max_yaw_rad);
    line_seg.setDistanceThreshold(config.edge_threshold_m);
    line_seg.setMaxIterations(config.max_iterations);
    line_seg.setInputCloud(toPcl(edge));
    pcl::PointIndices line_inliers;
    pcl::ModelCoefficients line;
    line_seg.segment(line_inliers, line);
    res.edge_inlier_count = line_inliers.indices.size();
    if (line_inliers.indices.size() < config.min_edge_points)
    {
      res.message = "no straight edge within " + fmt(config.max_yaw_rad) + " rad of base_link y ahead (" +
                    std::to_string(line_inliers.indices.size()) + " inliers)";
      return res;
    }
    // Least-squares direction of the inliers (principal axis in the horizontal plane).
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int i : line_inliers.indices)
      c += edge[static_cast<std::size_t>(i)].head<2>();
    c /= static_cast<double>(line_inliers.indices.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int i : line_inliers.indices)
    {
      const Eigen::Vector2d v = edge[static_cast<std::size_t>(i)].head<2>() - c;
      cov += v * v.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    Eigen::Vector2d dir = es.eigenvectors().col(1);
    if (dir.y() < 0)
      dir = -dir;
    res.yaw_rad = std::atan2(dir.x(), dir.y());
  }

  res.success = true;
  res.message = "roll " + fmt(res.roll_rad * 180.0 / M_PI) + " deg, yaw " + fmt(res.yaw_rad * 180.0 / M_PI) +
                " deg, height error " + fmt(res.height_error_m) + " m, pitch (not corrected) " +
                fmt(res.pitch_rad * 180.0 / M_PI) + " deg, " + std::to_string(res.inlier_count) + " floor and " +
                std::to_string(res.edge_inlier_count) + " edge inliers";
  return res;
}
}  // namespace rover_turn_assist::cloud
