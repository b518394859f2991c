#include "rover_turn_assist/base_protocol/twist_command.h"

#include <cmath>
#include <string>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
std::optional<AckermannDrive> twistToAckermann(double linear_x_mps, double angular_z_rad_s, double wheelbase_m)
{
  if (!std::isfinite(linear_x_mps) || !std::isfinite(angular_z_rad_s))
    throw DataError("cmd_vel: linear.x " + std::to_string(linear_x_mps) + " / angular.z " +
                    std::to_string(angular_z_rad_s) + " is not finite");
  if (!(wheelbase_m > 0.0))
    throw DataError("twistToAckermann: wheelbase must be > 0");
  // A yaw rate that, at the standstill speed, would need more than a right angle of steering.
  const double standstill_yaw_rate = STANDSTILL_SPEED_MPS / wheelbase_m;
  if (std::abs(linear_x_mps) < STANDSTILL_SPEED_MPS)
  {
    if (std::abs(angular_z_rad_s) < standstill_yaw_rate)
      return AckermannDrive{};
    return std::nullopt;
  }
  return AckermannDrive{linear_x_mps, std::atan(wheelbase_m * angular_z_rad_s / linear_x_mps)};
}
}  // namespace rover_turn_assist::base_protocol
