#pragma once
/// @file Loading the elevation_mapper section and filter chains from YAML (CLI and tests; the
/// node reads the same keys from the parameter server through a ParamMap).
#include <string>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/elevation_grid.h"
#include "rover_turn_assist/elevation/filters.h"
#include "rover_turn_assist/elevation/param_map.h"
#include "rover_turn_assist/elevation/shadow.h"
#include "rover_turn_assist/elevation/traversability.h"

namespace YAML
{
class Node;
}

namespace rover_turn_assist::elevation
{
/// Everything the elevation_mapper section holds.
struct MapperConfig
{
  GridConfig grid;
  TraversabilityConfig traversability;
  double overhang_margin_m = 0.03;  ///< gap_clearance = vehicle height + this
  /// Robot-frame areas whose unknown cells count as free (assume_footprint_free,
  /// assume_blind_zone_free, assumed_free_margin_m; see assumedFreeBoxes).
  std::vector<RobotBox> assumed_free;
  /// shadow_bounds, shadow_min_height_m; the rise and gap limits come from max_step_m and the URDF.
  ShadowConfig shadows;
  /// Fusion: mark the cells under the footprint (URDF chassis box) along the driven path as
  /// driven over (mark_driven_over).
  bool mark_driven_over = true;
  RobotBox footprint;
};

/// Keys of the elevation_mapper section (see docs/elevation.md).
const std::vector<std::string>& mapperConfigKeys();

/// Build the configuration from a flat ParamMap of the section's keys; the gap clearance is
/// vehicle.height_m + overhang_margin_m. @throw ConfigError naming an unknown key or bad value.
MapperConfig mapperConfigFromParams(const ParamMap& params, const common::VehicleGeometry& vehicle);

/// A YAML map of scalars -> ParamMap (context names the item). @throw ConfigError on a
/// non-scalar value.
ParamMap paramMapFromYaml(const YAML::Node& node, const std::string& context);

/// Read the elevation_mapper section of a vehicle file (config/outdoor_merlin.yaml).
/// @throw ConfigError if the file cannot be read, lacks the section or holds a bad value.
MapperConfig loadMapperConfigFile(const std::string& path, const common::VehicleGeometry& vehicle);

/// Filter specs from a YAML sequence of {name, type, params}. @throw ConfigError naming the entry.
std::vector<FilterSpec> filterSpecsFromYaml(const YAML::Node& list);

/// Filter specs from a file holding either a sequence or a map with key elevation_filters.
/// @throw ConfigError if the file cannot be read or is malformed.
std::vector<FilterSpec> loadFilterChainFile(const std::string& path);
}  // namespace rover_turn_assist::elevation
