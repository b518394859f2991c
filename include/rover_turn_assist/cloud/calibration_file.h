#pragma once
/// @file config/calibration.yaml: the laser mount correction read by scripts/calibrated_urdf.
#include <string>

#include "rover_turn_assist/cloud/tilt_geometry.h"

namespace rover_turn_assist::cloud
{
/// Parse `laser_mount_joint: {roll_rad, pitch_rad, yaw_rad}` and `tilt_joint: {z_offset_m}`
/// (both sections required, missing keys are 0).
/// @throw ConfigError if the file cannot be read, is not YAML, lacks a section, has an unknown key
///        or a value that is not a finite number.
MountCorrection readMountCorrection(const std::string& path);
/// Write the correction (replacing the file atomically). @param comment one line, written as a YAML comment.
/// @throw IoError if the file cannot be written.
void writeMountCorrection(const std::string& path, const MountCorrection& correction, const std::string& comment);
}  // namespace rover_turn_assist::cloud
