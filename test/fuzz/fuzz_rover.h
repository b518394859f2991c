#pragma once
// The shipped rover's geometry, read once per fuzzer process.
#include <string>

#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rta_fuzz
{
inline const rover_turn_assist::common::VehicleGeometry& roverGeometry()
{
  static const rover_turn_assist::common::VehicleGeometry g =
      rover_turn_assist::common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  return g;
}
}  // namespace rta_fuzz
