#include "rover_turn_assist/ros_io/elevation.h"

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::ros_io
{
elevation::ParamMap toParamMap(const XmlRpc::XmlRpcValue& value_in, const std::string& context)
{
  XmlRpc::XmlRpcValue value = value_in;  // XmlRpc's accessors are not const
  elevation::ParamMap p(context);
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw ConfigError(context + ": expected a map of parameters");
  for (auto it = value.begin(); it != value.end(); ++it)
  {
    XmlRpc::XmlRpcValue& v = it->second;
    switch (v.getType())
    {
      case XmlRpc::XmlRpcValue::TypeBoolean:
        p.set(it->first, static_cast<bool>(v));
        break;
      case XmlRpc::XmlRpcValue::TypeInt:
        p.set(it->first, static_cast<long>(static_cast<int>(v)));
        break;
      case XmlRpc::XmlRpcValue::TypeDouble:
        p.set(it->first, static_cast<double>(v));
        break;
      case XmlRpc::XmlRpcValue::TypeString:
        p.set(it->first, static_cast<std::string>(v));
        break;
      default:
        throw ConfigError(context + ": parameter '" + it->first + "' must be a scalar");
    }
  }
  return p;
}

std::vector<elevation::FilterSpec> toFilterSpecs(const XmlRpc::XmlRpcValue& list_in)
{
  XmlRpc::XmlRpcValue list = list_in;
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw ConfigError("elevation_filters must be a list of {name, type, params}");
  std::vector<elevation::FilterSpec> specs;
  for (int i = 0; i < list.size(); ++i)
  {
    XmlRpc::XmlRpcValue& e = list[i];
    const std::string where = "elevation_filters[" + std::to_string(i) + "]";
    if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw ConfigError(where + " must be a map");
    for (auto it = e.begin(); it != e.end(); ++it)
      if (it->first != "name" && it->first != "type" && it->first != "params")
        throw ConfigError(where + ": unknown key '" + it->first + "'");
    if (!e.hasMember("name") || e["name"].getType() != XmlRpc::XmlRpcValue::TypeString || !e.hasMember("type") ||
        e["type"].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw ConfigError(where + " needs string name and type");
    elevation::FilterSpec s;
    s.name = static_cast<std::string>(e["name"]);
    s.type = static_cast<std::string>(e["type"]);
    if (e.hasMember("params"))
      s.params = toParamMap(e["params"], "filter '" + s.name + "'");
    specs.push_back(std::move(s));
  }
  return specs;
}

rover_turn_assist::ElevationMap toMsg(const elevation::ElevationMap& map, const std::vector<std::string>& layers,
                                      const ros::Time& stamp)
{
  rover_turn_assist::ElevationMap msg;
  const auto& g = map.geometry();
  msg.header.stamp = stamp;
  msg.header.frame_id = map.frame_id;
  msg.resolution_m = g.resolution_m;
  msg.width = static_cast<std::uint32_t>(g.width);
  msg.height = static_cast<std::uint32_t>(g.height);
  msg.origin.position.x = g.origin_x_m;
  msg.origin.position.y = g.origin_y_m;
  msg.origin.orientation.w = 1.0;
  for (const auto& name : layers.empty() ? map.names() : layers)
  {
    if (!map.has(name))
      continue;  // e.g. filtered before the first chain run
    rover_turn_assist::ElevationLayer l;
    l.name = name;
    l.data = map.layer(name);
    msg.layers.push_back(std::move(l));
  }
  return msg;
}
}  // namespace rover_turn_assist::ros_io
