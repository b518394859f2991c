#pragma once
/// @file The whole update used by the node, the CLI and the benchmark: bin -> classes ->
/// filter chain -> traversability.
#include <optional>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/filters.h"
#include "rover_turn_assist/elevation/shadow.h"

namespace rover_turn_assist::elevation
{
/// For a process that maps sweep after sweep (the node): keep memory that malloc gets back for
/// the next update instead of returning it to the kernel. An update allocates and frees tens of
/// megabytes of layers; returned pages come back as fresh zeroed page faults (a third of an
/// update's time in bench_elevation) and the resident size swings by some 20 % with the update
/// phase, which a soak reads as growth. Call once at start; glibc only.
void keepFreedMemory();

/// Whether Mapper::reconfigure keeps the accumulated grid from a to b: same size, resolution and mode.
bool keepsGrid(const GridConfig& a, const GridConfig& b);

/// Owns the grid and the chain. Not thread-safe.
class Mapper
{
public:
  /// A grid of config.grid's size centred near (center_x_m, center_y_m). @throw ConfigError
  Mapper(const MapperConfig& config, FilterChain chain, double center_x_m, double center_y_m);
  /// A grid with an explicit geometry (the CLI sizes it from the cloud). @throw ConfigError
  Mapper(const MapperConfig& config, FilterChain chain, const GridGeometry& geometry);

  /// Swap in a new configuration and chain. The accumulated grid is kept if its size,
  /// resolution and mode are unchanged, otherwise it restarts empty at the same centre.
  /// @throw ConfigError (the old configuration stays in force).
  void reconfigure(const MapperConfig& config, FilterChain chain);

  BinningStats integrate(const std::vector<Point3f>& points) { return grid_.integrate(points); }
  void moveTo(double x_m, double y_m) { grid_.moveTo(x_m, y_m); }
  /// The odometry now (see ElevationGrid::updateOdometry); with mark_driven_over and fusion, the
  /// footprint at its pose is marked driven over. @return false for a sample ignored as non-finite.
  bool updateOdometry(const OdometrySample& odometry);

  struct Output
  {
    ElevationMap map;
    common::OccupancyGrid traversability;
    common::OccupancyGrid knowledge;  ///< layer::KNOWLEDGE as knowledgeGrid() values (ground_knowledge)
    ShadowStats shadows;              ///< zero without the laser origin
  };
  /// Snapshot (with layer::KNOWLEDGE: MEASURED where the grid holds points, else NEVER_SEEN),
  /// filter and classify; with the robot's pose (in frame_id) the configured assumed-free areas
  /// are placed there; with the laser origin of the sweep (boundingLaserOrigin) the chain's
  /// fill_gaps leaves the shadows unknown (ElevationMap::laser) and they are classified and
  /// bounded (classifyShadows) before traversability. @throw DataError if a
  /// filter lacks a layer.
  Output compute(const std::string& frame_id, const std::optional<RobotPose>& robot = std::nullopt,
                 const std::optional<Eigen::Vector3d>& laser = std::nullopt) const;

  const ElevationGrid& grid() const { return grid_; }
  const MapperConfig& config() const { return config_; }
  const FilterChain& chain() const { return chain_; }

private:
  MapperConfig config_;
  FilterChain chain_;
  ElevationGrid grid_;
  std::optional<OdometrySample> last_marked_;  ///< pose of the last driven-over marking
};
}  // namespace rover_turn_assist::elevation
