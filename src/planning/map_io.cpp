#include "rover_turn_assist/planning/map_io.h"

#include <yaml-cpp/yaml.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::planning
{
namespace
{
double finiteNumber(const YAML::Node& node, const std::string& key, const std::string& name)
{
  double v = 0.0;
  try
  {
    v = node.as<double>();
  }
  catch (const YAML::Exception&)
  {
    throw DataError(name + ": '" + key + "' is not a number");
  }
  if (!std::isfinite(v))
    throw DataError(name + ": '" + key + "' is not finite");
  return v;
}

std::vector<std::uint8_t> readFile(const std::string& path, const std::string& what)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw DataError(what + " '" + path + "' cannot be opened");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw DataError(what + " '" + path + "' cannot be read");
  return bytes;
}
}  // namespace

MapServerInfo parseMapServerYaml(const std::string& yaml_text, const std::string& name)
{
  YAML::Node doc;
  try
  {
    doc = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e)
  {
    throw DataError(name + ": not valid YAML (" + e.msg + ")");
  }
  if (!doc.IsMap())
    throw DataError(name + ": not a YAML mapping of map_server keys");
  MapServerInfo info;
  const auto require = [&](const char* key) {
    if (!doc[key])
      throw DataError(name + ": key '" + key + "' is missing");
    return doc[key];
  };
  try
  {
    info.image = require("image").as<std::string>();
  }
  catch (const YAML::Exception&)
  {
    throw DataError(name + ": 'image' is not a string");
  }
  if (info.image.empty())
    throw DataError(name + ": 'image' is empty");
  info.resolution_m = finiteNumber(require("resolution"), "resolution", name);
  if (info.resolution_m <= 0.0)
    throw DataError(name + ": 'resolution' must be > 0");
  const YAML::Node origin = require("origin");
  if (!origin.IsSequence() || origin.size() != 3)
    throw DataError(name + ": 'origin' must be a list [x, y, yaw]");
  info.origin_x_m = finiteNumber(origin[0], "origin[0]", name);
  info.origin_y_m = finiteNumber(origin[1], "origin[1]", name);
  info.origin_yaw_rad = finiteNumber(origin[2], "origin[2]", name);
  if (info.origin_yaw_rad != 0.0)
    throw DataError(name + ": 'origin' yaw must be 0 (rotated maps are not supported)");
  if (doc["negate"])
  {
    // map_server writes 0/1; accept YAML booleans too.
    try
    {
      info.negate = doc["negate"].as<int>() != 0;
    }
    catch (const YAML::Exception&)
    {
      try
      {
        info.negate = doc["negate"].as<bool>();
      }
      catch (const YAML::Exception&)
      {
        throw DataError(name + ": 'negate' must be 0 or 1");
      }
    }
  }
  if (doc["occupied_thresh"])
    info.occupied_thresh = finiteNumber(doc["occupied_thresh"], "occupied_thresh", name);
  if (doc["free_thresh"])
    info.free_thresh = finiteNumber(doc["free_thresh"], "free_thresh", name);
  if (info.occupied_thresh < 0.0 || info.occupied_thresh > 1.0)
    throw DataError(name + ": 'occupied_thresh' not in [0, 1]");
  if (info.free_thresh < 0.0 || info.free_thresh > 1.0)
    throw DataError(name + ": 'free_thresh' not in [0, 1]");
  if (info.free_thresh >= info.occupied_thresh)
    throw DataError(name + ": 'free_thresh' must be below 'occupied_thresh'");
  if (doc["mode"])
  {
    try
    {
      info.mode = doc["mode"].as<std::string>();
    }
    catch (const YAML::Exception&)
    {
      throw DataError(name + ": 'mode' is not a string");
    }
    if (info.mode != "trinary" && info.mode != "scale" && info.mode != "raw")
      throw DataError(name + ": 'mode' is '" + info.mode + "', not trinary, scale or raw");
  }
  return info;
}

common::OccupancyGrid decodeMapServerImage(const MapServerInfo& info, const std::vector<std::uint8_t>& encoded,
                                           const std::string& name)
{
  if (encoded.empty())
    throw DataError(name + ": image is empty");
  cv::Mat image;
  try
  {
    image = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  }
  catch (const cv::Exception& e)
  {
    throw DataError(name + ": image cannot be decoded (" + e.what() + ")");
  }
  if (image.empty())
    throw DataError(name + ": image cannot be decoded");
  if (image.depth() != CV_8U)
    throw DataError(name + ": image is not 8 bits per channel");
  const int channels = image.channels();
  // Gray+alpha and BGRA: the last channel is alpha, the others are colour (map_server averages them).
  const bool has_alpha = channels == 2 || channels == 4;
  const int colours = has_alpha ? channels - 1 : channels;
  common::OccupancyGrid grid;
  grid.frame_id = "map";
  grid.resolution_m = info.resolution_m;
  grid.width = image.cols;
  grid.height = image.rows;
  grid.origin_x_m = info.origin_x_m;
  grid.origin_y_m = info.origin_y_m;
  grid.data.assign(static_cast<std::size_t>(grid.width) * grid.height, common::OccupancyGrid::UNKNOWN);
  for (int r = 0; r < image.rows; ++r)
  {
    const std::uint8_t* px = image.ptr<std::uint8_t>(r);
    const int cy = grid.height - 1 - r;
    for (int c = 0; c < image.cols; ++c, px += channels)
    {
      int sum = 0;
      for (int k = 0; k < colours; ++k)
        sum += px[k];
      const double colour = static_cast<double>(sum) / colours;
      std::int8_t value = common::OccupancyGrid::UNKNOWN;
      if (info.mode == "raw")
      {
        const int v = static_cast<int>(std::lround(colour));
        value = v <= 100 ? static_cast<std::int8_t>(v) : common::OccupancyGrid::UNKNOWN;
      }
      else
      {
        const double p = info.negate ? colour / 255.0 : (255.0 - colour) / 255.0;
        if (info.mode == "scale" && has_alpha && px[channels - 1] < 255)
          value = common::OccupancyGrid::UNKNOWN;
        else if (p > info.occupied_thresh)
          value = common::OccupancyGrid::LETHAL;
        else if (p < info.free_thresh)
          value = common::OccupancyGrid::FREE;
        else if (info.mode == "scale")
          value = static_cast<std::int8_t>(
              1 + std::lround(98.0 * (p - info.free_thresh) / (info.occupied_thresh - info.free_thresh)));
      }
      grid.at(c, cy) = value;
    }
  }
  return grid;
}

common::OccupancyGrid loadMapServerMap(const std::string& yaml_path)
{
  const auto yaml_bytes = readFile(yaml_path, "map YAML");
  const MapServerInfo info = parseMapServerYaml(std::string(yaml_bytes.begin(), yaml_bytes.end()), yaml_path);
  std::string image_path = info.image;
  if (image_path.front() != '/')
  {
    const auto slash = yaml_path.find_last_of('/');
    if (slash != std::string::npos)
      image_path = yaml_path.substr(0, slash + 1) + image_path;
  }
  return decodeMapServerImage(info, readFile(image_path, yaml_path + ": 'image'"), image_path);
}

common::OccupancyGrid parseMovingAiMap(std::istream& in, double resolution_m, const std::string& name)
{
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0)
    throw DataError(name + ": resolution must be > 0");
  int width = -1, height = -1;
  std::string line;
  int line_no = 0;
  bool in_map = false;
  while (!in_map && std::getline(in, line))
  {
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "type")
      continue;
    if (key == "height" || key == "width")
    {
      long v = -1;
      if (!(words >> v) || v <= 0 || v > 100000)
        throw DataError(name + ":" + std::to_string(line_no) + ": bad " + key);
      (key == "height" ? height : width) = static_cast<int>(v);
    }
    else if (key == "map")
      in_map = true;
    else
      throw DataError(name + ":" + std::to_string(line_no) + ": unexpected header line '" + line.substr(0, 40) + "'");
  }
  if (!in_map)
    throw DataError(name + ": no 'map' line");
  if (width <= 0 || height <= 0)
    throw DataError(name + ": 'width' or 'height' missing");
  // Rows are read before the grid is allocated, so a header announcing a huge map costs memory
  // only in proportion to the rows actually present.
  std::vector<std::string> rows;
  for (int r = 0; r < height; ++r)
  {
    if (!std::getline(in, line))
      throw DataError(name + ": " + std::to_string(height) + " rows announced, " + std::to_string(r) + " found");
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (static_cast<int>(line.size()) != width)
      throw DataError(name + ":" + std::to_string(line_no) + ": row has " + std::to_string(line.size()) +
                      " characters, not " + std::to_string(width));
    rows.push_back(line);
  }
  common::OccupancyGrid grid;
  grid.frame_id = "map";
  grid.resolution_m = resolution_m;
  grid.width = width;
  grid.height = height;
  grid.data.assign(static_cast<std::size_t>(width) * height, common::OccupancyGrid::LETHAL);
  for (int r = 0; r < height; ++r)
  {
    const int cy = height - 1 - r;
    for (int c = 0; c < width; ++c)
    {
      const char t = rows[r][c];
      grid.at(c, cy) = (t == '.' || t == 'G' || t == 'S') ? common::OccupancyGrid::FREE : common::OccupancyGrid::LETHAL;
    }
  }
  return grid;
}

common::OccupancyGrid loadMovingAiMap(const std::string& path, double resolution_m)
{
  std::ifstream in(path);
  if (!in)
    throw DataError("Moving AI map '" + path + "' cannot be opened");
  return parseMovingAiMap(in, resolution_m, path);
}

std::vector<MovingAiScenario> parseMovingAiScenarios(std::istream& in, const std::string& name)
{
  std::vector<MovingAiScenario> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line))
  {
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      continue;
    if (line_no == 1 && line.rfind("version", 0) == 0)
      continue;
    std::istringstream fields(line);
    MovingAiScenario s;
    if (!(fields >> s.bucket >> s.map >> s.map_width >> s.map_height >> s.start_col >> s.start_row >> s.goal_col >>
          s.goal_row >> s.optimal_length))
      throw DataError(name + ":" + std::to_string(line_no) + ": expected 9 fields");
    if (s.map_width <= 0 || s.map_height <= 0 || s.start_col < 0 || s.start_row < 0 || s.goal_col < 0 ||
        s.goal_row < 0 || s.start_col >= s.map_width || s.goal_col >= s.map_width || s.start_row >= s.map_height ||
        s.goal_row >= s.map_height || !std::isfinite(s.optimal_length) || s.optimal_length < 0.0)
      throw DataError(name + ":" + std::to_string(line_no) + ": coordinates outside the map or bad length");
    out.push_back(s);
  }
  return out;
}

std::vector<MovingAiScenario> loadMovingAiScenarios(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw DataError("Moving AI scenario file '" + path + "' cannot be opened");
  return parseMovingAiScenarios(in, path);
}

Point2 movingAiCellCentre(const common::OccupancyGrid& grid, int col, int row)
{
  return {grid.cellCenterX(col), grid.cellCenterY(grid.height - 1 - row)};
}
}  // namespace rover_turn_assist::planning
