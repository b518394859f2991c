#pragma once
/// @file Ackermann wheel odometry from C167 telemetry, and the planar pose algebra it needs.
#include <cstdint>

#include "rover_turn_assist/base_protocol/messages.h"

namespace rover_turn_assist::base_protocol
{
/// Planar pose of base_link: position [m] and heading [rad] in some fixed frame.
struct PlanarPose
{
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// @return b expressed in the frame of a (a^-1 * b); yaw wrapped to (-pi, pi].
PlanarPose relativePose(const PlanarPose& a, const PlanarPose& b);
/// @return a * b (b given in the frame of a); yaw wrapped to (-pi, pi].
PlanarPose composePose(const PlanarPose& a, const PlanarPose& b);
/// Drive distance_m [m] (signed) at constant curvature_1pm [1/m] from pose. Exact arc.
PlanarPose driveArc(const PlanarPose& pose, double distance_m, double curvature_1pm);

/// Angles of the two front wheels [rad] for a virtual centre-wheel angle (Ackermann geometry).
/// @param steering_rad virtual centre wheel, positive left; |steering_rad| < pi/2.
void frontWheelAngles(double steering_rad, double wheelbase_m, double track_m, double& left_rad, double& right_rad);

/// What the odometry knows after the last accepted telemetry sample.
struct OdometryState
{
  PlanarPose pose;               ///< in the odometry frame (starts at 0, 0, 0)
  double speed_mps = 0.0;        ///< rear-axle midpoint, from the encoders
  double yaw_rate_rad_s = 0.0;   ///< from the gyro
  double rear_left_m = 0.0;      ///< wheel path lengths since start (for the wheel joints)
  double rear_right_m = 0.0;
  double front_left_m = 0.0;
  double front_right_m = 0.0;
  double distance_m = 0.0;       ///< total path length driven (magnitude)
};

/// Integrates rear-wheel encoder ticks: ds = (dl + dr) / 2, dyaw = (dr - dl) / track (exact for a
/// rear axle that does not slip), position along the mean heading of the step.
class WheelOdometry
{
public:
  /// @throw ConfigError unless track_m, wheelbase_m and ticks_per_m are positive and finite.
  WheelOdometry(double track_m, double wheelbase_m, double ticks_per_m, double max_step_m = 0.5);
  /// The encoder resolution reported by HELLO_ACK. @throw ConfigError if not positive.
  void setTicksPerM(double ticks_per_m);
  /// A new C167 session: the next sample only sets the tick reference, so the pose never jumps
  /// across a reconnect (motion during the gap is lost, the rover is stopped by its watchdog).
  void restartSession() { have_reference_ = false; }
  /// Integrate one telemetry sample. @return false if it was only a reference or was rejected as
  /// a glitch (a step longer than max_step_m); a glitch resets the reference.
  bool update(const Telemetry& t);
  const OdometryState& state() const { return state_; }
  std::uint64_t glitches() const { return glitches_; }

private:
  double track_m_;
  double wheelbase_m_;
  double ticks_per_m_;
  double max_step_m_;
  bool have_reference_ = false;
  Telemetry last_;
  OdometryState state_;
  std::uint64_t glitches_ = 0;
};
}  // namespace rover_turn_assist::base_protocol
