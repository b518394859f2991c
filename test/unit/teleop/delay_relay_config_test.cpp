// delay_relay_node's parameters, checked without a master.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/teleop/delay_relay_config.h"

using rover_turn_assist::teleop::DelayRelayConfig;
using namespace rover_turn_assist::test;
using Bad = BadValue<DelayRelayConfig>;

namespace
{
// The defaults plus the one thing they lack: a topic to relay.
DelayRelayConfig oneRule()
{
  DelayRelayConfig c;
  c.rules = {{"cmd_in", "cmd_out", 0.5}};
  return c;
}
}  // namespace

TEST(DelayRelayConfig, DefaultsWithARulePass) { EXPECT_EQ(refusal(oneRule()), ""); }

TEST(DelayRelayConfig, NothingToRelayIsRefused) { EXPECT_TRUE(refusedNaming(DelayRelayConfig{}, "~topics")); }

TEST(DelayRelayConfig, EachBadValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~connect_timeout_s", [](auto& c) { c.connect_timeout_s = -0.1; }},
      {"~delay_s", [](auto& c) { c.delay_s = std::numeric_limits<double>::quiet_NaN(); }},
      {"~max_queue", [](auto& c) { c.max_queue = 0; }},
      {"~poll_rate_hz", [](auto& c) { c.poll_rate_hz = 0.0; }},
      {"~poll_rate_hz", [](auto& c) { c.poll_rate_hz = 20000.0; }},
      // A bad rule is named by its topic and the rule's key.
      {"odom",
       [](auto& c) {
         c.rules.push_back({"odom", "odom", 0.0});
       }},
      {"delay_s", [](auto& c) { c.rules[0].delay_s = -1.0; }},
  };
  expectEachRefused(oneRule(), bad);
}
