#include "rover_turn_assist/cloud/mount_calibration.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::cloud
{
namespace
{
// A floor candidate: z(c) = a . (R_c q) + m + dz * u_z for the correction (R_c, dz).
struct Candidate
{
  Eigen::Vector3d p_base;  // as in the cloud
  Eigen::Vector3d q;       // in the modelled laser frame of its scan
  Eigen::Vector3d a;       // row 2 of the modelled R_base_laser: z in base_link of a laser-frame vector
  double m = 0.0;          // z of the modelled laser origin in base_link
};

struct Fit
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // correction rotation, applied after the model's laser frame
  double dz = 0.0;                                  // added to tilt_joint's origin z
  double u_z = 1.0;                                 // base_link z of tilt_base's z axis

  double z(const Candidate& c) const { return c.a.dot(R * c.q) + c.m + dz * u_z; }
};

// Gauss-Newton on sum z^2 over the floor points, the rotation updated on the right
// (R <- R exp([w]x)): dz/dw = q x (R^T a). Returns the normal matrix of the last step.
Eigen::Matrix4d solve(const std::vector<const Candidate*>& floor, Fit& fit)
{
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  for (int iteration = 0; iteration < 20; ++iteration)
  {
    H.setZero();
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    for (const Candidate* c : floor)
    {
      Eigen::Vector4d J;
      J.head<3>() = c->q.cross(fit.R.transpose() * c->a);
      J(3) = fit.u_z;
      const double r = fit.z(*c);
      H += J * J.transpose();
      g += J * r;
    }
    const Eigen::Vector4d step = -H.ldlt().solve(g);
    if (!step.allFinite())
      break;
    const Eigen::Vector3d w = step.head<3>();
    if (w.norm() > 0.0)
      fit.R = fit.R * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    fit.dz += step(3);
    if (step.norm() < 1e-12)
      break;
  }
  return H;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Candidate>& candidates)
{
  // As PCL allocates it: Debian's PCL (C++14) frees a cloud it owns last with Eigen's class
  // operator delete, which a plain C++17 `new` bypasses (ASan: alloc-dealloc-mismatch).
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(candidates.size());
  for (const auto& c : candidates)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(c.p_base.x()), static_cast<float>(c.p_base.y()),
                                   static_cast<float>(c.p_base.z())));
  return cloud;
}

std::string fmt(double v)
{
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

std::string deg(double rad) { return fmt(rad * 180.0 / M_PI) + " deg"; }
}  // namespace

MountCorrection MountCalibrationResult::correction() const
{
  MountCorrection c;
  c.roll_rad = roll_rad;
  c.pitch_rad = pitch_rad;
  c.yaw_rad = yaw_rad;
  c.z_offset_m = -height_error_m;
  return c;
}

void validate(const MountCalibrationConfig& c)
{
  common::requirePositive(c.max_range_m, "max_range_m");
  common::requirePositive(c.floor_search_height_m, "floor_search_height_m");
  common::requirePositive(c.floor_threshold_m, "floor_threshold_m");
  common::requirePositive(c.max_floor_tilt_rad, "max_floor_tilt_rad");
  common::requirePositive(c.floor_band_m, "floor_band_m");
  common::requirePositive(c.max_residual_rms_m, "max_residual_rms_m");
  common::requirePositive(c.max_angle_std_rad, "max_angle_std_rad");
  if (c.max_floor_tilt_rad >= M_PI / 2)
    throw ConfigError("max_floor_tilt_rad must be below pi/2");
  // The planarity test compares the inliers with the points of a wider band.
  if (!(c.floor_band_m > c.floor_threshold_m))
    throw ConfigError("floor_band_m must exceed floor_threshold_m");
  if (!(c.min_floor_fraction >= 0.0 && c.min_floor_fraction <= 1.0))
    throw ConfigError("min_floor_fraction must be in [0, 1]");
  if (c.min_floor_points < 5)
    throw ConfigError("min_floor_points must be >= 5 (four unknowns)");
  if (c.max_iterations < 1)
    throw ConfigError("max_iterations must be >= 1");
}

MountCalibrationResult calibrateMount(const std::vector<TiltedPoint>& points, const common::VehicleGeometry& geometry,
                                      const MountCalibrationConfig& config)
{
  validate(config);
  MountCalibrationResult res;
  const Eigen::Vector3d laser0 = geometry.laserPose(0.0).translation();

  std::vector<Candidate> candidates;
  std::size_t valid = 0;
  for (const auto& tp : points)
  {
    const Eigen::Vector3d& p = tp.point_base;
    if (!p.allFinite() || !std::isfinite(tp.tilt_rad))
      continue;
    ++valid;
    if (std::hypot(p.x() - laser0.x(), p.y() - laser0.y()) > config.max_range_m ||
        std::abs(p.z()) > config.floor_search_height_m)
      continue;
    const Eigen::Isometry3d T_base_laser = geometry.laserPose(tp.tilt_rad);
    Candidate c;
    c.p_base = p;
    c.q = T_base_laser.inverse() * p;
    c.a = T_base_laser.linear().row(2).transpose();
    c.m = T_base_laser.translation().z();
    candidates.push_back(c);
  }
  if (valid == 0)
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

  // Robust start: the dominant near-horizontal plane; the misalignment bends the floor by a few
  // centimetres at most, so its inliers are floor returns.
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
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
                  fmt(config.max_floor_tilt_rad) + " rad of horizontal, need " +
                  std::to_string(config.min_floor_points);
    return res;
  }

  // Fit the mount, then re-select the floor with the corrected model (which takes in the far
  // lateral returns the bent floor had pushed out of the plane), twice.
  Fit fit;
  fit.u_z = (geometry.T_base_tilt_base.linear() * Eigen::Vector3d::UnitZ()).z();
  std::vector<const Candidate*> floor;
  for (int i : inliers.indices)
    floor.push_back(&candidates[static_cast<std::size_t>(i)]);
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  for (int round = 0; round < 3; ++round)
  {
    if (round > 0)
    {
      floor.clear();
      for (const auto& c : candidates)
        if (std::abs(fit.z(c)) <= config.floor_threshold_m)
          floor.push_back(&c);
    }
    if (floor.size() < config.min_floor_points)
    {
      res.message = "too few floor points after refinement: " + std::to_string(floor.size()) + ", need " +
                    std::to_string(config.min_floor_points);
      return res;
    }
    H = solve(floor, fit);
  }

  double ss = 0.0;
  for (const Candidate* c : floor)
    ss += fit.z(*c) * fit.z(*c);
  res.inlier_count = floor.size();
  res.residual_rms_m = std::sqrt(ss / static_cast<double>(floor.size()));
  // Walls and obstacles standing on the floor are not evidence against planarity: compare the
  // inliers with the points near floor level only.
  std::size_t floor_level = 0;
  for (const auto& c : candidates)
    if (std::abs(fit.z(c)) < config.floor_band_m)
      ++floor_level;
  const double fraction = static_cast<double>(floor.size()) / static_cast<double>(floor_level);
  if (fraction < config.min_floor_fraction)
  {
    res.message = "the floor is not planar: only " + fmt(100.0 * fraction) + " % of the points within " +
                  fmt(config.floor_band_m) + " m of the fitted floor lie within " + fmt(config.floor_threshold_m) +
                  " m of it";
    return res;
  }
  if (res.residual_rms_m > config.max_residual_rms_m)
  {
    res.message = "the floor is not planar: residual RMS " + fmt(res.residual_rms_m) + " m > " +
                  fmt(config.max_residual_rms_m) + " m";
    return res;
  }
  // Standard deviations of the angles from the residual scatter: large when the floor returns do
  // not separate roll from yaw (e.g. they all come from one tilt angle).
  const double sigma2 = ss / static_cast<double>(floor.size() - 4);
  const Eigen::Vector4d variance = sigma2 * H.ldlt().solve(Eigen::Matrix4d::Identity()).diagonal();
  const double angle_std = std::sqrt(variance.head<3>().maxCoeff());
  if (!(angle_std <= config.max_angle_std_rad))
  {
    res.message = "the mount is unobservable from these floor returns: angle standard deviation " + fmt(angle_std) +
                  " rad > " + fmt(config.max_angle_std_rad) +
                  " rad (the floor must be seen over a range of tilt angles)";
    return res;
  }

  const MountCorrection c = MountCorrection::fromRotation(fit.R, fit.dz);
  res.roll_rad = c.roll_rad;
  res.pitch_rad = c.pitch_rad;
  res.yaw_rad = c.yaw_rad;
  res.height_error_m = -fit.dz;
  res.success = true;
  res.message = "roll " + deg(res.roll_rad) + ", pitch " + deg(res.pitch_rad) + ", yaw " + deg(res.yaw_rad) +
                ", height error " + fmt(res.height_error_m) + " m, " + std::to_string(res.inlier_count) +
                " floor inliers, residual RMS " + fmt(res.residual_rms_m) + " m";
  return res;
}
}  // namespace rover_turn_assist::cloud
