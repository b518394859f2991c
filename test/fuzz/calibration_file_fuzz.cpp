// config/calibration.yaml from arbitrary bytes: readMountCorrection either throws ConfigError or
// returns finite values, which give a finite corrected laser mount.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_file.h"
#include "fuzz_rover.h"
#include "rover_turn_assist/cloud/calibration_file.h"
#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

using namespace rover_turn_assist;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  cloud::MountCorrection c;
  try
  {
    c = cloud::readMountCorrection(rta_fuzz::fuzzFile().write(data, size));
  }
  catch (const ConfigError&)
  {
    return 0;
  }
  if (!std::isfinite(c.roll_rad) || !std::isfinite(c.pitch_rad) || !std::isfinite(c.yaw_rad) ||
      !std::isfinite(c.z_offset_m))
    std::abort();
  const common::VehicleGeometry corrected = cloud::applyMountCorrection(rta_fuzz::roverGeometry(), c);
  if (!corrected.laserPose(0.0).matrix().allFinite())
    std::abort();
  return 0;
}
