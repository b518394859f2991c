#include "rover_turn_assist/teleop/delay_relay_config.h"

#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::teleop
{
void DelayRelayConfig::validate() const
{
  common::requireNonNegative(connect_timeout_s, "parameter ~connect_timeout_s");
  common::requireNonNegative(delay_s, "parameter ~delay_s");
  if (max_queue < 1)
    throw ConfigError("parameter ~max_queue must be >= 1, got " + std::to_string(max_queue));
  common::requirePositive(poll_rate_hz, "parameter ~poll_rate_hz");
  common::requireRange(poll_rate_hz, 0.0, 10000.0, "parameter ~poll_rate_hz", "Hz");
  if (rules.empty())
    throw ConfigError("nothing to relay: set ~topics or ~operator_ns with ~uplink/~downlink");
  validateRelayRules(rules);
}
}  // namespace rover_turn_assist::teleop
