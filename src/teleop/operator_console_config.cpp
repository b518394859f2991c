#include "rover_turn_assist/teleop/operator_console_config.h"

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::teleop
{
void OperatorConsoleConfig::validate() const
{
  common::requireNonNegative(server_wait_s, "parameter ~server_wait_s");
  if (console_frame.empty())
    throw ConfigError("parameter ~console_frame must not be empty");
  if (methods.empty())
    throw ConfigError("parameter ~methods must name at least one method");
  for (const auto& m : methods)
    if (m.empty() || m.find(' ') != std::string::npos)
      throw ConfigError("parameter ~methods: '" + m + "' is not a method name");
}
}  // namespace rover_turn_assist::teleop
