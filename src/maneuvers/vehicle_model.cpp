#include "rover_turn_assist/maneuvers/vehicle_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::maneuvers
{
void validate(const VehicleLimits& limits, const std::string& context)
{
  common::requirePositive(limits.maneuver_speed_mps, context + "maneuver_speed_mps");
  common::requireNonNegative(limits.cusp_penalty_m, context + "cusp_penalty_m");
  common::requireNonNegative(limits.clearance_margin_m, context + "clearance_margin_m");
  if (!(limits.clearance_margin_m < 1.0))
  {
    std::ostringstream m;
    m << context << "clearance_margin_m = " << limits.clearance_margin_m << " must be below 1 m";
    throw ConfigError(m.str());
  }
}

VehicleLimits loadVehicleLimits(const std::string& yaml_path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(yaml_path);
  }
  catch (const YAML::Exception& e)
  {
    throw ConfigError("vehicle file '" + yaml_path + "': " + e.what());
  }
  // An empty file keeps the defaults; operator[] would throw YAML::BadSubscript on a scalar.
  if (!root.IsNull() && !root.IsMap())
    throw ConfigError("vehicle file '" + yaml_path + "' is not a map of sections");
  VehicleLimits limits;
  const YAML::Node section = root["customiser"];
  if (section && !section.IsMap())
    throw ConfigError("vehicle file '" + yaml_path + "': 'customiser' is not a map");
  auto read = [&](const char* key, double& value) {
    if (!section || !section[key])
      return;
    try
    {
      value = section[key].as<double>();
    }
    catch (const YAML::Exception&)
    {
      throw ConfigError("vehicle file '" + yaml_path + "': customiser." + key + " is not a number");
    }
  };
  read("maneuver_speed_mps", limits.maneuver_speed_mps);
  read("cusp_penalty_m", limits.cusp_penalty_m);
  read("clearance_margin_m", limits.clearance_margin_m);
  validate(limits);
  return limits;
}

VehicleModel makeVehicleModel(const common::VehicleGeometry& geometry, const VehicleLimits& limits)
{
  validate(limits);
  if (!(geometry.wheelbase_m > 0.0))
    throw ConfigError("vehicle: wheelbase must be > 0");
  if (!(geometry.max_steering_rad > 0.0 && geometry.max_steering_rad < M_PI / 2))
    throw ConfigError("vehicle: steering limit must be in (0, pi/2)");
  if (!(geometry.footprint_max_x_m > geometry.footprint_min_x_m && geometry.footprint_half_width_m > 0.0))
    throw ConfigError("vehicle: empty footprint");
  VehicleModel v;
  v.wheelbase_m = geometry.wheelbase_m;
  v.max_steering_rad = geometry.max_steering_rad;
  v.min_radius_m = geometry.wheelbase_m / std::tan(geometry.max_steering_rad);
  v.footprint_min_x_m = geometry.footprint_min_x_m - limits.clearance_margin_m;
  v.footprint_max_x_m = geometry.footprint_max_x_m + limits.clearance_margin_m;
  v.footprint_half_width_m = geometry.footprint_half_width_m + limits.clearance_margin_m;
  v.limits = limits;
  return v;
}
}  // namespace rover_turn_assist::maneuvers
