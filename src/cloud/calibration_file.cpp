#include "rover_turn_assist/cloud/calibration_file.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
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
  // operator[] throws YAML::BadSubscript on a scalar document.
  const YAML::Node joint = root.IsMap() ? root["tilt_joint"] : YAML::Node();
  if (!joint || !joint.IsMap())
    throw ConfigError("calibration file '" + path + "': no 'tilt_joint' map");
  MountCorrection c;
  auto get = [&](const char* key, double& value) {
    if (!joint[key])
      return;
    try
    {
      value = joint[key].as<double>();
    }
    catch (const YAML::Exception&)
    {
      throw ConfigError("calibration file '" + path + "': tilt_joint/" + key + " is not a number");
    }
    if (!std::isfinite(value))
      throw ConfigError("calibration file '" + path + "': tilt_joint/" + key + " is not finite");
  };
  get("roll_rad", c.roll_rad);
  get("yaw_rad", c.yaw_rad);
  get("z_offset_m", c.z_offset_m);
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
    out << "# Laser mount correction, applied to tilt_joint's origin by scripts/calibrated_urdf:\n"
        << "# rotation Rz(yaw_rad) * Rx(roll_rad) before the URDF's origin rotation, z_offset_m added to its z.\n"
        << "# " << comment << "\n"
        << "tilt_joint:\n"
        << "  roll_rad: " << c.roll_rad << "\n"
        << "  yaw_rad: " << c.yaw_rad << "\n"
        << "  z_offset_m: " << c.z_offset_m << "\n";
    if (!out.flush())
      throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError("cannot replace '" + path + "': " + std::strerror(errno));
}
}  // namespace rover_turn_assist::cloud
