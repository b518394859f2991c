#include "rover_turn_assist/elevation/mapper.h"

#include <malloc.h>

#include "rover_turn_assist/elevation/traversability.h"

namespace rover_turn_assist::elevation
{
void keepFreedMemory()
{
#ifdef __GLIBC__
  // Layers (2.5 MB at 800 x 800) stay on the heap instead of mmap; the heap is never trimmed.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
}

Mapper::Mapper(const MapperConfig& config, FilterChain chain, double center_x_m, double center_y_m)
  : config_(config), chain_(std::move(chain)), grid_(config.grid, center_x_m, center_y_m)
{
  config_.traversability.validate();
  config_.shadows.validate();
}

Mapper::Mapper(const MapperConfig& config, FilterChain chain, const GridGeometry& geometry)
  : config_(config), chain_(std::move(chain)), grid_(config.grid, geometry)
{
  config_.traversability.validate();
  config_.shadows.validate();
}

void Mapper::reconfigure(const MapperConfig& config, FilterChain chain)
{
  config.grid.validate();
  config.traversability.validate();
  config.shadows.validate();
  const GridConfig& a = config_.grid;
  const GridConfig& b = config.grid;
  const bool same_grid = a.resolution_m == b.resolution_m && a.length_x_m == b.length_x_m &&
                         a.length_y_m == b.length_y_m && a.fuse_sweeps == b.fuse_sweeps;
  if (!same_grid)
  {
    const GridGeometry g = grid_.geometry();
    grid_ = ElevationGrid(b, g.origin_x_m + 0.5 * g.width * g.resolution_m, g.origin_y_m + 0.5 * g.height * g.resolution_m);
  }
  else
    grid_.updateThresholds(b);
  config_ = config;
  chain_ = std::move(chain);
}

Mapper::Output Mapper::compute(const std::string& frame_id, const std::optional<RobotPose>& robot,
                               const std::optional<Eigen::Vector3d>& laser) const
{
  Output out;
  out.map = grid_.toMap();
  out.map.frame_id = frame_id;
  {
    // Why each cell is known: here only whether the sweep hit it (the filters and the shadow
    // classification refine the unknown ones).
    const std::vector<float>& count = out.map.layer(layer::COUNT);
    std::vector<float>& knowledge = out.map.add(layer::KNOWLEDGE);
    for (std::size_t i = 0; i < count.size(); ++i)
      knowledge[i] = static_cast<float>(count[i] > 0.0f ? Knowledge::MEASURED : Knowledge::NEVER_SEEN);
  }
  chain_.apply(out.map);
  if (laser)
    out.shadows = classifyShadows(out.map, *laser, config_.shadows);
  out.traversability = robot ? computeTraversability(out.map, config_.traversability, config_.assumed_free, *robot)
                             : computeTraversability(out.map, config_.traversability);
  return out;
}
}  // namespace rover_turn_assist::elevation
