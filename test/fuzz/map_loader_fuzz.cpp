// libFuzzer target for the planning map loaders. The first byte picks the format:
//   0: map_server YAML text, a NUL byte, then the encoded image;  1: Moving AI .map;  2: .scen.
// Every decoded map is also planned on, so malformed maps reach the planner too. Only DataError may
// come out of the loaders; the planner must answer every query without throwing.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"

using namespace rover_turn_assist::planning;

namespace
{
void planOn(const rover_turn_assist::common::OccupancyGrid& grid)
{
  // Keep each input fast: big images are legal but say nothing more about the planner.
  if (static_cast<long>(grid.width) * grid.height > 256 * 256)
    return;
  PlannerConfig config;
  config.robot_radius_m = 1.5 * grid.resolution_m;
  CellDecompositionPlanner planner(config);
  planner.setMap(grid);
  const double w = grid.width * grid.resolution_m, h = grid.height * grid.resolution_m;
  const Point2 a{grid.origin_x_m + 0.3 * w, grid.origin_y_m + 0.4 * h},
      b{grid.origin_x_m + 0.8 * w, grid.origin_y_m + 0.6 * h};
  const PlanResult r = planner.plan(a, b, 2);
  if ((r.error == PlanError::Ok) == r.paths.empty())
    std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // Bound OpenCV's decoders so that a header claiming a huge image cannot exhaust memory.
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4000000", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  try
  {
    switch (data[0] % 3)
    {
      case 0: {
        const auto nul = body.find('\0');
        const MapServerInfo info = parseMapServerYaml(body.substr(0, nul), "fuzz.yaml");
        const std::string image = nul == std::string::npos ? std::string() : body.substr(nul + 1);
        planOn(decodeMapServerImage(info, std::vector<std::uint8_t>(image.begin(), image.end()), "fuzz.png"));
        break;
      }
      case 1: {
        std::istringstream in(body);
        planOn(parseMovingAiMap(in, 0.1, "fuzz.map"));
        break;
      }
      default: {
        std::istringstream in(body);
        parseMovingAiScenarios(in, "fuzz.scen");
        break;
      }
    }
  }
  catch (const rover_turn_assist::DataError&)
  {}
  return 0;
}
