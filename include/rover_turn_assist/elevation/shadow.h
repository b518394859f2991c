#pragma once
/// @file Laser shadows: why an unknown cell is unknown, and an upper bound on the hidden ground.
///
/// Every ray of a sweep leaves the laser at L and stops at the first surface it meets. Take an
/// unknown cell c between two cells the sweep hit (Knowledge::MEASURED; filled or remembered
/// heights are no evidence of a ray) along a horizontal ray from L: F before it, P after it. The ray that reached P passed over c, so the ground hidden at c lies below the line L-P:
/// h(c) <= z_L + (z_P - z_L) d_c / d_P (d: horizontal distance from L). That is the bound. The
/// run between F and P is a shadow when the horizon (the steepest line from L over the known
/// cells before the run) passes above P's height at the run's first cell by more than
/// min_occluder_m: ground at P's height there would have been hidden.
#include <Eigen/Geometry>
#include <cstddef>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/elevation_map.h"

namespace rover_turn_assist::elevation
{
/// Layer written by classifyShadows(): [m] upper bound of the hidden ground (BOUNDED cells only).
namespace layer
{
inline const std::string SHADOW_BOUND = "shadow_bound";
}

/// When a shadow is traversable by its bound (YAML section elevation_mapper; see docs/elevation.md).
struct ShadowConfig
{
  bool enabled = true;           ///< shadow_bounds
  double min_occluder_m = 0.01;  ///< shadow_min_height_m: horizon above the far ground by more than this
  /// Hidden ground may rise at most this above the lower edge of the shadow: min(max_step_m,
  /// URDF ground clearance).
  double max_rise_m = 0.05;
  /// Longest shadow along a ray the wheels bridge: VehicleGeometry::crossableGapM(max_step_m).
  double crossable_gap_m = 0.14;

  /// @throw ConfigError naming the first bad field.
  void validate() const;
};

/// The laser origin to bound shadows with: over the tilt range the origin moves with the tilt;
/// the bound grows with the laser's height, so the highest origin is the safe one.
/// @param T_map_base the rover's pose in the map frame during the sweep
Eigen::Vector3d boundingLaserOrigin(const common::VehicleGeometry& vehicle, const Eigen::Isometry3d& T_map_base);

struct ShadowStats
{
  std::size_t shadowed = 0;  ///< cells left unknown as SHADOWED
  std::size_t bounded = 0;   ///< cells marked BOUNDED
};

/// Classify the unknown cells of the height layer (layer::FILTERED, else layer::ELEVATION) as
/// seen from laser (map frame), with the highest point of each measured cell (layer::MAX if
/// present) as where the ray went: rays from the laser over the grid, one per cell at the map's
/// far corner. A cell of a shadow run gets Knowledge::SHADOWED in layer::KNOWLEDGE, or Knowledge::BOUNDED with its bound in
/// layer::SHADOW_BOUND when every ray through it finds its run bounded: a measured cell P beyond,
/// the shadow proper (from F to where the horizon meets P's height) and the rest of the run (the
/// gap to the next scan line) each no longer than crossable_gap_m, and the bound at the run's
/// first cell at most max_rise_m above the lower of F and P, and the horizon at most
/// min_occluder_m above P (higher, the ray to P passed beside the occluder, along its edge, and
/// the run's cells may lie on it). Other unknown cells keep their label.
/// @throw ConfigError for a bad config, DataError if the map lacks the height or knowledge layer.
ShadowStats classifyShadows(ElevationMap& map, const Eigen::Vector3d& laser, const ShadowConfig& config);
}  // namespace rover_turn_assist::elevation
