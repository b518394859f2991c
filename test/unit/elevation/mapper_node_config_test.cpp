// elevation_mapper_node's own parameters, checked without a master (the mapper's thresholds and
// filter chain are the core's: config_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/elevation/mapper_node_config.h"

using rover_turn_assist::elevation::ElevationMapperNodeConfig;
using namespace rover_turn_assist::test;
using Bad = BadValue<ElevationMapperNodeConfig>;

TEST(ElevationMapperNodeConfig, DefaultsAndTheLargestStridePass)
{
  ElevationMapperNodeConfig c;
  EXPECT_EQ(refusal(c), "");
  c.mesh_cell_stride = 100;
  EXPECT_EQ(refusal(c), "");
}

TEST(ElevationMapperNodeConfig, EachBadValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~fixed_frame", [](auto& c) { c.fixed_frame = ""; }},
      {"~robot_frame", [](auto& c) { c.robot_frame = ""; }},
      {"~mesh_cell_stride", [](auto& c) { c.mesh_cell_stride = 0; }},
      {"~mesh_cell_stride", [](auto& c) { c.mesh_cell_stride = 101; }},
      {"~tf_cache_time_s", [](auto& c) { c.tf_cache_time_s = 0.0; }},
      {"~tf_cache_time_s", [](auto& c) { c.tf_cache_time_s = std::nan(""); }},
  };
  expectEachRefused(ElevationMapperNodeConfig{}, bad);
}
