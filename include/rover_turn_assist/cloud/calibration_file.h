#pragma once
/// @file config/calibration.yaml: the laser mount correction read by scripts/calibrated_urdf.
#include <string>

#include "rover_turn_assist/cloud/tilt_geometry.h"

namespace rover_turn_assist::cloud
{
/// Parse the file's `tilt_joint: {roll_rad, yaw_rad, z_offset_m}` section (missing keys are 0).
/// @throw ConfigError if the file cannot be read, is not YAML, lacks `tilt_joint` or has a non-finite value.
MountCorrection readMountCorrection(const std::string& path);
/// Write the correction (replacing the file). @param comment one line, written as a YAML comment.
/// @throw IoError if the file cannot be written.
void writeMountCorrection(const std::string& path, const MountCorrection& correction, const std::string& comment);
}  // namespace rover_turn_assist::cloud
