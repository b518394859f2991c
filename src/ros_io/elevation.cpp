#include "rover_turn_assist/ros_io/elevation.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::ros_io
{
namespace
{
/// Jet-like colour for t in [0, 1].
std_msgs::ColorRGBA heightColour(float t)
{
  t = std::clamp(t, 0.0f, 1.0f);
  std_msgs::ColorRGBA c;
  c.r = std::clamp(1.5f - std::fabs(4.0f * t - 3.0f), 0.0f, 1.0f);
  c.g = std::clamp(1.5f - std::fabs(4.0f * t - 2.0f), 0.0f, 1.0f);
  c.b = std::clamp(1.5f - std::fabs(4.0f * t - 1.0f), 0.0f, 1.0f);
  c.a = 1.0f;
  return c;
}

void finiteRange(const std::vector<float>& v, float& lo, float& hi)
{
  lo = INFINITY;
  hi = -INFINITY;
  for (float x : v)
    if (std::isfinite(x))
    {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (!(hi > lo))
    hi = lo + 1.0f;
}
}  // namespace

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
      case XmlRpc::XmlRpcValue::TypeBoolean: p.set(it->first, static_cast<bool>(v)); break;
      case XmlRpc::XmlRpcValue::TypeInt: p.set(it->first, static_cast<long>(static_cast<int>(v))); break;
      case XmlRpc::XmlRpcValue::TypeDouble: p.set(it->first, static_cast<double>(v)); break;
      case XmlRpc::XmlRpcValue::TypeString: p.set(it->first, static_cast<std::string>(v)); break;
      default: throw ConfigError(context + ": parameter '" + it->first + "' must be a scalar");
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

XmlRpc::XmlRpcValue toXmlRpc(const elevation::ParamMap::Value& value)
{
  return std::visit(
      [](const auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, long>)
          return XmlRpc::XmlRpcValue(static_cast<int>(v));
        else
          return XmlRpc::XmlRpcValue(v);
      },
      value);
}

XmlRpc::XmlRpcValue toXmlRpc(const std::vector<elevation::FilterSpec>& specs)
{
  XmlRpc::XmlRpcValue list;
  list.setSize(static_cast<int>(specs.size()));
  for (std::size_t i = 0; i < specs.size(); ++i)
  {
    XmlRpc::XmlRpcValue& e = list[static_cast<int>(i)];
    e["name"] = specs[i].name;
    e["type"] = specs[i].type;
    for (const auto& [key, value] : specs[i].params.values())
      e["params"][key] = toXmlRpc(value);
  }
  return list;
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

sensor_msgs::PointCloud2 toCloud(const elevation::ElevationMap& map, const std::string& layer, const ros::Time& stamp)
{
  const auto& g = map.geometry();
  const auto& h = map.layer(layer);
  float lo, hi;
  finiteRange(h, lo, hi);
  std::size_t n = 0;
  for (float v : h)
    n += std::isfinite(v);
  sensor_msgs::PointCloud2 cloud;
  cloud.header.stamp = stamp;
  cloud.header.frame_id = map.frame_id;
  sensor_msgs::PointCloud2Modifier mod(cloud);
  mod.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z",
                           1, sensor_msgs::PointField::FLOAT32, "rgb", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(n);
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
  sensor_msgs::PointCloud2Iterator<std::uint8_t> rgb(cloud, "rgb");
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const float v = h[static_cast<std::size_t>(cy) * g.width + cx];
      if (!std::isfinite(v))
        continue;
      *x = static_cast<float>(g.cellCenterX(cx));
      *y = static_cast<float>(g.cellCenterY(cy));
      *z = v;
      const auto c = heightColour((v - lo) / (hi - lo));
      rgb[0] = static_cast<std::uint8_t>(255 * c.b);  // PCL's packed rgb: b, g, r in memory
      rgb[1] = static_cast<std::uint8_t>(255 * c.g);
      rgb[2] = static_cast<std::uint8_t>(255 * c.r);
      rgb[3] = 0;
      ++x;
      ++y;
      ++z;
      ++rgb;
    }
  cloud.is_dense = true;
  return cloud;
}

visualization_msgs::Marker toMesh(const elevation::ElevationMap& map, const std::string& layer, int stride,
                                  const ros::Time& stamp)
{
  const auto& g = map.geometry();
  const auto& h = map.layer(layer);
  float lo, hi;
  finiteRange(h, lo, hi);
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = map.frame_id;
  m.ns = "elevation_mesh";
  m.id = 0;
  m.type = visualization_msgs::Marker::TRIANGLE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0;
  auto vertex = [&](int cx, int cy) {
    geometry_msgs::Point p;
    p.x = g.cellCenterX(cx);
    p.y = g.cellCenterY(cy);
    p.z = h[static_cast<std::size_t>(cy) * g.width + cx];
    m.points.push_back(p);
    m.colors.push_back(heightColour((static_cast<float>(p.z) - lo) / (hi - lo)));
  };
  for (int cy = 0; cy + stride < g.height; cy += stride)
    for (int cx = 0; cx + stride < g.width; cx += stride)
    {
      auto ok = [&](int x, int y) { return std::isfinite(h[static_cast<std::size_t>(y) * g.width + x]); };
      if (!ok(cx, cy) || !ok(cx + stride, cy) || !ok(cx, cy + stride) || !ok(cx + stride, cy + stride))
        continue;
      vertex(cx, cy);
      vertex(cx + stride, cy);
      vertex(cx + stride, cy + stride);
      vertex(cx, cy);
      vertex(cx + stride, cy + stride);
      vertex(cx, cy + stride);
    }
  return m;
}
}  // namespace rover_turn_assist::ros_io
