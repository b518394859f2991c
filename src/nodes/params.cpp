#include "rover_turn_assist/nodes/params.h"

#include <ros/param.h>

#include <algorithm>

namespace rover_turn_assist::nodes
{
void rejectUnknownParams(const ros::NodeHandle& pnh, const std::vector<std::string>& known)
{
  std::vector<std::string> names;
  if (!ros::param::getParamNames(names))
    throw ConfigError("cannot list the parameters of " + pnh.getNamespace() + " (no master?)");
  const std::string prefix = pnh.getNamespace() + "/";
  for (const auto& name : names)
  {
    if (name.rfind(prefix, 0) != 0)
      continue;
    const std::string key = name.substr(prefix.size());
    if (std::find(known.begin(), known.end(), key) != known.end())
      continue;
    std::string list;
    for (const auto& k : known)
      list += (list.empty() ? "" : ", ") + k;
    throw ConfigError("unknown parameter " + name + " (known: " + list + ")");
  }
}

common::VehicleGeometry vehicleFromParamServer(const ros::NodeHandle& nh)
{
  std::string urdf;
  if (!nh.getParam("robot_description", urdf))
    throw ConfigError("parameter robot_description (" + nh.resolveName("robot_description") +
                      ") is not set (load urdf/outdoor_merlin.urdf)");
  return common::vehicleGeometryFromUrdf(urdf);
}
}  // namespace rover_turn_assist::nodes
