#include "rover_turn_assist/cloud/scan_projection.h"

#include <cmath>
#include <limits>
#include <string>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
std::vector<std::size_t> knotRays(std::size_t n, std::size_t stride)
{
  if (stride == 0)
    throw DataError("knot stride must be > 0");
  std::vector<std::size_t> rays;
  for (std::size_t i = 0; i + 1 < n; i += stride)
    rays.push_back(i);
  if (n > 0)
    rays.push_back(n - 1);
  return rays;
}

std::size_t projectScan(const ScanRays& scan, const std::vector<PoseKnot>& knots, std::vector<SweepPoint>& out)
{
  const std::size_t n = scan.ranges_m.size();
  if (n == 0)
    return 0;
  if (knots.empty() || knots.front().ray != 0 || knots.back().ray != n - 1 || (n > 1 && knots.size() < 2))
    throw DataError("scan projection: knots must start at ray 0 and end at ray " + std::to_string(n - 1));
  for (std::size_t k = 1; k < knots.size(); ++k)
    if (knots[k].ray <= knots[k - 1].ray)
      throw DataError("scan projection: knot rays must increase");
  // The beam direction turns by a constant increment (angle-addition recurrence, no sin/cos per ray).
  const double cd = std::cos(scan.angle_increment_rad), sd = std::sin(scan.angle_increment_rad);
  double ca = std::cos(scan.angle_min_rad), sa = std::sin(scan.angle_min_rad);
  std::size_t added = 0;
  out.reserve(out.size() + n);
  std::size_t i = 0;
  for (std::size_t k = 0; k < knots.size(); ++k)
  {
    const PoseKnot& a = knots[k];
    const PoseKnot& b = k + 1 < knots.size() ? knots[k + 1] : knots[k];
    const std::size_t end = k + 1 < knots.size() ? b.ray : n;  // the last knot's own ray closes the scan
    const Eigen::Quaterniond q0(a.T_fixed_laser.linear());
    Eigen::Quaterniond q1(b.T_fixed_laser.linear());
    if (q0.dot(q1) < 0.0)
      q1.coeffs() = -q1.coeffs();  // the shorter way round, as slerp takes it
    const double inv_span = b.ray > a.ray ? 1.0 / static_cast<double>(b.ray - a.ray) : 0.0;
    // slerp(q0, q1, j / span) = q0 * (q0^-1 q1)^(j / span): one constant rotation step per ray,
    // accumulated, is the same interpolation without a slerp per ray.
    const Eigen::AngleAxisd whole(q0.conjugate() * q1);
    const Eigen::Matrix3d R_step = Eigen::AngleAxisd(whole.angle() * inv_span, whole.axis()).toRotationMatrix();
    const Eigen::Vector3d t_step = (b.T_fixed_laser.translation() - a.T_fixed_laser.translation()) * inv_span;
    Eigen::Matrix3d R = q0.toRotationMatrix();
    Eigen::Vector3d t = a.T_fixed_laser.translation();
    for (; i < end; ++i, R = R * R_step, t += t_step)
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
      const double s = static_cast<double>(i - a.ray) * inv_span;
      const Eigen::Vector3d p = R * Eigen::Vector3d(r * ca, r * sa, 0.0) + t;
      SweepPoint sp;
      sp.x = static_cast<float>(p.x());
      sp.y = static_cast<float>(p.y());
      sp.z = static_cast<float>(p.z());
      sp.tilt_rad = static_cast<float>(a.tilt_rad + s * (b.tilt_rad - a.tilt_rad));
      sp.time_offset_s = static_cast<float>(static_cast<double>(i) * scan.time_increment_s);
      out.push_back(sp);
      ++added;
    }
  }
  return added;
}

std::size_t dropMixedPixels(ScanRays& scan, double min_angle_rad)
{
  if (!(min_angle_rad >= 0.0 && min_angle_rad < M_PI / 2.0))
    throw DataError("mixed pixel filter: min_angle_rad must be in [0, pi/2), got " + std::to_string(min_angle_rad));
  const std::vector<float> given = scan.ranges_m;
  const auto usable = [&](float r) { return std::isfinite(r) && r >= scan.range_min_m && r <= scan.range_max_m; };
  const double sd = std::sin(scan.angle_increment_rad), cd = std::cos(scan.angle_increment_rad);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < given.size(); ++i)
  {
    if (!usable(given[i]))
      continue;
    for (std::size_t j : {i - 1, i + 1})
    {
      if (j >= given.size() || !usable(given[j]))  // i - 1 wraps round for i = 0
        continue;
      // In the scan plane with ray i along x: the point's way back to the laser is -x, its
      // neighbour lies at r_j (cos d, sin d).
      const double angle = std::atan2(std::abs(given[j] * sd), given[i] - given[j] * cd);
      if (angle < min_angle_rad || angle > M_PI - min_angle_rad)
      {
        scan.ranges_m[i] = std::numeric_limits<float>::quiet_NaN();
        ++dropped;
        break;
      }
    }
  }
  return dropped;
}

std::size_t projectScan(const ScanRays& scan, const ScanPoses& poses, std::vector<SweepPoint>& out)
{
  const std::size_t n = scan.ranges_m.size();
  if (n == 0)
    return 0;
  std::vector<PoseKnot> knots{{0, poses.T_fixed_laser_first, poses.tilt_first_rad}};
  if (n > 1)
    knots.push_back({n - 1, poses.T_fixed_laser_last, poses.tilt_last_rad});
  return projectScan(scan, knots, out);
}
}  // namespace rover_turn_assist::cloud
