#pragma once
/// @file The Ackermann vehicle as the maneuver planner sees it: kinematics from the URDF
/// (common::VehicleGeometry), limits and planner weights from config/outdoor_merlin.yaml.
#include <string>

#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::maneuvers
{
/// Values the URDF cannot hold (section `customiser:` of config/outdoor_merlin.yaml).
struct VehicleLimits
{
  double maneuver_speed_mps = 0.15;  ///< speed used for the duration estimate, > 0 [m/s]
  double cusp_penalty_m = 1.0;       ///< cost of one direction change in `auto`, >= 0 [m]
  double clearance_margin_m = 0.0;   ///< footprint grown by this on every side, >= 0 [m]
};

/// @param[in] context  what the fields are called where they were set: "customiser." (the
///                     vehicle file's section) or "parameter ~" (the node's)
/// @throw ConfigError naming the bad field (context + name) and its value.
void validate(const VehicleLimits& limits, const std::string& context = "customiser.");

/// Read the `customiser:` section of a vehicle YAML file; missing keys keep their defaults.
/// @throw ConfigError if the file cannot be read, is not YAML, or holds a bad value.
VehicleLimits loadVehicleLimits(const std::string& yaml_path);

/// Kinematic and geometric model (build it with makeVehicleModel()) in base_link (rear-axle midpoint, x forward, y left) [m, rad].
struct VehicleModel
{
  double wheelbase_m = 0.0;
  double max_steering_rad = 0.0;
  double min_radius_m = 0.0;       ///< rho = wheelbase / tan(max_steering)
  double footprint_min_x_m = 0.0;  ///< rectangle used for collision checks (margin included)
  double footprint_max_x_m = 0.0;
  double footprint_half_width_m = 0.0;
  VehicleLimits limits;

  double maxCurvature1pm() const { return 1.0 / min_radius_m; }
};

/// Build the model from the URDF geometry and the limits (the margin grows the footprint).
/// @throw ConfigError if the geometry is degenerate (wheelbase or steering limit <= 0, empty footprint).
VehicleModel makeVehicleModel(const common::VehicleGeometry& geometry, const VehicleLimits& limits);
}  // namespace rover_turn_assist::maneuvers
