// Filter-chain files (config/elevation_filters.yaml format) from arbitrary bytes: the loader and
// FilterChain either throw ConfigError or yield a chain that filters a small map without throwing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "fuzz_file.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/filters.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
// A 40 x 30 map with floor, a ramp, a box (vertical cells) and unseen holes, so every filter has
// finite cells, NaN cells and edges to work on.
const ElevationMap& sampleMap()
{
  static const ElevationMap map = [] {
    GridGeometry g;
    g.resolution_m = 0.05;
    g.width = 40;
    g.height = 30;
    g.origin_x_m = -1.0;
    g.origin_y_m = -0.75;
    ElevationGrid grid(GridConfig{}, g);
    std::vector<Point3f> pts;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 30; ++j)
      {
        if ((i * 7 + j * 3) % 11 == 0)
          continue;  // holes
        const float x = -0.975f + 0.05f * i, y = -0.725f + 0.05f * j;
        const float z = x > 0.3f ? 0.2f * (x - 0.3f) : 0.0f;
        for (int k = 0; k < 4; ++k)
          pts.push_back({x, y, z + 0.002f * k});
        if (i >= 5 && i < 9 && j >= 5 && j < 9)
          for (int k = 0; k < 10; ++k)
            pts.push_back({x, y, 0.03f * k});
      }
    grid.integrate(pts);
    return grid.toMap();
  }();
  return map;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FilterChain chain;
  try
  {
    chain = FilterChain(loadFilterChainFile(rta_fuzz::fuzzFile().write(data, size)));
  }
  catch (const ConfigError&)
  {
    return 0;
  }
  // Each filter costs up to a 51 x 51 window per cell: long chains say nothing new.
  if (chain.size() > 8)
    return 0;
  ElevationMap map = sampleMap();
  chain.apply(map);
  if (map.layer(layer::FILTERED).size() != map.geometry().cells())
    std::abort();
  return 0;
}
