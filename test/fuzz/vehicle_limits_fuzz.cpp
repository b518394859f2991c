// The customiser section of a vehicle file (config/outdoor_merlin.yaml) from arbitrary bytes:
// loadVehicleLimits either throws ConfigError or returns limits that makeVehicleModel accepts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_file.h"
#include "fuzz_rover.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

using namespace rover_turn_assist;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  maneuvers::VehicleLimits limits;
  try
  {
    limits = maneuvers::loadVehicleLimits(rta_fuzz::fuzzFile().write(data, size));
  }
  catch (const ConfigError&)
  {
    return 0;
  }
  // Validated limits on the shipped URDF must give a model; makeVehicleModel throwing is a bug.
  const maneuvers::VehicleModel model = maneuvers::makeVehicleModel(rta_fuzz::roverGeometry(), limits);
  if (!std::isfinite(model.footprint_half_width_m) || !(model.min_radius_m > 0.0))
    std::abort();
  return 0;
}
