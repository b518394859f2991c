#include "rover_turn_assist/elevation/mapper.h"

#include <malloc.h>

#include <cmath>

#include "rover_turn_assist/elevation/gap_fill.h"
#include "rover_turn_assist/elevation/knowledge.h"
#include "rover_turn_assist/elevation/traversability.h"

namespace rover_turn_assist::elevation
{
namespace
{
// Unknown cells between measured ones this close (along a row, column or diagonal) count as
// "between scan lines" rather than never seen: 1 m is four times the line spacing of a 1 deg
// sweep at 2.25 m, so the operator sees where a finer spacing would fill the map.
constexpr double BETWEEN_LINES_MAX_M = 1.0;
}  // namespace

void keepFreedMemory()
{
#ifdef __GLIBC__
  // Layers (2.5 MB at 800 x 800) stay on the heap instead of mmap; the heap is never trimmed.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
}

Mapper::Mapper(const MapperConfig& config, FilterChain chain, double center_x_m, double center_y_m)
  : config_(config),
    chain_(std::move(chain)),
    grid_(config.grid, center_x_m, center_y_m)
{
  config_.traversability.validate();
  config_.shadows.validate();
}

Mapper::Mapper(const MapperConfig& config, FilterChain chain, const GridGeometry& geometry)
  : config_(config),
    chain_(std::move(chain)),
    grid_(config.grid, geometry)
{
  config_.traversability.validate();
  config_.shadows.validate();
}

bool keepsGrid(const GridConfig& a, const GridConfig& b)
{
  return a.resolution_m == b.resolution_m && a.length_x_m == b.length_x_m && a.length_y_m == b.length_y_m &&
         a.fuse_sweeps == b.fuse_sweeps;
}

void Mapper::reconfigure(const MapperConfig& config, FilterChain chain)
{
  config.grid.validate();
  config.traversability.validate();
  config.shadows.validate();
  const GridConfig& b = config.grid;
  if (!keepsGrid(config_.grid, b))
  {
    const GridGeometry g = grid_.geometry();
    grid_ =
        ElevationGrid(b, g.origin_x_m + 0.5 * g.width * g.resolution_m, g.origin_y_m + 0.5 * g.height * g.resolution_m);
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

Mapper::Output Mapper::compute(const std::string& frame_id, const std::optional<RobotPose>& robot,
                               const std::optional<Eigen::Vector3d>& laser) const
{
  Output out;
  out.map = grid_.toMap();
  out.map.frame_id = frame_id;
  out.map.laser = laser;
  chain_.apply(out.map);
  const std::vector<float>& heights =
      out.map.has(layer::FILTERED) ? out.map.layer(layer::FILTERED) : out.map.layer(layer::ELEVATION);
  // Why each cell is known (measured, filled by the chain, between scan lines, never seen); the
  // shadow classification then explains the unknown cells behind measured surfaces.
  std::vector<float> knowledge = knowledgeLayer(out.map.geometry(), out.map.layer(layer::COUNT), heights,
                                                BETWEEN_LINES_MAX_M, config_.traversability.max_step_m);
  // The grid knows what this sweep did not see: remembered and driven-over cells keep their word.
  const std::vector<float>& kept = out.map.layer(layer::KNOWLEDGE);
  for (std::size_t i = 0; i < knowledge.size(); ++i)
    if (kept[i] == static_cast<float>(Knowledge::REMEMBERED) || kept[i] == static_cast<float>(Knowledge::DRIVEN_OVER))
      knowledge[i] = kept[i];
  out.map.add(layer::KNOWLEDGE, std::move(knowledge));
  if (laser)
    out.shadows = classifyShadows(out.map, *laser, config_.shadows);
  out.traversability = robot ? computeTraversability(out.map, config_.traversability, config_.assumed_free, *robot)
                             : computeTraversability(out.map, config_.traversability);
  out.knowledge = knowledgeGrid(out.map);
  return out;
}
}  // namespace rover_turn_assist::elevation
