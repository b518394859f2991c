#include "rover_turn_assist/sim/scene.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"

namespace rover_turn_assist::sim
{
namespace
{
constexpr double DEG = M_PI / 180.0;

// Carries the file name and the key path so that every error is one line naming both.
class Reader
{
public:
  Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const
  {
    throw ConfigError("scene '" + source_ + "': key '" + key + "': " + what);
  }

  // Rejects keys outside `allowed`: a typo must not silently fall back to a default.
  void checkKeys(const YAML::Node& map, const std::string& key, const std::set<std::string>& allowed) const
  {
    if (!map.IsMap())
      fail(key, "expected a mapping");
    for (const auto& kv : map)
    {
      if (!kv.first.IsScalar())
        fail(key, "keys must be strings");
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k))
        fail(join(key, k), "unknown key");
    }
  }

  static std::string join(const std::string& parent, const std::string& k)
  {
    return parent.empty() ? k : parent + "." + k;
  }

  double number(const YAML::Node& node, const std::string& key) const
  {
    if (!node || !node.IsScalar())
      fail(key, "expected a number");
    double v = 0.0;
    try
    {
      v = node.as<double>();
    }
    catch (const YAML::Exception&)
    {
      fail(key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(v))
      fail(key, "must be finite");
    return v;
  }

  double number(const YAML::Node& map, const std::string& parent, const std::string& k, bool required,
                double fallback) const
  {
    const YAML::Node node = map[k];
    if (!node)
    {
      if (required)
        fail(join(parent, k), "missing");
      return fallback;
    }
    return number(node, join(parent, k));
  }

  double positive(const YAML::Node& node, const std::string& key) const
  {
    const double v = number(node, key);
    if (!(v > 0.0))
      fail(key, "must be positive");
    return v;
  }

  std::vector<double> numbers(const YAML::Node& map, const std::string& parent, const std::string& k,
                              std::size_t count) const
  {
    const YAML::Node node = map[k];
    const std::string key = join(parent, k);
    if (!node)
      fail(key, "missing");
    if (!node.IsSequence() || node.size() != count)
      fail(key, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i)
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  std::string text(const YAML::Node& map, const std::string& parent, const std::string& k, bool required,
                   const std::string& fallback) const
  {
    const YAML::Node node = map[k];
    if (!node)
    {
      if (required)
        fail(join(parent, k), "missing");
      return fallback;
    }
    if (!node.IsScalar())
      fail(join(parent, k), "expected a string");
    return node.Scalar();
  }

  const YAML::Node sequence(const YAML::Node& root, const std::string& k) const
  {
    const YAML::Node node = root[k];
    if (node && !node.IsSequence())
      fail(k, "expected a list");
    return node;
  }

private:
  std::string source_;
};

GroundSpec parseGround(const Reader& r, const YAML::Node& node, const std::string& base_dir)
{
  GroundSpec g;
  if (!node)
    return g;
  if (!node.IsMap())
    r.fail("ground", "expected a mapping");
  const std::string type = r.text(node, "ground", "type", true, "");
  if (type == "flat")
  {
    r.checkKeys(node, "ground", {"type", "z_m"});
    g.z_m = r.number(node, "ground", "z_m", false, 0.0);
    return g;
  }
  if (type != "heightmap")
    r.fail("ground.type", "expected 'flat' or 'heightmap', got '" + type + "'");
  r.checkKeys(node, "ground", {"type", "image", "resolution_m", "height_scale_m", "origin"});
  g.type = GroundSpec::Type::Heightmap;
  const std::string image = r.text(node, "ground", "image", true, "");
  if (image.empty())
    r.fail("ground.image", "must not be empty");
  g.image_path = image.front() == '/' ? image : base_dir + "/" + image;
  g.resolution_m = r.positive(node["resolution_m"], "ground.resolution_m");
  // The ray caster marches in half pixels: absurd sizes would make it crawl or skip the terrain.
  if (g.resolution_m < 0.001 || g.resolution_m > 100.0)
    r.fail("ground.resolution_m", "must lie in [0.001, 100] m");
  g.height_scale_m = r.number(node, "ground", "height_scale_m", true, 0.0);
  const auto origin = r.numbers(node, "ground", "origin", 3);
  g.origin_x_m = origin[0];
  g.origin_y_m = origin[1];
  g.z_m = origin[2];
  return g;
}

std::string itemKey(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

/// The fields boxes and ramps share: name, centre, size (x, y, z), yaw and base height.
struct Block
{
  std::string name;
  double center_x_m, center_y_m, size_x_m, size_y_m, size_z_m, yaw_rad, z_base_m;
};

Block parseBlock(const Reader& r, const YAML::Node& n, const std::string& key)
{
  r.checkKeys(n, key, {"name", "center", "size", "yaw_deg", "z_base_m"});
  const auto c = r.numbers(n, key, "center", 2);
  const auto s = r.numbers(n, key, "size", 3);
  for (int i = 0; i < 3; ++i)
    if (!(s[i] > 0.0))
      r.fail(key + ".size", "sizes must be positive");
  return {r.text(n, key, "name", false, key),
          c[0],
          c[1],
          s[0],
          s[1],
          s[2],
          r.number(n, key, "yaw_deg", false, 0.0) * DEG,
          r.number(n, key, "z_base_m", false, 0.0)};
}

BoxSpec parseBox(const Reader& r, const YAML::Node& n, const std::string& key)
{
  const Block k = parseBlock(r, n, key);
  BoxSpec b;
  b.name = k.name;
  b.center_x_m = k.center_x_m;
  b.center_y_m = k.center_y_m;
  b.size_x_m = k.size_x_m;
  b.size_y_m = k.size_y_m;
  b.size_z_m = k.size_z_m;
  b.yaw_rad = k.yaw_rad;
  b.z_base_m = k.z_base_m;
  return b;
}

CylinderSpec parseCylinder(const Reader& r, const YAML::Node& n, const std::string& key)
{
  r.checkKeys(n, key, {"name", "center", "radius_m", "height_m", "z_base_m"});
  CylinderSpec c;
  c.name = r.text(n, key, "name", false, key);
  const auto p = r.numbers(n, key, "center", 2);
  c.center_x_m = p[0];
  c.center_y_m = p[1];
  c.radius_m = r.positive(n["radius_m"], key + ".radius_m");
  c.height_m = r.positive(n["height_m"], key + ".height_m");
  c.z_base_m = r.number(n, key, "z_base_m", false, 0.0);
  return c;
}

RampSpec parseRamp(const Reader& r, const YAML::Node& n, const std::string& key)
{
  const Block k = parseBlock(r, n, key);
  RampSpec ramp;
  ramp.name = k.name;
  ramp.center_x_m = k.center_x_m;
  ramp.center_y_m = k.center_y_m;
  ramp.length_m = k.size_x_m;
  ramp.width_m = k.size_y_m;
  ramp.height_m = k.size_z_m;
  ramp.yaw_rad = k.yaw_rad;
  ramp.z_base_m = k.z_base_m;
  return ramp;
}

// A wall is a thin box whose long axis joins the two end points.
BoxSpec parseWall(const Reader& r, const YAML::Node& n, const std::string& key)
{
  r.checkKeys(n, key, {"name", "from", "to", "thickness_m", "height_m", "z_base_m"});
  const auto a = r.numbers(n, key, "from", 2);
  const auto b = r.numbers(n, key, "to", 2);
  const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
  if (!(length > 0.0))
    r.fail(key + ".to", "must differ from 'from'");
  BoxSpec w;
  w.name = r.text(n, key, "name", false, key);
  w.center_x_m = 0.5 * (a[0] + b[0]);
  w.center_y_m = 0.5 * (a[1] + b[1]);
  w.size_x_m = length;
  w.size_y_m = r.positive(n["thickness_m"], key + ".thickness_m");
  w.size_z_m = r.positive(n["height_m"], key + ".height_m");
  w.yaw_rad = std::atan2(b[1] - a[1], b[0] - a[0]);
  w.z_base_m = r.number(n, key, "z_base_m", false, 0.0);
  return w;
}

std::string stem(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

Scene parseRoot(const Reader& r, const YAML::Node& root, const std::string& source, const std::string& base_dir)
{
  r.checkKeys(root, "", {"name", "description", "ground", "rover", "boxes", "cylinders", "ramps", "walls"});

  Scene scene;
  scene.source = source;
  scene.name = r.text(root, "", "name", false, stem(source));
  scene.description = r.text(root, "", "description", false, "");
  scene.ground = parseGround(r, root["ground"], base_dir);

  const YAML::Node rover = root["rover"];
  if (!rover)
    r.fail("rover", "missing (needs start_pose: [x_m, y_m, yaw_deg])");
  r.checkKeys(rover, "rover", {"start_pose"});
  const auto start = r.numbers(rover, "rover", "start_pose", 3);
  scene.start_pose = Pose2{start[0], start[1], start[2] * DEG};

  auto each = [&](const std::string& list, auto parse_one, auto& out) {
    const YAML::Node seq = r.sequence(root, list);
    if (!seq)
      return;
    for (std::size_t i = 0; i < seq.size(); ++i)
      out.push_back(parse_one(r, seq[i], itemKey(list, i)));
  };
  each("boxes", parseBox, scene.boxes);
  each("walls", parseWall, scene.boxes);
  each("cylinders", parseCylinder, scene.cylinders);
  each("ramps", parseRamp, scene.ramps);
  return scene;
}
}  // namespace

std::string defaultSceneDirectory() { return common::packageFile("config/scenes"); }

std::string resolveScenePath(const std::string& name_or_path)
{
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
  return is_path ? name_or_path : defaultSceneDirectory() + "/" + name_or_path + ".yaml";
}

Scene parseScene(const std::string& yaml_text, const std::string& source, const std::string& base_dir)
{
  const Reader r(source);
  YAML::Node root;
  try
  {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e)
  {
    // yaml-cpp messages span one line; keep only its position and reason.
    throw ConfigError("scene '" + source + "': YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " +
                      e.msg);
  }
  if (!root || !root.IsMap())
    throw ConfigError("scene '" + source + "': the document must be a mapping");
  try
  {
    return parseRoot(r, root, source, base_dir);
  }
  catch (const YAML::Exception& e)
  {
    // parseRoot checks every node before using it; a yaml-cpp surprise still becomes one line.
    throw ConfigError("scene '" + source + "': unexpected structure at line " + std::to_string(e.mark.line + 1) + ": " +
                      e.msg);
  }
}

Scene loadScene(const std::string& name_or_path)
{
  const std::string path = resolveScenePath(name_or_path);
  std::ifstream in(path);
  if (!in)
    throw ConfigError("scene '" + path + "': cannot read the file (a name means config/scenes/<name>.yaml)");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  return parseScene(ss.str(), path, dir);
}
}  // namespace rover_turn_assist::sim
