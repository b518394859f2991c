// operator_console_node's parameters, checked without a master.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/teleop/operator_console_config.h"

using rover_turn_assist::teleop::OperatorConsoleConfig;
using namespace rover_turn_assist::test;
using Bad = BadValue<OperatorConsoleConfig>;

TEST(OperatorConsoleConfig, DefaultsPass) { EXPECT_EQ(refusal(OperatorConsoleConfig{}), ""); }

TEST(OperatorConsoleConfig, EachBadValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~server_wait_s", [](auto& c) { c.server_wait_s = -1.0; }},
      {"~server_wait_s", [](auto& c) { c.server_wait_s = std::numeric_limits<double>::infinity(); }},
      {"~console_frame", [](auto& c) { c.console_frame = ""; }},
      {"~methods", [](auto& c) { c.methods.clear(); }},
      {"~methods",
       [](auto& c) {
         c.methods = {"auto", ""};
       }},
      {"~methods: 'seven atomic'", [](auto& c) { c.methods = {"seven atomic"}; }},
  };
  expectEachRefused(OperatorConsoleConfig{}, bad);
}

TEST(OperatorConsoleConfig, NoWaitAndOneMethodPass)
{
  OperatorConsoleConfig c;
  c.server_wait_s = 0.0;
  c.methods = {"turn"};
  EXPECT_EQ(refusal(c), "");
}
