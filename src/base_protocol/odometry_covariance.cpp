#include "rover_turn_assist/base_protocol/odometry_covariance.h"

#include <algorithm>
#include <cmath>

namespace rover_turn_assist::base_protocol
{
namespace
{
// The C167 brakes at this rate when its watchdog trips (docs/c167_protocol.md, section 5).
constexpr double WATCHDOG_BRAKING_MPS2 = 1.0;
// Encoder speed, gyro rate and inclinometer angles: one value for each, from the sensors' noise.
constexpr double MEASURED_VARIANCE = 1e-4;
}  // namespace

std::array<double, 36> poseCovariance(const OdometryState& state)
{
  std::array<double, 36> c{};
  const PoseStdDev sigma = poseStdDev(state);
  c[0] = c[7] = sigma.xy_m * sigma.xy_m;
  c[14] = c[21] = c[28] = UNOBSERVED_VARIANCE;
  c[35] = sigma.yaw_rad * sigma.yaw_rad;
  return c;
}

std::array<double, 36> twistCovariance()
{
  std::array<double, 36> c{};
  c[0] = c[7] = c[35] = MEASURED_VARIANCE;
  c[14] = c[21] = c[28] = UNOBSERVED_VARIANCE;
  return c;
}

std::array<double, 9> imuOrientationCovariance(const OdometryState& state)
{
  std::array<double, 9> c{};
  const double sigma_yaw = poseStdDev(state).yaw_rad;
  c[0] = c[4] = MEASURED_VARIANCE;
  c[8] = sigma_yaw * sigma_yaw;
  return c;
}

std::array<double, 9> imuAngularVelocityCovariance()
{
  std::array<double, 9> c{};
  c[0] = c[4] = UNOBSERVED_VARIANCE;
  c[8] = MEASURED_VARIANCE;
  return c;
}

OutageLimits outageLimits(const OutageModelInput& in)
{
  OutageLimits l;
  l.max_speed_mps = std::max(in.max_speed_mps, in.max_reverse_speed_mps);
  l.max_curvature_1pm = std::tan(in.max_steering_rad) / in.wheelbase_m;
  l.unknown_motion_m = l.max_speed_mps * (in.telemetry_timeout_s + in.watchdog_s) +
                       l.max_speed_mps * l.max_speed_mps / (2.0 * WATCHDOG_BRAKING_MPS2);
  return l;
}
}  // namespace rover_turn_assist::base_protocol
