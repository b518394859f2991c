#pragma once
/// @file The emulated C167's tilt servo (docs/sim.md "Tilt servo"): a position servo that moves
/// from where it is, at its current velocity, to each new set-point along the time-optimal
/// profile within a slew rate and an acceleration limit, then settles with a small residual
/// oscillation. Pure model: time supplied by the caller, no I/O.
#include <array>

namespace rover_turn_assist::sim
{
struct TiltServoLimits
{
  double rate_rad_s = 1.0;     ///< slew rate (maximum angular speed)
  double accel_rad_s2 = 10.0;  ///< maximum angular acceleration, in both directions
  double settle_s = 0.05;      ///< residual oscillation time after reaching a set-point
};

class TiltServo
{
public:
  /// At rest at angle_rad from now_s on. @throws ConfigError for a limit that is not positive
  /// (settle_s: negative) or not finite.
  TiltServo(const TiltServoLimits& limits, double angle_rad, double now_s);

  /// A new set-point at now_s (not before the previous command): the move starts from the angle
  /// and velocity the servo has at now_s.
  void command(double target_rad, double now_s);
  /// Angle [rad] and angular velocity [rad/s] at t_s; t_s may lie before the last command, back to
  /// the one before it (the laser asks for the steps of a scan that began before the command).
  double angleAt(double t_s) const;
  double velocityAt(double t_s) const;
  /// Still slewing or settling at t_s.
  bool moving(double t_s) const;
  const TiltServoLimits& limits() const { return limits_; }

private:
  struct Phase
  {
    double duration_s = 0.0, accel_rad_s2 = 0.0;
  };
  struct Move
  {
    double t0_s = -1e300, p0_rad = 0.0, v0_rad_s = 0.0, target_rad = 0.0;
    std::array<Phase, 4> phases{};  // constant accelerations: stop, speed up, cruise, brake
    int n_phases = 0;
    double arrival_s = -1e300;  // t0 + the phases: at the target at rest
    double overshoot_rad = 0.0;
  };
  struct State
  {
    double p_rad, v_rad_s;
  };
  Move plan(double p, double v, double target, double now_s) const;
  State stateOf(const Move& m, double t_s) const;
  const Move& moveAt(double t_s) const { return t_s >= move_.t0_s ? move_ : previous_; }

  TiltServoLimits limits_;
  Move previous_, move_;
};
}  // namespace rover_turn_assist::sim
