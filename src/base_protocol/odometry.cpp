#include "rover_turn_assist/base_protocol/odometry.h"

#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
namespace
{
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

PlanarPose relativePose(const PlanarPose& a, const PlanarPose& b)
{
  const double dx = b.x_m - a.x_m;
  const double dy = b.y_m - a.y_m;
  const double c = std::cos(a.yaw_rad);
  const double s = std::sin(a.yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy, wrap(b.yaw_rad - a.yaw_rad)};
}

PlanarPose composePose(const PlanarPose& a, const PlanarPose& b)
{
  const double c = std::cos(a.yaw_rad);
  const double s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, wrap(a.yaw_rad + b.yaw_rad)};
}

PlanarPose driveArc(const PlanarPose& pose, double distance_m, double curvature_1pm)
{
  const double dyaw = distance_m * curvature_1pm;
  PlanarPose step;
  if (std::abs(dyaw) < 1e-9)
  {
    step.x_m = distance_m;
  }
  else
  {
    step.x_m = std::sin(dyaw) / curvature_1pm;
    step.y_m = (1.0 - std::cos(dyaw)) / curvature_1pm;
  }
  step.yaw_rad = dyaw;
  return composePose(pose, step);
}

void frontWheelAngles(double steering_rad, double wheelbase_m, double track_m, double& left_rad, double& right_rad)
{
  // Each front wheel points perpendicular to the line from the instantaneous centre of rotation
  // (on the rear axle line, at y = wheelbase / tan(steering)).
  const double t = std::tan(steering_rad);
  left_rad = std::atan(wheelbase_m * t / (wheelbase_m - 0.5 * track_m * t));
  right_rad = std::atan(wheelbase_m * t / (wheelbase_m + 0.5 * track_m * t));
}

WheelOdometry::WheelOdometry(double track_m, double wheelbase_m, double ticks_per_m, double max_step_m)
  : track_m_(track_m), wheelbase_m_(wheelbase_m), ticks_per_m_(ticks_per_m), max_step_m_(max_step_m)
{
  if (!positive(track_m) || !positive(wheelbase_m) || !positive(ticks_per_m) || !positive(max_step_m))
    throw ConfigError("odometry: track, wheelbase, encoder resolution and max step must be positive");
}

void WheelOdometry::setTicksPerM(double ticks_per_m)
{
  if (!positive(ticks_per_m))
    throw ConfigError("odometry: encoder resolution must be positive, got " + std::to_string(ticks_per_m));
  ticks_per_m_ = ticks_per_m;
}

bool WheelOdometry::update(const Telemetry& t)
{
  if (!have_reference_)
  {
    last_ = t;
    have_reference_ = true;
    state_.speed_mps = 0.0;
    state_.yaw_rate_rad_s = t.gyro_z_rad_s;
    return false;
  }
  // Counters wrap modulo 2^32; the signed difference of the unsigned values is wrap-safe.
  const auto delta = [](std::int32_t now, std::int32_t before) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(now) - static_cast<std::uint32_t>(before));
  };
  const double dl = delta(t.ticks_left, last_.ticks_left) / ticks_per_m_;
  const double dr = delta(t.ticks_right, last_.ticks_right) / ticks_per_m_;
  const double dt = static_cast<std::uint32_t>(t.time_ms - last_.time_ms) / 1000.0;
  const double ds = 0.5 * (dl + dr);
  if (std::abs(dl) > max_step_m_ || std::abs(dr) > max_step_m_)
  {
    ++glitches_;
    last_ = t;
    return false;
  }
  const double dyaw = (dr - dl) / track_m_;
  const double mid_yaw = state_.pose.yaw_rad + 0.5 * dyaw;
  state_.pose.x_m += ds * std::cos(mid_yaw);
  state_.pose.y_m += ds * std::sin(mid_yaw);
  state_.pose.yaw_rad = wrap(state_.pose.yaw_rad + dyaw);
  state_.speed_mps = dt > 0.0 ? ds / dt : state_.speed_mps;
  state_.yaw_rate_rad_s = t.gyro_z_rad_s;
  state_.rear_left_m += dl;
  state_.rear_right_m += dr;
  // A front wheel turns about the same centre as the rear wheel on its side, on a longer radius.
  double fl = 0.0, fr = 0.0;
  frontWheelAngles(t.steering_rad, wheelbase_m_, track_m_, fl, fr);
  state_.front_left_m += dl / std::cos(fl);
  state_.front_right_m += dr / std::cos(fr);
  state_.distance_m += std::abs(ds);
  last_ = t;
  return true;
}
}  // namespace rover_turn_assist::base_protocol
