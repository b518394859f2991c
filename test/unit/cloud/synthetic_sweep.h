#pragma once
// Synthetic stop-and-scan sweeps for the cloud tests: exact ray casting of a known laser mount onto
// a floor (z = 0) and optional vertical walls, so expected results are known in closed form.
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "rover_turn_assist/cloud/mount_calibration.h"
#include "rover_turn_assist/cloud/scan_projection.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::cloud::test
{
// URG-04LX: 682 rays (steps 44..725), 1024 steps per turn, 100 ms per turn.
inline ScanRays urgScanTemplate()
{
  ScanRays s;
  s.angle_increment_rad = 2.0 * M_PI / 1024.0;
  s.angle_min_rad = (44 - 384) * s.angle_increment_rad;
  s.time_increment_s = 0.1 / 1024.0;
  s.range_min_m = 0.02;
  s.range_max_m = 5.6;
  s.ranges_m.assign(682, std::numeric_limits<float>::quiet_NaN());
  return s;
}

// A vertical wall x = x_m (base_link) between y_min and y_max, from the floor up to height_m.
struct Wall
{
  double x_m;
  double y_min_m;
  double y_max_m;
  double height_m;
};

// A wall along x at y = y_m (side wall of a corridor).
struct SideWall
{
  double y_m;
  double height_m;
};

enum class Hit
{
  None,
  Floor,
  Wall
};

struct SyntheticScan
{
  double tilt_rad;
  ScanRays rays;
  std::vector<Hit> hits;
};

// Scans of a stationary rover (base_link = world) at tilts from tilt_min to tilt_max.
inline std::vector<SyntheticScan> synthesiseSweep(const common::VehicleGeometry& true_geometry, int scans,
                                                  const std::vector<Wall>& walls,
                                                  const std::vector<SideWall>& side_walls = {}, double noise_m = 0.0,
                                                  unsigned seed = 7)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<SyntheticScan> out;
  for (int k = 0; k < scans; ++k)
  {
    const double tilt = true_geometry.tilt_min_rad +
                        (true_geometry.tilt_max_rad - true_geometry.tilt_min_rad) * k / std::max(1, scans - 1);
    SyntheticScan sc{tilt, urgScanTemplate(), {}};
    sc.hits.assign(sc.rays.ranges_m.size(), Hit::None);
    const Eigen::Isometry3d T = true_geometry.laserPose(tilt);
    const Eigen::Vector3d o = T.translation();
    for (std::size_t i = 0; i < sc.rays.ranges_m.size(); ++i)
    {
      const double a = sc.rays.angle_min_rad + i * sc.rays.angle_increment_rad;
      const Eigen::Vector3d d = T.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      double best = std::numeric_limits<double>::infinity();
      Hit hit = Hit::None;
      if (d.z() < -1e-9)
      {
        best = -o.z() / d.z();
        hit = Hit::Floor;
      }
      for (const auto& w : walls)
      {
        if (std::abs(d.x()) < 1e-12)
          continue;
        const double t = (w.x_m - o.x()) / d.x();
        const Eigen::Vector3d p = o + t * d;
        if (t > 0 && t < best && p.y() >= w.y_min_m && p.y() <= w.y_max_m && p.z() >= 0 && p.z() <= w.height_m)
        {
          best = t;
          hit = Hit::Wall;
        }
      }
      for (const auto& w : side_walls)
      {
        if (std::abs(d.y()) < 1e-12)
          continue;
        const double t = (w.y_m - o.y()) / d.y();
        const Eigen::Vector3d p = o + t * d;
        if (t > 0 && t < best && p.z() >= 0 && p.z() <= w.height_m)
        {
          best = t;
          hit = Hit::Wall;
        }
      }
      if (hit == Hit::None || best > sc.rays.range_max_m)
      {
        sc.rays.ranges_m[i] = std::numeric_limits<float>::infinity();  // REP-117: no return
        continue;
      }
      sc.rays.ranges_m[i] = static_cast<float>(best + (noise_m > 0 ? noise(rng) * noise_m : 0.0));
      sc.hits[i] = hit;
    }
    out.push_back(std::move(sc));
  }
  return out;
}

// The sweep as the cloud node would compute it with a (possibly wrong) model geometry.
inline std::vector<SweepPoint> reconstruct(const std::vector<SyntheticScan>& sweep,
                                           const common::VehicleGeometry& model_geometry,
                                           std::vector<Hit>* hits = nullptr)
{
  std::vector<SweepPoint> pts;
  for (const auto& sc : sweep)
  {
    ScanPoses poses;
    poses.T_fixed_laser_first = poses.T_fixed_laser_last = model_geometry.laserPose(sc.tilt_rad);
    poses.tilt_first_rad = poses.tilt_last_rad = sc.tilt_rad;
    projectScan(sc.rays, poses, pts);
    if (hits)
      for (std::size_t i = 0; i < sc.hits.size(); ++i)
      {
        const float r = sc.rays.ranges_m[i];
        if (std::isfinite(r) && r >= sc.rays.range_min_m && r <= sc.rays.range_max_m)
          hits->push_back(sc.hits[i]);
      }
  }
  return pts;
}

// The cloud as mount calibration takes it (base_link = the cloud's frame here).
inline std::vector<TiltedPoint> toTilted(const std::vector<SweepPoint>& pts)
{
  std::vector<TiltedPoint> out;
  out.reserve(pts.size());
  for (const auto& p : pts)
    out.push_back({Eigen::Vector3d(p.x, p.y, p.z), p.tilt_rad});
  return out;
}
}  // namespace rover_turn_assist::cloud::test
