#pragma once
/// @file Which topics delay_relay_node relays, validated without ROS.
#include <cstddef>
#include <string>
#include <vector>

namespace rover_turn_assist::teleop
{
/// One relayed topic: every message on input is republished on output after delay_s.
struct RelayRule
{
  std::string input;
  std::string output;
  double delay_s = 0.0;  ///< one-way delay [s], >= 0
};

/// Check a rule set before anything subscribes.
/// @throw ConfigError naming the rule (by index and topic) if a topic name is empty, input equals
///        output (the relay would feed itself), an output appears twice (two sources would interleave
///        on one topic), an output is also an input (a chain inside one relay doubles the delay
///        silently), or a delay is negative or not finite.
void validateRelayRules(const std::vector<RelayRule>& rules);

/// Build the common two-way rule set: each uplink topic name is relayed from operator_ns/NAME to
/// NAME, each downlink topic from NAME to operator_ns/NAME, all with delay_s.
/// Names are joined with a single '/'; a leading '/' on NAME is kept (absolute names).
/// @throw ConfigError if operator_ns is empty or "/" (input and output would coincide).
std::vector<RelayRule> twoWayRules(const std::string& operator_ns, const std::vector<std::string>& uplink,
                                   const std::vector<std::string>& downlink, double delay_s);
}  // namespace rover_turn_assist::teleop
