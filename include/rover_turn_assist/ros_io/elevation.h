#pragma once
/// @file Parameter-server values -> elevation configuration, and elevation maps -> messages
/// (the map itself, and its rviz views: a coloured cloud and a mesh).
#include <ros/time.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/Marker.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>
#include <vector>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/elevation/elevation_map.h"
#include "rover_turn_assist/elevation/filters.h"
#include "rover_turn_assist/elevation/param_map.h"

namespace rover_turn_assist::ros_io
{
/// XmlRpc struct of scalars -> ParamMap with that context. @throw ConfigError naming context and
/// key for a value that is not a bool, int, double or string, or if value is not a struct.
elevation::ParamMap toParamMap(const XmlRpc::XmlRpcValue& value, const std::string& context);
/// XmlRpc list of {name, type, params} -> filter specs. @throw ConfigError naming the entry
/// (not a list, an entry not a map, an unknown key, name or type missing or not a string).
std::vector<elevation::FilterSpec> toFilterSpecs(const XmlRpc::XmlRpcValue& list);

/// A parameter value -> XmlRpc (long as int: XmlRpc has no 64-bit integer).
XmlRpc::XmlRpcValue toXmlRpc(const elevation::ParamMap::Value& value);
/// The inverse of toFilterSpecs: filter specs -> the `elevation_filters` list.
XmlRpc::XmlRpcValue toXmlRpc(const std::vector<elevation::FilterSpec>& specs);

/// Core map -> message: the given layers in that order (all if layers is empty); a layer the map
/// does not have is left out.
rover_turn_assist::ElevationMap toMsg(const elevation::ElevationMap& map, const std::vector<std::string>& layers,
                                      const ros::Time& stamp);
/// Cell centres of the finite cells of a height layer, fields x y z rgb (colour = height).
sensor_msgs::PointCloud2 toCloud(const elevation::ElevationMap& map, const std::string& layer, const ros::Time& stamp);
/// TRIANGLE_LIST over every stride-th cell: two triangles per quad of four finite corners
/// (none across unknown cells), vertex colours from a height colour map.
visualization_msgs::Marker toMesh(const elevation::ElevationMap& map, const std::string& layer, int stride,
                                  const ros::Time& stamp);
}  // namespace rover_turn_assist::ros_io
