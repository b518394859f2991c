#pragma once
/// @file The uncertainty c167_bridge_node publishes with its odometry and IMU (row-major
/// covariance matrices in the order of nav_msgs/Odometry and sensor_msgs/Imu), and what the
/// odometry may assume across a link outage (docs/base_protocol.md, "Odometry across link outages").
#include <array>

#include "rover_turn_assist/base_protocol/odometry.h"

namespace rover_turn_assist::base_protocol
{
/// Variance of a quantity the rover does not observe: large, so fusion ignores it.
constexpr double UNOBSERVED_VARIANCE = 1e6;

/// Pose covariance (x, y, z, roll, pitch, yaw): poseStdDev() for x, y and yaw; z, roll, pitch
/// unobserved.
std::array<double, 36> poseCovariance(const OdometryState& state);
/// Twist covariance (vx, vy, vz, wx, wy, wz): encoder speed and gyro rate 1e-4, vy 1e-4 (Ackermann:
/// no sideways motion), the rest unobserved.
std::array<double, 36> twistCovariance();
/// IMU orientation covariance (roll, pitch, yaw): inclinometer 1e-4, yaw from the odometry.
std::array<double, 9> imuOrientationCovariance(const OdometryState& state);
/// IMU angular velocity covariance: gyro z 1e-4, x and y unobserved.
std::array<double, 9> imuAngularVelocityCovariance();

/// What the bridge commands at most, and the C167's watchdog.
struct OutageModelInput
{
  double max_speed_mps = 0.4;
  double max_reverse_speed_mps = 0.25;
  double max_steering_rad = 0.45;  ///< virtual centre wheel
  double wheelbase_m = 0.4;
  double telemetry_timeout_s = 0.5;  ///< the bridge ends a session after this long without telemetry
  double watchdog_s = 0.3;           ///< from HELLO_ACK
};

/// The rover is never driven faster than the bridge commands, and without the bridge's frames the
/// C167 stops it (braking at 1 m/s^2). The longest it can keep going unheard: the telemetry
/// timeout (one-way loss: heartbeats still arrive) plus the watchdog.
OutageLimits outageLimits(const OutageModelInput& in);
}  // namespace rover_turn_assist::base_protocol
