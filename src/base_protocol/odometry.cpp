#include "rover_turn_assist/base_protocol/odometry.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
namespace
{
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

// Counters wrap modulo 2^32; the signed difference of the unsigned values is wrap-safe.
std::int32_t tickDelta(std::int32_t now, std::int32_t before)
{
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(now) - static_cast<std::uint32_t>(before));
}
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

PoseStdDev poseStdDev(const OdometryState& state)
{
  const double xy = 0.01 + 0.02 * state.distance_m;
  const double yaw = 0.01 + 0.05 * state.distance_m;
  return {std::sqrt(xy * xy + state.outage_variance_xy_m2), std::sqrt(yaw * yaw + state.outage_variance_yaw_rad2)};
}

const char* outageJoinName(OutageJoin::Kind kind)
{
  switch (kind)
  {
    case OutageJoin::Kind::BRIDGED: return "bridged";
    case OutageJoin::Kind::POWER_CYCLE: return "C167 power cycle";
    case OutageJoin::Kind::IMPLAUSIBLE: return "implausible encoder jump";
  }
  return "?";
}

std::vector<double> encodeCheckpoint(const OdometryCheckpoint& c)
{
  const OdometryState& s = c.state;
  return {s.pose.x_m,
          s.pose.y_m,
          s.pose.yaw_rad,
          s.distance_m,
          s.outage_variance_xy_m2,
          s.outage_variance_yaw_rad2,
          s.rear_left_m,
          s.rear_right_m,
          s.front_left_m,
          s.front_right_m,
          static_cast<double>(c.ticks_left),
          static_cast<double>(c.ticks_right),
          static_cast<double>(c.time_ms),
          c.host_time_s};
}

OdometryCheckpoint decodeCheckpoint(const std::vector<double>& v)
{
  if (v.size() != 14)
    throw DataError("odometry checkpoint: 14 numbers expected, got " + std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x))
      throw DataError("odometry checkpoint: a value is not finite");
  const auto integer = [](double x, double lo, double hi, const char* what) {
    if (x != std::floor(x) || x < lo || x > hi)
      throw DataError(std::string("odometry checkpoint: ") + what + " " + std::to_string(x) + " is not a wire value");
    return x;
  };
  OdometryCheckpoint c;
  OdometryState& s = c.state;
  s.pose = {v[0], v[1], wrap(v[2])};
  s.distance_m = v[3];
  s.outage_variance_xy_m2 = v[4];
  s.outage_variance_yaw_rad2 = v[5];
  if (s.distance_m < 0.0 || s.outage_variance_xy_m2 < 0.0 || s.outage_variance_yaw_rad2 < 0.0)
    throw DataError("odometry checkpoint: distance and variances must not be negative");
  s.rear_left_m = v[6];
  s.rear_right_m = v[7];
  s.front_left_m = v[8];
  s.front_right_m = v[9];
  c.ticks_left = static_cast<std::int32_t>(integer(v[10], INT32_MIN, INT32_MAX, "ticks left"));
  c.ticks_right = static_cast<std::int32_t>(integer(v[11], INT32_MIN, INT32_MAX, "ticks right"));
  c.time_ms = static_cast<std::uint32_t>(integer(v[12], 0.0, UINT32_MAX, "C167 time"));
  c.host_time_s = v[13];
  return c;
}

WheelOdometry::WheelOdometry(double track_m, double wheelbase_m, double ticks_per_m, double max_step_m)
  : track_m_(track_m),
    wheelbase_m_(wheelbase_m),
    ticks_per_m_(ticks_per_m),
    max_step_m_(max_step_m)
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

void WheelOdometry::setOutageLimits(const OutageLimits& limits)
{
  const auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(limits.max_speed_mps) || !positive(limits.max_curvature_1pm) || !positive(limits.clock_tolerance_s) ||
      !nonNegative(limits.unknown_motion_m) || !nonNegative(limits.margin_m))
    throw ConfigError(
        "odometry: outage limits must be positive (speed, curvature, clock tolerance) or >= 0 "
        "(unknown motion, margin)");
  limits_ = limits;
}

std::optional<OdometryCheckpoint> WheelOdometry::checkpoint() const
{
  if (!have_reference_)
    return std::nullopt;
  OdometryCheckpoint c;
  c.state = state_;
  c.ticks_left = last_.ticks_left;
  c.ticks_right = last_.ticks_right;
  c.time_ms = last_.time_ms;
  c.host_time_s = last_host_s_;
  return c;
}

void WheelOdometry::resume(const OdometryCheckpoint& c)
{
  state_ = c.state;
  state_.speed_mps = state_.yaw_rate_rad_s = 0.0;
  last_ = Telemetry{};
  last_.ticks_left = c.ticks_left;
  last_.ticks_right = c.ticks_right;
  last_.time_ms = c.time_ms;
  last_host_s_ = c.host_time_s;
  have_reference_ = true;
  new_session_ = true;
}

void WheelOdometry::reference(const Telemetry& t, double host_time_s)
{
  last_ = t;
  last_host_s_ = host_time_s;
  have_reference_ = true;
  state_.speed_mps = 0.0;
  state_.yaw_rate_rad_s = t.gyro_z_rad_s;
}

void WheelOdometry::integrate(double dl, double dr, double steering_rad)
{
  const double ds = 0.5 * (dl + dr);
  const double dyaw = (dr - dl) / track_m_;
  if (ds != 0.0)
    state_.pose = driveArc(state_.pose, ds, dyaw / ds);
  else
    state_.pose.yaw_rad = wrap(state_.pose.yaw_rad + dyaw);
  state_.rear_left_m += dl;
  state_.rear_right_m += dr;
  // A front wheel turns about the same centre as the rear wheel on its side, on a longer radius.
  double fl = 0.0, fr = 0.0;
  frontWheelAngles(steering_rad, wheelbase_m_, track_m_, fl, fr);
  state_.front_left_m += dl / std::cos(fl);
  state_.front_right_m += dr / std::cos(fr);
  state_.distance_m += std::abs(ds);
}

OutageJoin WheelOdometry::join(const Telemetry& t, double host_time_s)
{
  OutageJoin j;
  const double host_dt = host_time_s - last_host_s_;
  // The C167 clock wraps like the counters. A restarted clock runs behind the host's by the old
  // uptime (or steps back); a continuing one only by the difference of two delivery latencies.
  const double clock_dt = static_cast<std::int32_t>(t.time_ms - last_.time_ms) / 1000.0;
  // A host clock that went back (a checkpoint of another boot) cannot tell either: fresh as well.
  if (host_dt < 0.0 || clock_dt < 0.0 || clock_dt < host_dt - limits_.clock_tolerance_s)
  {
    j.kind = OutageJoin::Kind::POWER_CYCLE;
    j.duration_s = host_dt;
  }
  else
  {
    j.duration_s = clock_dt;
    j.left_m = tickDelta(t.ticks_left, last_.ticks_left) / ticks_per_m_;
    j.right_m = tickDelta(t.ticks_right, last_.ticks_right) / ticks_per_m_;
    // In a turn the outer wheel runs faster than the rear-axle midpoint.
    const double wheel_max_m =
        limits_.max_speed_mps * (1.0 + 0.5 * track_m_ * limits_.max_curvature_1pm) * clock_dt + limits_.margin_m;
    if (std::abs(j.left_m) > wheel_max_m || std::abs(j.right_m) > wheel_max_m)
      j.kind = OutageJoin::Kind::IMPLAUSIBLE;
  }
  if (j.kind != OutageJoin::Kind::BRIDGED)
  {
    ++fresh_references_;
    const double unknown = limits_.unknown_motion_m;
    state_.outage_variance_xy_m2 += unknown * unknown;
    state_.outage_variance_yaw_rad2 += std::pow(limits_.max_curvature_1pm * unknown, 2);
    return j;
  }
  // One arc with the encoders' exact total length and heading change. Any path of length L with
  // |curvature| <= k between the same headings ends within (k^2 - a^2) L^2 / (4 k) of it, a = the
  // arc's curvature (docs/base_protocol.md).
  const double ds = 0.5 * (j.left_m + j.right_m);
  const double curvature = ds != 0.0 ? (j.right_m - j.left_m) / track_m_ / ds : 0.0;
  const double k = limits_.max_curvature_1pm;
  const double a = std::min(k, std::abs(curvature));
  j.model_error_m = (k * k - a * a) * ds * ds / (4.0 * k);
  integrate(j.left_m, j.right_m, std::atan(wheelbase_m_ * curvature));
  state_.outage_variance_xy_m2 += j.model_error_m * j.model_error_m;
  ++bridged_;
  return j;
}

bool WheelOdometry::update(const Telemetry& t, double host_time_s)
{
  last_join_.reset();
  if (!have_reference_)
  {
    new_session_ = false;
    reference(t, host_time_s);
    return false;
  }
  if (new_session_)
  {
    new_session_ = false;
    last_join_ = join(t, host_time_s);
    // The outage's mean speed is no speed of the rover now: unknown until the next step.
    reference(t, host_time_s);
    return last_join_->kind == OutageJoin::Kind::BRIDGED;
  }
  const double dl = tickDelta(t.ticks_left, last_.ticks_left) / ticks_per_m_;
  const double dr = tickDelta(t.ticks_right, last_.ticks_right) / ticks_per_m_;
  const double dt = static_cast<std::uint32_t>(t.time_ms - last_.time_ms) / 1000.0;
  if (std::abs(dl) > max_step_m_ || std::abs(dr) > max_step_m_)
  {
    ++glitches_;
    last_ = t;
    last_host_s_ = host_time_s;
    return false;
  }
  integrate(dl, dr, t.steering_rad);
  state_.speed_mps = dt > 0.0 ? 0.5 * (dl + dr) / dt : state_.speed_mps;
  state_.yaw_rate_rad_s = t.gyro_z_rad_s;
  last_ = t;
  last_host_s_ = host_time_s;
  return true;
}
}  // namespace rover_turn_assist::base_protocol
