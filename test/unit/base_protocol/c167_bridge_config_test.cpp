// c167_bridge_node's parameters, checked without a master (reading them: c167_bridge_config.test).
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/base_protocol/c167_bridge_config.h"

using rover_turn_assist::base_protocol::C167BridgeConfig;
using namespace rover_turn_assist::test;
using Bad = BadValue<C167BridgeConfig>;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double INF = std::numeric_limits<double>::infinity();

// The defaults as readConfig() leaves them: max_steering_rad 0 replaced by the URDF's limit.
C167BridgeConfig defaults()
{
  C167BridgeConfig c;
  c.urdf_max_steering_rad = 0.5;
  c.max_steering_rad = 0.5;
  return c;
}
}  // namespace

TEST(C167BridgeConfig, DefaultsWithTheUrdfLimitPass) { EXPECT_EQ(refusal(defaults()), ""); }

TEST(C167BridgeConfig, SteeringIsBoundedByTheUrdf)
{
  C167BridgeConfig narrower = defaults();
  narrower.max_steering_rad = 0.2;
  EXPECT_EQ(refusal(narrower), "");
  const std::vector<Bad> bad{
      {"~max_steering_rad", [](auto& c) { c.max_steering_rad = 0.51; }},
      {"~max_steering_rad", [](auto& c) { c.max_steering_rad = 0.0; }},
  };
  expectEachRefused(defaults(), bad);
}

TEST(C167BridgeConfig, EachBadValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~port", [](auto& c) { c.port = ""; }},
      {"~baud", [](auto& c) { c.baud = 12345; }},
      {"~max_speed_mps", [](auto& c) { c.max_speed_mps = 1.5; }},
      {"~max_reverse_speed_mps", [](auto& c) { c.max_reverse_speed_mps = 0.0; }},
      {"~maneuver_speed_mps", [](auto& c) { c.maneuver_speed_mps = 0.45; }},  // above ~max_speed_mps
      {"~cmd_timeout_s", [](auto& c) { c.cmd_timeout_s = NaN; }},
      {"~heartbeat_period_s", [](auto& c) { c.heartbeat_period_s = 0.2; }},  // two in the 0.3 s watchdog
      {"~telemetry_timeout_s", [](auto& c) { c.telemetry_timeout_s = 0.05; }},
      {"~reconnect_period_s", [](auto& c) { c.reconnect_period_s = 0.0; }},
      {"~handshake_timeout_s", [](auto& c) { c.handshake_timeout_s = 11.0; }},
      {"~command_timeout_s", [](auto& c) { c.command_timeout_s = -0.1; }},
      {"~tilt_tolerance_rad", [](auto& c) { c.tilt_tolerance_rad = 0.3; }},
      {"~tilt_timeout_s", [](auto& c) { c.tilt_timeout_s = INF; }},
      {"~odom_frame", [](auto& c) { c.odom_frame = ""; }},
      {"~base_frame", [](auto& c) { c.base_frame = c.odom_frame; }},
  };
  expectEachRefused(defaults(), bad);
}
