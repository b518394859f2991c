// The elevation_mapper section of a vehicle file (config/outdoor_merlin.yaml) from arbitrary
// bytes: loadMapperConfigFile either throws ConfigError or yields a configuration the grid and
// traversability accept and run with.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_file.h"
#include "fuzz_rover.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/traversability.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  MapperConfig config;
  try
  {
    config = loadMapperConfigFile(rta_fuzz::fuzzFile().write(data, size), rta_fuzz::roverGeometry());
  }
  catch (const ConfigError&)
  {
    return 0;
  }
  // Legal grids reach 16 M cells; a small one exercises the same code in bounded time.
  const GridConfig& g = config.grid;
  if (g.length_x_m / g.resolution_m * (g.length_y_m / g.resolution_m) > 64.0 * 64.0)
    return 0;
  ElevationGrid grid(g, 0.0, 0.0);
  std::vector<Point3f> pts;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
    {
      // Across the whole grid: a floor, a step, a slope and an overhang over part of it.
      const float x = static_cast<float>(0.025 * i * g.length_x_m), y = static_cast<float>(0.025 * j * g.length_y_m);
      pts.push_back({x, y, i > 5 ? 0.3f : 0.0f});
      pts.push_back({x, y, 0.01f * j});
      if (j > 10)
        pts.push_back({x, y, 1.5f});
    }
  grid.integrate(pts);
  ElevationMap map = grid.toMap();
  const common::OccupancyGrid occupancy = computeTraversability(map, config.traversability);
  if (occupancy.data.size() != map.geometry().cells())
    std::abort();
  return 0;
}
