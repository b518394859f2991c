// elevation: the PCD reader on arbitrary bytes, and the grid (binning, classes, overhang
// inference) and traversability on whatever points it returns.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/pcd_reader.h"
#include "rover_turn_assist/elevation/traversability.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<Point3f> pts;
  try
  {
    pts = parsePcd(std::string(reinterpret_cast<const char*>(data), size), "fuzz.pcd");
  }
  catch (const DataError&)
  {
    return 0;
  }
  GridConfig config;
  config.gap_clearance_m = 0.4;
  GridGeometry g;
  g.resolution_m = 0.05;
  g.width = 40;
  g.height = 30;
  g.origin_x_m = -1.0;
  g.origin_y_m = -0.75;
  ElevationGrid grid(config, g);
  grid.integrate(pts);
  grid.moveTo(0.3, -0.2);
  grid.integrate(pts);
  ElevationMap map = grid.toMap();
  computeTraversability(map, TraversabilityConfig{});
  return 0;
}
