#pragma once
/// @file operator_console_node's parameters, checked without ROS (docs/teleop.md); the
/// node reads them in readConfig().
#include <string>
#include <vector>

namespace rover_turn_assist::teleop
{
/// The node's private parameters (docs/teleop.md), read by readConfig() in the node.
struct OperatorConsoleConfig
{
  std::string console_frame = "base_link";
  double server_wait_s = 5.0;  ///< [s] for the action servers at start-up
  bool auto_execute = false;   ///< execute a preview without the operator's confirmation
  std::vector<std::string> methods{"auto",    "seven_atomic", "six_atomic", "smooth",
                                   "lattice", "turn",         "shift",      "reeds_shepp"};

  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::teleop
