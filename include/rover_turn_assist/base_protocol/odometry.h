#pragma once
/// @file Ackermann wheel odometry from C167 telemetry, and the planar pose algebra it needs.
#include <cstdint>
#include <optional>
#include <vector>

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
  PlanarPose pose;              ///< in the odometry frame (starts at 0, 0, 0)
  double speed_mps = 0.0;       ///< rear-axle midpoint, from the encoders
  double yaw_rate_rad_s = 0.0;  ///< from the gyro
  double rear_left_m = 0.0;     ///< wheel path lengths since start (for the wheel joints)
  double rear_right_m = 0.0;
  double front_left_m = 0.0;
  double front_right_m = 0.0;
  double distance_m = 0.0;  ///< total path length driven (magnitude)
  /// Variance added by link outages on top of the distance-driven model (poseStdDev): the one-arc
  /// model's error of each bridged outage, the unknown motion before each fresh reference.
  double outage_variance_xy_m2 = 0.0;
  double outage_variance_yaw_rad2 = 0.0;
};

/// 1-sigma pose uncertainty of dead reckoning (x and y each, and yaw).
struct PoseStdDev
{
  double xy_m = 0.0;
  double yaw_rad = 0.0;
};
/// sigma_xy = 0.01 m + 2 % of the distance driven, sigma_yaw = 0.01 rad + 0.05 rad/m, each
/// combined with the outages' variance.
PoseStdDev poseStdDev(const OdometryState& state);

/// What bridging a link outage may assume (docs/base_protocol.md, "Odometry across link outages").
struct OutageLimits
{
  double max_speed_mps = 0.5;      ///< fastest the rover is ever driven (either direction)
  double max_curvature_1pm = 1.2;  ///< tan(max steering) / wheelbase
  /// Most the rover can move between the last sample and its watchdog stop: the position
  /// uncertainty a fresh reference adds (the motion it forgets).
  double unknown_motion_m = 0.3;
  /// The C167's clock may lag the host's across an outage by this much (delivery latency) before
  /// the lag counts as a restarted C167 clock.
  double clock_tolerance_s = 1.0;
  double margin_m = 0.01;  ///< added to the distance bound (encoder quantisation, sample timing)
};

/// How the first sample of a new C167 session joined the odometry.
struct OutageJoin
{
  enum class Kind
  {
    BRIDGED,      ///< the encoder difference since the last sample before the outage is one step
    POWER_CYCLE,  ///< the C167 clock restarted (counters reset), or the host clock went back: fresh
    IMPLAUSIBLE   ///< a wheel moved more than the rover can drive in the outage: a fresh reference
  };
  Kind kind = Kind::BRIDGED;
  double duration_s = 0.0;  ///< C167 clock between the two samples (host clock for POWER_CYCLE)
  double left_m = 0.0;      ///< encoder differences (rear wheels, signed)
  double right_m = 0.0;
  double model_error_m = 0.0;  ///< BRIDGED: bound of the one-arc model's position error
};
const char* outageJoinName(OutageJoin::Kind kind);

/// What a restarted process needs to continue the odometry within the same C167 power cycle: the
/// state and the last sample's counters, C167 clock and host time.
struct OdometryCheckpoint
{
  OdometryState state;
  std::int32_t ticks_left = 0;
  std::int32_t ticks_right = 0;
  std::uint32_t time_ms = 0;
  double host_time_s = 0.0;
};
/// As 14 numbers (a parameter-server list): x, y, yaw, distance, the two outage variances, the
/// four wheel paths, ticks left, ticks right, C167 time [ms], host time [s].
std::vector<double> encodeCheckpoint(const OdometryCheckpoint& c);
/// @throw DataError on another length, a non-finite value, a negative distance or variance, or
/// counters / clock that are not integers of their wire range.
OdometryCheckpoint decodeCheckpoint(const std::vector<double>& v);

/// Integrates rear-wheel encoder ticks: ds = (dl + dr) / 2, dyaw = (dr - dl) / track (exact for a
/// rear axle that does not slip), each step as the circular arc through ds and dyaw.
/// Across a C167 link outage or a restart of the process (checkpoint, resume) the counters keep
/// counting, so the first sample of the new session is one step from the last sample before (see
/// OutageLimits, OutageJoin).
class WheelOdometry
{
public:
  /// @throw ConfigError unless track_m, wheelbase_m and ticks_per_m are positive and finite.
  WheelOdometry(double track_m, double wheelbase_m, double ticks_per_m, double max_step_m = 0.5);
  /// The encoder resolution reported by HELLO_ACK. @throw ConfigError if not positive.
  void setTicksPerM(double ticks_per_m);
  /// @throw ConfigError unless speed, curvature and clock tolerance are positive and finite and
  /// unknown motion and margin finite and >= 0.
  void setOutageLimits(const OutageLimits& limits);
  /// A new C167 session: the next sample is joined to the last one of the previous session.
  void restartSession() { new_session_ = true; }
  /// Integrate one telemetry sample received at host_time_s (a monotonic clock, seconds).
  /// @return false if it was only a reference (the very first sample, a fresh reference after an
  /// outage) or was rejected as a glitch (an in-session step longer than max_step_m); a glitch
  /// resets the reference.
  bool update(const Telemetry& t, double host_time_s);
  const OdometryState& state() const { return state_; }
  /// The last sample's state; empty before the first sample.
  std::optional<OdometryCheckpoint> checkpoint() const;
  /// Continue from an earlier process's checkpoint: the next sample is joined to it as after a
  /// link outage (a C167 power cycle in between starts a fresh reference, see OutageJoin).
  void resume(const OdometryCheckpoint& c);
  /// Set by the update() that joined a new session to the previous one, empty after any other.
  const std::optional<OutageJoin>& lastJoin() const { return last_join_; }
  std::uint64_t glitches() const { return glitches_; }
  std::uint64_t bridgedOutages() const { return bridged_; }
  std::uint64_t freshReferences() const { return fresh_references_; }

private:
  void reference(const Telemetry& t, double host_time_s);
  OutageJoin join(const Telemetry& t, double host_time_s);
  /// One step of dl, dr [m]; front wheels at steering_rad.
  void integrate(double dl, double dr, double steering_rad);

  double track_m_;
  double wheelbase_m_;
  double ticks_per_m_;
  double max_step_m_;
  OutageLimits limits_;
  bool have_reference_ = false;
  bool new_session_ = false;
  Telemetry last_;
  double last_host_s_ = 0.0;
  OdometryState state_;
  std::optional<OutageJoin> last_join_;
  std::uint64_t glitches_ = 0;
  std::uint64_t bridged_ = 0;
  std::uint64_t fresh_references_ = 0;
};
}  // namespace rover_turn_assist::base_protocol
