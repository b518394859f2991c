#pragma once
/// @file Private parameters of every node: typed reads that refuse a wrong type instead of
/// falling back silently, the check that refuses a private parameter the node does not know (a
/// typo would otherwise be ignored), and the rover from robot_description.
#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::nodes
{
/// Reads ~name into value when it is set (an int is accepted for a double).
/// @throw ConfigError naming the parameter if it is set with another type.
template <typename T>
void readParam(const ros::NodeHandle& pnh, const std::string& name, T& value)
{
  if (pnh.hasParam(name) && !pnh.getParam(name, value))
    throw ConfigError("parameter " + pnh.resolveName(name) + " has the wrong type");
}

/// ~name, or fallback when it is unset. @throw ConfigError if it is set with another type.
template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& name, T fallback)
{
  readParam(pnh, name, fallback);
  return fallback;
}

/// @throw ConfigError naming the first parameter under pnh's namespace whose name (relative,
/// nested levels joined by '/') is not in known, and listing the known ones.
void rejectUnknownParams(const ros::NodeHandle& pnh, const std::vector<std::string>& known);

/// The rover from the URDF in robot_description (resolved in nh).
/// @throw ConfigError if it is unset or not a usable robot description.
common::VehicleGeometry vehicleFromParamServer(const ros::NodeHandle& nh);
}  // namespace rover_turn_assist::nodes
