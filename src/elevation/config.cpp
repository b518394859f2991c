#include "rover_turn_assist/elevation/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
const std::vector<std::string>& mapperConfigKeys()
{
  static const std::vector<std::string> keys{"resolution_m",
                                             "length_x_m",
                                             "length_y_m",
                                             "fuse_sweeps",
                                             "mahalanobis_threshold",
                                             "point_noise_m",
                                             "min_variance_m2",
                                             "max_variance_m2",
                                             "multi_height_noise_m2",
                                             "vertical_spread_m",
                                             "vertical_std_m",
                                             "interval_join_m",
                                             "overhang_margin_m",
                                             "max_step_m",
                                             "step_window_m",
                                             "max_slope_rad",
                                             "max_roughness_m",
                                             "slope_window_m",
                                             "unknown_value",
                                             "ceiling_window_m",
                                             "overhang_search_m",
                                             "assume_footprint_free",
                                             "assume_blind_zone_free",
                                             "assumed_free_margin_m",
                                             "shadow_bounds",
                                             "shadow_min_height_m",
                                             "bounded_cost",
                                             "max_remembered_sigma_m",
                                             "mark_driven_over"};
  return keys;
}

MapperConfig mapperConfigFromParams(const ParamMap& p, const common::VehicleGeometry& vehicle)
{
  p.requireOnly(mapperConfigKeys());
  MapperConfig c;
  GridConfig& g = c.grid;
  g.resolution_m = p.getDouble("resolution_m", g.resolution_m, 1e-3, 10.0);
  g.length_x_m = p.getDouble("length_x_m", g.length_x_m, 0.01, 1000.0);
  g.length_y_m = p.getDouble("length_y_m", g.length_y_m, 0.01, 1000.0);
  g.fuse_sweeps = p.getBool("fuse_sweeps", g.fuse_sweeps);
  g.mahalanobis_threshold = p.getDouble("mahalanobis_threshold", g.mahalanobis_threshold, 0.1, 100.0);
  g.point_noise_m = p.getDouble("point_noise_m", g.point_noise_m, 1e-6, 1.0);
  g.min_variance_m2 = p.getDouble("min_variance_m2", g.min_variance_m2, 1e-12, 1.0);
  g.max_variance_m2 = p.getDouble("max_variance_m2", g.max_variance_m2, 1e-12, 100.0);
  g.multi_height_noise_m2 = p.getDouble("multi_height_noise_m2", g.multi_height_noise_m2, 0.0, 1.0);
  g.vertical_spread_m = p.getDouble("vertical_spread_m", g.vertical_spread_m, 1e-3, 10.0);
  g.vertical_std_m = p.getDouble("vertical_std_m", g.vertical_std_m, 0.0, 10.0);
  g.interval_join_m = p.getDouble("interval_join_m", g.interval_join_m, 1e-3, 10.0);
  c.overhang_margin_m = p.getDouble("overhang_margin_m", c.overhang_margin_m, 0.0, 10.0);
  if (!(vehicle.height_m > 0.0))
    throw ConfigError("elevation_mapper: the vehicle height from the URDF must be positive");
  g.gap_clearance_m = vehicle.height_m + c.overhang_margin_m;
  g.overhang_search_m = p.getDouble("overhang_search_m", g.overhang_search_m, 0.0, 10.0);
  g.max_remembered_sigma_m = p.getDouble("max_remembered_sigma_m", g.max_remembered_sigma_m, 1e-3, 10.0);
  c.mark_driven_over = p.getBool("mark_driven_over", c.mark_driven_over);
  c.footprint = assumedFreeBoxes(vehicle, true, false, 0.0).front();
  TraversabilityConfig& t = c.traversability;
  t.max_step_m = p.getDouble("max_step_m", t.max_step_m, 1e-3, 10.0);
  t.step_window_m = p.getDouble("step_window_m", t.step_window_m, 1e-3, 10.0);
  t.max_slope_rad = p.getDouble("max_slope_rad", t.max_slope_rad, 1e-3, 1.5);
  t.max_roughness_m = p.getDouble("max_roughness_m", t.max_roughness_m, 1e-4, 10.0);
  t.slope_window_m = p.getDouble("slope_window_m", t.slope_window_m, 1e-3, 10.0);
  t.gap_clearance_m = g.gap_clearance_m;
  t.interval_join_m = g.interval_join_m;
  t.ceiling_window_m = p.getDouble("ceiling_window_m", t.ceiling_window_m, 1e-3, 10.0);
  t.unknown_value = static_cast<int>(p.getInt("unknown_value", t.unknown_value, -1, 100));
  t.bounded_cost = static_cast<int>(p.getInt("bounded_cost", t.bounded_cost, 0, 99));
  ShadowConfig& sh = c.shadows;
  sh.enabled = p.getBool("shadow_bounds", sh.enabled);
  sh.min_occluder_m = p.getDouble("shadow_min_height_m", sh.min_occluder_m, 0.0, 10.0);
  // The rover crosses hidden ground no higher than it climbs and below its chassis; a hidden hole
  // is bridged if the wheels sink into it no deeper than the step they climb out of.
  sh.max_rise_m = std::min(t.max_step_m, vehicle.ground_clearance_m);
  sh.crossable_gap_m = vehicle.crossableGapM(t.max_step_m);
  c.assumed_free =
      assumedFreeBoxes(vehicle, p.getBool("assume_footprint_free", true), p.getBool("assume_blind_zone_free", true),
                       p.getDouble("assumed_free_margin_m", 0.03, 0.0, 1.0));
  try
  {
    g.validate();
    t.validate();
    sh.validate();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(std::string("elevation_mapper: ") + e.what());
  }
  return c;
}

ParamMap paramMapFromYaml(const YAML::Node& node, const std::string& context)
{
  ParamMap p(context);
  if (!node || node.IsNull())
    return p;
  if (!node.IsMap())
    throw ConfigError(context + ": expected a map of parameters");
  for (const auto& kv : node)
  {
    // as<std::string>() throws YAML::TypedBadConversion on a sequence or map key.
    if (!kv.first.IsScalar())
      throw ConfigError(context + ": parameter names must be scalars");
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (!v.IsScalar())
      throw ConfigError(context + ": parameter '" + key + "' must be a scalar");
    const std::string& text = v.Scalar();
    bool b;
    long l;
    double d;
    // Quoted scalars ("3") stay strings; plain ones are typed in YAML's order bool, int, float.
    if (v.Tag() == "!")
      p.set(key, text);
    else if (YAML::convert<bool>::decode(v, b) && text != "0" && text != "1")
      p.set(key, b);
    else if (YAML::convert<long>::decode(v, l))
      p.set(key, l);
    else if (YAML::convert<double>::decode(v, d))
      p.set(key, d);
    else
      p.set(key, text);
  }
  return p;
}

MapperConfig loadMapperConfigFile(const std::string& path, const common::VehicleGeometry& vehicle)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw ConfigError("cannot read vehicle config '" + path + "': " + e.what());
  }
  // operator[] throws YAML::BadSubscript on a scalar document.
  const YAML::Node section = root.IsMap() ? root["elevation_mapper"] : YAML::Node(YAML::NodeType::Undefined);
  if (!section)
    throw ConfigError("vehicle config '" + path + "' has no elevation_mapper section");
  return mapperConfigFromParams(paramMapFromYaml(section, path + ": elevation_mapper"), vehicle);
}

std::vector<FilterSpec> filterSpecsFromYaml(const YAML::Node& list)
{
  if (!list.IsSequence())
    throw ConfigError("filter chain must be a list of {name, type, params}");
  std::vector<FilterSpec> specs;
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    const YAML::Node& e = list[i];
    const std::string where = "filter chain entry " + std::to_string(i);
    if (!e.IsMap())
      throw ConfigError(where + " must be a map");
    for (const auto& kv : e)
    {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      if (key != "name" && key != "type" && key != "params")
        throw ConfigError(where + ": unknown key '" + key + "'");
    }
    if (!e["name"] || !e["name"].IsScalar() || !e["type"] || !e["type"].IsScalar())
      throw ConfigError(where + " needs scalar name and type");
    FilterSpec s;
    s.name = e["name"].Scalar();
    s.type = e["type"].Scalar();
    s.params = paramMapFromYaml(e["params"], "filter '" + s.name + "'");
    specs.push_back(std::move(s));
  }
  return specs;
}

std::vector<FilterSpec> loadFilterChainFile(const std::string& path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw ConfigError("cannot read filter chain '" + path + "': " + e.what());
  }
  try
  {
    return filterSpecsFromYaml(root.IsMap() ? root["elevation_filters"] : root);
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(path + ": " + e.what());
  }
}
}  // namespace rover_turn_assist::elevation
