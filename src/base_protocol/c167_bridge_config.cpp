#include "rover_turn_assist/base_protocol/c167_bridge_config.h"

#include <sstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::base_protocol
{
namespace
{
/// (lo, hi]: a zero limit, period or timeout is refused too.
void requireAboveUpTo(double value, double lo, double hi, const std::string& key, const std::string& unit)
{
  const std::string name = "parameter ~" + key;
  common::requireRange(value, lo, hi, name, unit);
  if (value <= lo)
  {
    std::ostringstream s;
    s << name << " = " << value << " must be > " << lo << " " << unit;
    throw ConfigError(s.str());
  }
}
}  // namespace

void C167BridgeConfig::validate() const
{
  if (port.empty())
    throw ConfigError("parameter ~port is empty");
  if (!common::SerialPort::isSupportedBaud(baud))
    throw ConfigError("parameter ~baud = " + std::to_string(baud) + " is not a supported rate (9600 .. 921600)");
  // 1.0 m/s is far above anything the rover may do near obstacles; a larger value is a typo.
  requireAboveUpTo(max_speed_mps, 0.0, 1.0, "max_speed_mps", "m/s");
  requireAboveUpTo(max_reverse_speed_mps, 0.0, 1.0, "max_reverse_speed_mps", "m/s");
  requireAboveUpTo(max_steering_rad, 0.0, urdf_max_steering_rad, "max_steering_rad", "rad");
  requireAboveUpTo(maneuver_speed_mps, 0.0, max_speed_mps, "maneuver_speed_mps", "m/s");
  requireAboveUpTo(cmd_timeout_s, 0.0, 10.0, "cmd_timeout_s", "s");
  // The C167 watchdog is 0.3 s: two heartbeats must fit into it.
  requireAboveUpTo(heartbeat_period_s, 0.0, 0.15, "heartbeat_period_s", "s");
  requireAboveUpTo(telemetry_timeout_s, 0.05, 10.0, "telemetry_timeout_s", "s");
  requireAboveUpTo(reconnect_period_s, 0.0, 60.0, "reconnect_period_s", "s");
  requireAboveUpTo(handshake_timeout_s, 0.0, 10.0, "handshake_timeout_s", "s");
  requireAboveUpTo(command_timeout_s, 0.0, 2.0, "command_timeout_s", "s");
  requireAboveUpTo(tilt_tolerance_rad, 0.0, 0.2, "tilt_tolerance_rad", "rad");
  requireAboveUpTo(tilt_timeout_s, 0.0, 60.0, "tilt_timeout_s", "s");
  if (odom_frame.empty() || base_frame.empty() || odom_frame == base_frame)
    throw ConfigError("parameters ~odom_frame and ~base_frame must be distinct and non-empty");
}
}  // namespace rover_turn_assist::base_protocol
