#include "rover_turn_assist/cloud/scan_projection.h"

#include <cmath>

namespace rover_turn_assist::cloud
{
std::size_t projectScan(const ScanRays& scan, const ScanPoses& poses, std::vector<SweepPoint>& out)
{
  const std::size_t n = scan.ranges_m.size();
  if (n == 0)
    return 0;
  const Eigen::Quaterniond q0(poses.T_fixed_laser_first.linear());
  Eigen::Quaterniond q1(poses.T_fixed_laser_last.linear());
  if (q0.dot(q1) < 0.0)
    q1.coeffs() = -q1.coeffs();  // the shorter way round, as slerp takes it
  const Eigen::Vector3d t0 = poses.T_fixed_laser_first.translation();
  const Eigen::Vector3d t1 = poses.T_fixed_laser_last.translation();
  const double inv_span = n > 1 ? 1.0 / static_cast<double>(n - 1) : 0.0;
  // slerp(q0, q1, i / (n-1)) = q0 * (q0^-1 q1)^(i / (n-1)): one constant rotation step per ray,
  // accumulated, is the same interpolation without a slerp per ray.
  const Eigen::AngleAxisd whole(q0.conjugate() * q1);
  const Eigen::Matrix3d R_step = Eigen::AngleAxisd(whole.angle() * inv_span, whole.axis()).toRotationMatrix();
  const Eigen::Vector3d t_step = (t1 - t0) * inv_span;
  Eigen::Matrix3d R = q0.toRotationMatrix();
  Eigen::Vector3d t = t0;
  // The beam direction turns by a constant increment too (angle-addition recurrence, no sin/cos per ray).
  const double cd = std::cos(scan.angle_increment_rad), sd = std::sin(scan.angle_increment_rad);
  double ca = std::cos(scan.angle_min_rad), sa = std::sin(scan.angle_min_rad);
  std::size_t added = 0;
  out.reserve(out.size() + n);
  for (std::size_t i = 0; i < n; ++i, R = R * R_step, t += t_step)
  {
    const double r = scan.ranges_m[i];
    if (i > 0)
    {
      const double c = ca * cd - sa * sd;
      sa = sa * cd + ca * sd;
      ca = c;
    }
    if (!std::isfinite(r) || r < scan.range_min_m || r > scan.range_max_m)
      continue;
    const double s = static_cast<double>(i) * inv_span;
    const Eigen::Vector3d p = R * Eigen::Vector3d(r * ca, r * sa, 0.0) + t;
    SweepPoint sp;
    sp.x = static_cast<float>(p.x());
    sp.y = static_cast<float>(p.y());
    sp.z = static_cast<float>(p.z());
    sp.tilt_rad = static_cast<float>(poses.tilt_first_rad + s * (poses.tilt_last_rad - poses.tilt_first_rad));
    sp.time_offset_s = static_cast<float>(static_cast<double>(i) * scan.time_increment_s);
    out.push_back(sp);
    ++added;
  }
  return added;
}
}  // namespace rover_turn_assist::cloud
