#include "rover_turn_assist/cloud/calibration_file.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
namespace
{
// Reads the keys of one section; an unknown key is an error, so that a misspelt (or old-format)
// file is never taken as zero correction.
void readSection(const YAML::Node& root, const std::string& path, const std::string& section,
                 const std::map<std::string, double*>& keys)
{
  const YAML::Node node = root[section];
  if (!node || !node.IsMap())
    throw ConfigError("calibration file '" + path + "': no '" + section + "' map");
  for (const auto& entry : node)
  {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("(not a scalar)");
    const auto it = keys.find(key);
    if (!entry.first.IsScalar() || it == keys.end())
      throw ConfigError("calibration file '" + path + "': unknown key " + section + "/" + key);
    try
    {
      *it->second = entry.second.as<double>();
    }
    catch (const YAML::Exception&)
    {
      throw ConfigError("calibration file '" + path + "': " + section + "/" + key + " is not a number");
    }
    if (!std::isfinite(*it->second))
      throw ConfigError("calibration file '" + path + "': " + section + "/" + key + " is not finite");
  }
}
}  // namespace

MountCorrection readMountCorrection(const std::string& path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw ConfigError("calibration file '" + path + "': " + e.what());
  }
  if (!root.IsMap())
    throw ConfigError("calibration file '" + path + "': not a YAML map");
  MountCorrection c;
  readSection(root, path, "laser_mount_joint",
              {{"roll_rad", &c.roll_rad}, {"pitch_rad", &c.pitch_rad}, {"yaw_rad", &c.yaw_rad}});
  readSection(root, path, "tilt_joint", {{"z_offset_m", &c.z_offset_m}});
  return c;
}

void writeMountCorrection(const std::string& path, const MountCorrection& c, const std::string& comment)
{
  // Write a sibling file and rename it, so a crash never leaves a half-written calibration.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out)
      throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
    out << std::setprecision(12);
    out << "# Laser mount correction (docs/cloud.md), applied by scripts/calibrated_urdf: the rotation\n"
        << "# Rz(yaw_rad) * Ry(pitch_rad) * Rx(roll_rad) after laser_mount_joint's origin rotation, and\n"
        << "# z_offset_m added to tilt_joint's origin z.\n"
        << "# " << comment << "\n"
        << "laser_mount_joint:\n"
        << "  roll_rad: " << c.roll_rad << "\n"
        << "  pitch_rad: " << c.pitch_rad << "\n"
        << "  yaw_rad: " << c.yaw_rad << "\n"
        << "tilt_joint:\n"
        << "  z_offset_m: " << c.z_offset_m << "\n";
    if (!out.flush())
      throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError("cannot replace '" + path + "': " + std::strerror(errno));
}
}  // namespace rover_turn_assist::cloud
