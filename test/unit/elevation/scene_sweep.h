#pragma once
// Test helper: one tilt sweep of a simulated URG-04LX over a sim scene, as map-frame points.
#include <random>
#include <vector>

#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/sim/world.h"

namespace rover_turn_assist::elevation::test
{
/// Sweep the tilt from the lower to the upper URDF limit in tilt_step_rad steps from base_link at
/// T_world_base; each scan has the URG's 682 steps (44..725 of 1024 per turn). Range noise is
/// Gaussian [m].
inline std::vector<Point3f> sceneSweepFrom(const sim::World& world, const Eigen::Isometry3d& T_world_base,
                                           double tilt_step_rad, double range_noise_m, unsigned seed)
{
  const common::VehicleGeometry& v = world.geometry();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, range_noise_m);
  std::vector<Point3f> pts;
  for (double tilt = v.tilt_min_rad; tilt <= v.tilt_max_rad + 1e-9; tilt += tilt_step_rad)
  {
    const Eigen::Isometry3d T_world_laser = T_world_base * v.laserPose(tilt);
    for (int step = 44; step <= 725; ++step)
    {
      const double a = (step - 384) * 2.0 * M_PI / 1024.0;
      const Eigen::Vector3d dir = T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      double incidence;
      const double r = world.castRay(T_world_laser.translation(), dir, 5.6, incidence);
      if (r < 0.02)
        continue;
      const Eigen::Vector3d p = T_world_laser.translation() + dir * (r + (range_noise_m > 0 ? noise(rng) : 0.0));
      pts.push_back(Point3f{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
    }
  }
  return pts;
}

/// The same with the rover standing on the scene's ground at pose.
inline std::vector<Point3f> sceneSweep(const sim::World& world, const sim::Pose2& pose, double tilt_step_rad,
                                       double range_noise_m, unsigned seed)
{
  return sceneSweepFrom(world, world.baseTransform(pose), tilt_step_rad, range_noise_m, seed);
}
}  // namespace rover_turn_assist::elevation::test
