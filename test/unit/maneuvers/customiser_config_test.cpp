// ackermann_path_customiser_node's parameters, checked without a master. The embedded core
// configs (VehicleLimits, ManeuverPlannerConfig) name their fields as the node's parameters too.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/maneuvers/customiser_config.h"

using rover_turn_assist::maneuvers::CustomiserNodeConfig;
using namespace rover_turn_assist::test;
using Bad = BadValue<CustomiserNodeConfig>;

TEST(CustomiserNodeConfig, DefaultsPass) { EXPECT_EQ(refusal(CustomiserNodeConfig{}), ""); }

TEST(CustomiserNodeConfig, EachBadNodeValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~default_method 'spiral'", [](auto& c) { c.default_method = "spiral"; }},
      {"~alternatives", [](auto& c) { c.alternatives = -1; }},
      {"~alternatives", [](auto& c) { c.alternatives = 33; }},
      {"~tf_timeout_s", [](auto& c) { c.tf_timeout_s = 10.5; }},
      // Inside the range, but every request would time out.
      {"~holonomic_timeout_s", [](auto& c) { c.holonomic_timeout_s = 0.0; }},
      {"~holonomic_timeout_s", [](auto& c) { c.holonomic_timeout_s = 61.0; }},
      {"~marker_step_m", [](auto& c) { c.marker_step_m = 0.01; }},
      {"~marker_step_m", [](auto& c) { c.marker_step_m = std::numeric_limits<double>::quiet_NaN(); }},
      {"~base_frame", [](auto& c) { c.base_frame = ""; }},
  };
  expectEachRefused(CustomiserNodeConfig{}, bad);
}

TEST(CustomiserNodeConfig, TheEmbeddedCoreConfigsAreValidatedFirst)
{
  CustomiserNodeConfig also_bad_frame;
  also_bad_frame.base_frame = "";  // the core's refusal comes first
  const std::vector<Bad> bad{
      {"parameter ~maneuver_speed_mps = 0 ", [](auto& c) { c.limits.maneuver_speed_mps = 0.0; }},
      {"parameter ~cusp_penalty_m = -1 ", [](auto& c) { c.limits.cusp_penalty_m = -1.0; }},
      {"parameter ~clearance_margin_m = 1 ", [](auto& c) { c.limits.clearance_margin_m = 1.0; }},
      {"parameter ~lethal_threshold = 0 ", [](auto& c) { c.planner.checker.lethal_threshold = 0; }},
      {"parameter ~max_turn_pieces = 0 ", [](auto& c) { c.planner.max_turn_pieces = 0; }},
      {"parameter ~max_subdivision_depth = 9 ", [](auto& c) { c.planner.max_subdivision_depth = 9; }},
  };
  expectEachRefused(also_bad_frame, bad);
}
