// cell_decomposition_planner_node's parameters, checked without a master.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/planning/planner_node_config.h"

using rover_turn_assist::planning::PlannerNodeConfig;
using namespace rover_turn_assist::test;
using Bad = BadValue<PlannerNodeConfig>;

TEST(PlannerNodeConfig, DefaultsPass) { EXPECT_EQ(refusal(PlannerNodeConfig{}), ""); }

TEST(PlannerNodeConfig, EachBadValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~base_frame", [](auto& c) { c.base_frame = ""; }},
      {"~radius_margin_m", [](auto& c) { c.radius_margin_m = -0.01; }},
      {"~radius_margin_m", [](auto& c) { c.radius_margin_m = std::numeric_limits<double>::quiet_NaN(); }},
      {"~lethal_threshold", [](auto& c) { c.lethal_threshold = 0; }},
      {"~lethal_threshold", [](auto& c) { c.lethal_threshold = 101; }},
      {"~transform_timeout_s", [](auto& c) { c.transform_timeout_s = 10.5; }},
  };
  expectEachRefused(PlannerNodeConfig{}, bad);
}

TEST(PlannerNodeConfig, TheRangesIncludeTheirEnds)
{
  PlannerNodeConfig c;
  c.radius_margin_m = 0.0;
  c.lethal_threshold = 100;
  c.transform_timeout_s = 0.0;
  EXPECT_EQ(refusal(c), "");
  c.lethal_threshold = 1;
  c.radius_margin_m = 10.0;
  EXPECT_EQ(refusal(c), "");
}
