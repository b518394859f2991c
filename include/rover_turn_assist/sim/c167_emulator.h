#pragma once
/// @file Emulator of the rover's C167 microcontroller speaking docs/c167_protocol.md.
/// Pure state machine: no I/O, no threads, time supplied by the caller. The rover moves with
/// Ackermann kinematics of base_link (rear-axle midpoint), integrated in steps of at most 2 ms.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/terrain.h"

namespace rover_turn_assist::sim
{
struct C167Options
{
  double watchdog_s = 0.3;  ///< stop when no valid frame arrives for this long
  double telemetry_rate_hz = 50.0;
  double max_speed_mps = 0.5;
  double max_accel_mps2 = 1.0;
  double steering_rate_rad_s = 1.5;  ///< steering actuator slew rate
  double servo_rate_rad_s = 1.0;     ///< tilt servo slew rate (sim/tilt_servo.h)
  double servo_accel_rad_s2 = 10.0;  ///< tilt servo acceleration limit
  double servo_settle_s = 0.05;      ///< residual oscillation time after reaching the target
  double encoder_ticks_per_m = 2000.0;
  double gyro_noise_rad_s = 0.0;
  std::uint32_t seed = 1;
  std::uint8_t queue_capacity = 8;      ///< segments that may wait behind the active one
  double battery_full_v = 12.6;         ///< battery voltage at t = 0, rover standing [V]
  double battery_drain_v_per_s = 1e-4;  ///< linear discharge [V/s]
  double battery_sag_v = 0.4;           ///< extra drop at max speed (internal resistance) [V]
  double low_battery_v = 11.0;          ///< LOW_BATTERY fault below this [V]
};

/// Ground truth, for tests only (the nodes never see it).
struct RoverTruth
{
  double t_s = 0.0;
  Pose2 pose;
  GroundContact contact;
  double speed_mps = 0.0;
  double steering_rad = 0.0;
  double tilt_rad = 0.0;         ///< actual servo angle
  std::uint32_t collisions = 0;  ///< number of collision events so far
  bool stopped_by_collision = false;
  bool stopped_by_watchdog = false;
};

class C167Emulator
{
public:
  /// @param terrain not owned; must outlive the emulator.
  C167Emulator(const common::VehicleGeometry& geometry, const Terrain* terrain, const C167Options& options,
               const Pose2& initial_pose, double now_s);
  ~C167Emulator();
  C167Emulator(const C167Emulator&) = delete;
  C167Emulator& operator=(const C167Emulator&) = delete;

  /// Bytes from the host at host time now_s. @return reply frames (ACK/NACK, handshake).
  std::string receive(std::string_view bytes, double now_s);
  /// Integrate the rover's motion, servo and watchdog up to now_s. @return telemetry frames due.
  std::string advance(double now_s);
  /// The serial link went away (unplug): the watchdog keeps running, parser state is reset.
  void linkReset();
  /// Power off and on at now_s: the rover stops at once; session, segment queue, latched faults,
  /// segment ids, the clock and the encoder counters restart from 0 (the link is reset too).
  void powerCycle(double now_s);
  RoverTruth truth() const;
  /// Servo angle at host time t_s (t_s within the last advance step; for the laser ray caster).
  double tiltAt(double t_s) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
}  // namespace rover_turn_assist::sim
