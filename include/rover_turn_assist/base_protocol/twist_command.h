#pragma once
/// @file geometry_msgs/Twist-style velocity commands (cmd_vel) as Ackermann speed and steering.
#include <optional>

namespace rover_turn_assist::base_protocol
{
/// A drive command as cmd_drive carries it.
struct AckermannDrive
{
  double speed_mps = 0.0;     ///< signed rear-axle speed, positive forward
  double steering_rad = 0.0;  ///< virtual centre-wheel angle, positive turns left
};

/// Speeds below this count as standing still (a turn in place if a yaw rate is asked for).
constexpr double STANDSTILL_SPEED_MPS = 1e-3;

/// The Ackermann command with the Twist's speed and curvature: the bicycle model's yaw rate is
/// v tan(delta) / wheelbase, so delta = atan(wheelbase * omega / v); in reverse the same yaw rate
/// needs the opposite steering. A stop (v = omega = 0, to within STANDSTILL_SPEED_MPS and its yaw
/// rate equivalent) is {0, 0}. The limits are the caller's (the bridge clamps as for cmd_drive).
/// @param linear_x_mps forward speed (REP-103), @param angular_z_rad_s yaw rate, positive left.
/// @return nullopt for a turn in place (standing still with a yaw rate), which no Ackermann
/// steering angle drives. @throw DataError if an input is not finite or wheelbase_m <= 0.
std::optional<AckermannDrive> twistToAckermann(double linear_x_mps, double angular_z_rad_s, double wheelbase_m);
}  // namespace rover_turn_assist::base_protocol
