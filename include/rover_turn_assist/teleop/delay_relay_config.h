#pragma once
/// @file delay_relay_node's parameters, checked without ROS (docs/teleop.md); the node
/// reads them in readConfig().
#include <vector>

#include "rover_turn_assist/teleop/relay_rules.h"

namespace rover_turn_assist::teleop
{
/// The node's private parameters (docs/teleop.md), read by readConfig() in the node.
struct DelayRelayConfig
{
  double delay_s = 0.0;            ///< [s] of every rule that names none
  int max_queue = 1000;            ///< messages held per topic
  double poll_rate_hz = 100.0;     ///< (0, 10000]
  double connect_timeout_s = 2.0;  ///< [s]
  std::vector<RelayRule> rules;    ///< ~topics, then ~operator_ns with ~uplink/~downlink

  /// @throw ConfigError naming the first bad parameter.
  void validate() const;
};
}  // namespace rover_turn_assist::teleop
