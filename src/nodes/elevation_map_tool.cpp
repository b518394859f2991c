// elevation_map_tool: a PCD cloud (map frame) -> elevation layers, traversability and preview
// in a directory. See docs/elevation.md.
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/map_io.h"
#include "rover_turn_assist/elevation/mapper.h"
#include "rover_turn_assist/elevation/pcd_reader.h"

namespace
{
using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

const char* USAGE =
    "usage: elevation_map_tool --input cloud.pcd --output-dir DIR [--resolution M]\n"
    "         [--filter TYPE | --filter-chain chain.yaml] [--vehicle outdoor_merlin.yaml] [--urdf rover.urdf]\n"
    "  Bins the points (map frame) into a grid whose origin is their minimum x, y floored to the\n"
    "  resolution, runs the filter chain (default config/elevation_filters.yaml; --filter TYPE runs\n"
    "  one filter with default parameters) and writes grid.json, <layer>.tiff, traversability.pgm/.yaml\n"
    "  and preview.png into DIR.\n";

struct Options
{
  std::string input, output_dir, filter, chain, vehicle, urdf;
  double resolution_m = NAN;
};

int usage(const std::string& why)
{
  std::cerr << "elevation_map_tool: " << why << "\n" << USAGE;
  return 2;
}
}  // namespace

int main(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      std::cout << USAGE;
      return 0;
    }
    if (i + 1 >= argc)
      return usage("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--input")
      o.input = v;
    else if (a == "--output-dir")
      o.output_dir = v;
    else if (a == "--filter")
      o.filter = v;
    else if (a == "--filter-chain")
      o.chain = v;
    else if (a == "--vehicle")
      o.vehicle = v;
    else if (a == "--urdf")
      o.urdf = v;
    else if (a == "--resolution")
    {
      char* end = nullptr;
      o.resolution_m = std::strtod(v.c_str(), &end);
      if (*end != '\0' || !(o.resolution_m > 0.0) || !std::isfinite(o.resolution_m))
        return usage("--resolution must be a positive number of metres");
    }
    else
      return usage("unknown option " + a);
  }
  if (o.input.empty() || o.output_dir.empty())
    return usage("--input and --output-dir are required");
  if (!o.filter.empty() && !o.chain.empty())
    return usage("--filter and --filter-chain exclude each other");

  try
  {
    const common::VehicleGeometry vehicle =
        common::vehicleGeometryFromUrdfFile(o.urdf.empty() ? common::packageFile("urdf/outdoor_merlin.urdf") : o.urdf);
    MapperConfig config = loadMapperConfigFile(
        o.vehicle.empty() ? common::packageFile("config/outdoor_merlin.yaml") : o.vehicle, vehicle);
    if (std::isfinite(o.resolution_m))
      config.grid.resolution_m = o.resolution_m;
    std::vector<FilterSpec> specs;
    if (!o.filter.empty())
      specs.push_back(FilterSpec{o.filter, o.filter, ParamMap()});
    else
      specs = loadFilterChainFile(o.chain.empty() ? common::packageFile("config/elevation_filters.yaml") : o.chain);
    FilterChain chain(specs);

    const std::vector<Point3f> points = loadPcd(o.input);
    double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
    std::size_t finite = 0;
    for (const auto& p : points)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      {
        min_x = std::min<double>(min_x, p.x);
        min_y = std::min<double>(min_y, p.y);
        max_x = std::max<double>(max_x, p.x);
        max_y = std::max<double>(max_y, p.y);
        ++finite;
      }
    if (finite == 0)
      throw DataError(o.input + ": no finite points (" + std::to_string(points.size()) + " in the file)");
    if (finite < points.size())
      std::cerr << "elevation_map_tool: " << o.input << ": skipped " << points.size() - finite
                << " points with NaN or infinite coordinates\n";
    GridGeometry g;
    g.resolution_m = config.grid.resolution_m;
    g.origin_x_m = std::floor(min_x / g.resolution_m) * g.resolution_m;
    g.origin_y_m = std::floor(min_y / g.resolution_m) * g.resolution_m;
    const double wx = std::floor((max_x - g.origin_x_m) / g.resolution_m) + 1.0;
    const double wy = std::floor((max_y - g.origin_y_m) / g.resolution_m) + 1.0;
    if (wx * wy > static_cast<double>(config.grid.max_cells))
      throw DataError(o.input + ": the points span " + std::to_string(max_x - min_x) + " x " +
                      std::to_string(max_y - min_y) + " m, " + std::to_string(wx) + " x " + std::to_string(wy) +
                      " cells at " + std::to_string(g.resolution_m) + " m exceed the limit of " +
                      std::to_string(config.grid.max_cells));
    g.width = static_cast<int>(wx);
    g.height = static_cast<int>(wy);
    Mapper mapper(config, std::move(chain), g);
    const BinningStats stats = mapper.integrate(points);
    const Mapper::Output out = mapper.compute("map");
    writeMapDirectory(o.output_dir, out.map, out.traversability);
    std::cout << "elevation_map_tool: " << stats.accepted << " points -> " << g.width << " x " << g.height
              << " cells at " << g.resolution_m << " m, " << stats.cells_updated << " cells with data; wrote "
              << o.output_dir << "\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "elevation_map_tool: " << e.what() << "\n";
    return 1;
  }
}
