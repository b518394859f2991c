#include "rover_turn_assist/elevation/mapper.h"

#include <malloc.h>

#include <cmath>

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
}

Mapper::Mapper(const MapperConfig& config, FilterChain chain, const GridGeometry& geometry)
  : config_(config), chain_(std::move(chain)), grid_(config.grid, geometry)
{
  config_.traversability.validate();
}

void Mapper::reconfigure(const MapperConfig& config, FilterChain chain)
{
  config.grid.validate();
  config.traversability.validate();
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

bool Mapper::updateOdometry(const OdometrySample& odometry)
{
  if (!grid_.updateOdometry(odometry))
    return false;
  if (!config_.mark_driven_over)
    return true;
  // Odometry comes at tens of hertz; a new marking is worth it once the rover moved half a
  // cell or turned by as much at the footprint's corners.
  const double step = 0.5 * config_.grid.resolution_m;
  if (last_marked_ && std::hypot(odometry.x_m - last_marked_->x_m, odometry.y_m - last_marked_->y_m) < step &&
      std::fabs(std::remainder(odometry.yaw_rad - last_marked_->yaw_rad, 2.0 * M_PI)) * 0.5 < step)
    return true;
  grid_.markDrivenOver(config_.footprint);
  last_marked_ = odometry;
  return true;
}

Mapper::Output Mapper::compute(const std::string& frame_id, const std::optional<RobotPose>& robot) const
{
  Output out;
  out.map = grid_.toMap();
  out.map.frame_id = frame_id;
  chain_.apply(out.map);
  out.traversability = robot ? computeTraversability(out.map, config_.traversability, config_.assumed_free, *robot)
                             : computeTraversability(out.map, config_.traversability);
  return out;
}
}  // namespace rover_turn_assist::elevation
