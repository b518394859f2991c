// The YAML loaders of config.h on malformed documents (cases found by the fuzz targets
// elevation_filter_chain_fuzz and elevation_mapper_config_fuzz): ConfigError, never a yaml-cpp
// exception.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
std::string writeTemp(const std::string& text)
{
  const std::string path = "/tmp/elevation_config_test_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(FilterChainFile, NonScalarKeysAreConfigErrors)
{
  // An entry key or a parameter name that is itself a map or a sequence.
  for (const char* text : {"- {name: b, type: median, params:, {size: 3}}\n", "- {name: b, type: median, [x]: 1}\n",
                           "- {name: b, type: median, params: {[size]: 3}}\n",
                           "elevation_filters:\n  - {name: b, type: mean, params: {{a: 1}: 3}}\n"})
  {
    const std::string path = writeTemp(text);
    EXPECT_THROW(loadFilterChainFile(path), ConfigError) << text;
    std::remove(path.c_str());
  }
}

TEST(MapperConfigFile, DocumentsWithoutTheSectionAreConfigErrors)
{
  const auto vehicle = common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  for (const char* text : {"elevation_mapper\n", "42\n", "- elevation_mapper\n", "",
                           "planner: {lethal_threshold: 50}\n", "elevation_mapper: {[resolution_m]: 0.05}\n"})
  {
    const std::string path = writeTemp(text);
    EXPECT_THROW(loadMapperConfigFile(path, vehicle), ConfigError) << text;
    std::remove(path.c_str());
  }
}
