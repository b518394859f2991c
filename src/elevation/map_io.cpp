#include "rover_turn_assist/elevation/map_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
namespace
{
/// Layer (row 0 = lowest y) -> image (row 0 = highest y).
cv::Mat toImage(const std::vector<float>& layer, int w, int h)
{
  cv::Mat img(h, w, CV_32FC1);
  for (int y = 0; y < h; ++y)
    std::copy(layer.begin() + static_cast<std::ptrdiff_t>(y) * w,
              layer.begin() + static_cast<std::ptrdiff_t>(y + 1) * w, img.ptr<float>(h - 1 - y));
  return img;
}

void writeImage(const std::string& path, const cv::Mat& img)
{
  bool ok = false;
  try
  {
    ok = cv::imwrite(path, img);
  }
  catch (const cv::Exception& e)
  {
    throw IoError(path + ": " + e.what());
  }
  if (!ok)
    throw IoError(path + ": cannot write image");
}
}  // namespace

void renderPreview(const ElevationMap& map, const std::string& layer_name, const std::string& png_path)
{
  const auto& g = map.geometry();
  const auto& hgt = map.layer(layer_name);
  const int w = g.width, h = g.height;
  float lo = INFINITY, hi = -INFINITY;
  for (float v : hgt)
    if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const float span = (hi > lo) ? hi - lo : 1.0f;
  cv::Mat level(h, w, CV_8UC1), shade(h, w, CV_32FC1);
  // Sun from the north-west at 45 degrees; gradients from neighbouring known cells.
  const double az = 315.0 * M_PI / 180.0, alt = 45.0 * M_PI / 180.0;
  const double lx = std::cos(alt) * std::cos(az), ly = std::cos(alt) * std::sin(az), lz = std::sin(alt);
  auto at = [&](int x, int y) -> float {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return hgt[static_cast<std::size_t>(y) * w + x];
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const float c = at(x, y);
      const int row = h - 1 - y;
      if (!std::isfinite(c))
      {
        level.at<std::uint8_t>(row, x) = 0;
        shade.at<float>(row, x) = -1.0f;
        continue;
      }
      level.at<std::uint8_t>(row, x) = static_cast<std::uint8_t>(std::lround(255.0 * (c - lo) / span));
      auto side = [&](int dx, int dy) {
        const float v = at(x + dx, y + dy);
        return std::isfinite(v) ? v : c;
      };
      const double gx = (side(1, 0) - side(-1, 0)) / (2.0 * g.resolution_m);
      const double gy = (side(0, 1) - side(0, -1)) / (2.0 * g.resolution_m);
      const double norm = std::sqrt(gx * gx + gy * gy + 1.0);
      shade.at<float>(row, x) = static_cast<float>(std::max(0.0, (-gx * lx - gy * ly + lz) / norm));
    }
  cv::Mat colour;
  cv::applyColorMap(level, colour, cv::COLORMAP_JET);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x)
    {
      auto& px = colour.at<cv::Vec3b>(r, x);
      const float s = shade.at<float>(r, x);
      if (s < 0.0f)
        px = cv::Vec3b(40, 40, 40);
      else
        for (int k = 0; k < 3; ++k)
          px[k] = static_cast<std::uint8_t>(std::lround(px[k] * (0.35 + 0.65 * s)));
    }
  writeImage(png_path, colour);
}

void writeMapDirectory(const std::string& directory, const ElevationMap& map, const common::OccupancyGrid& trav)
{
  namespace fs = std::filesystem;
  const auto& g = map.geometry();
  if (trav.width != g.width || trav.height != g.height || trav.data.size() != g.cells())
    throw DataError("traversability grid size differs from the elevation map");
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw IoError(directory + ": cannot create directory (" + ec.message() + ")");
  const fs::path dir(directory);

  nlohmann::json j;
  j["frame_id"] = map.frame_id;
  j["origin_x_m"] = g.origin_x_m;
  j["origin_y_m"] = g.origin_y_m;
  j["resolution_m"] = g.resolution_m;
  j["width"] = g.width;
  j["height"] = g.height;
  j["layers"] = map.names();
  j["image_row_0"] = "highest y";
  j["layer_files"] = nlohmann::json::object();
  for (const auto& name : map.names())
  {
    const std::string file = name + ".tiff";
    writeImage((dir / file).string(), toImage(map.layer(name), g.width, g.height));
    j["layer_files"][name] = file;
  }
  {
    std::ofstream out(dir / "grid.json");
    out << j.dump(2) << "\n";
    if (!out)
      throw IoError((dir / "grid.json").string() + ": cannot write");
  }

  cv::Mat pgm(g.height, g.width, CV_8UC1);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
    {
      const std::int8_t v = trav.at(x, y);
      pgm.at<std::uint8_t>(g.height - 1 - y, x) =
          v == common::OccupancyGrid::UNKNOWN ? 205 : (v >= common::OccupancyGrid::LETHAL ? 0 : 254);
    }
  writeImage((dir / "traversability.pgm").string(), pgm);
  {
    std::ofstream out(dir / "traversability.yaml");
    out.precision(10);
    out << "image: traversability.pgm\n"
        << "mode: trinary\n"
        << "resolution: " << g.resolution_m << "\n"
        << "origin: [" << g.origin_x_m << ", " << g.origin_y_m << ", 0.0]\n"
        << "negate: 0\n"
        << "occupied_thresh: 0.65\n"
        << "free_thresh: 0.196\n";
    if (!out)
      throw IoError((dir / "traversability.yaml").string() + ": cannot write");
  }
  renderPreview(map, map.has(layer::FILTERED) ? layer::FILTERED : layer::ELEVATION, (dir / "preview.png").string());
}

std::vector<float> readLayerTiff(const std::string& path, int& width, int& height)
{
  cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty())
    throw IoError(path + ": cannot read image");
  if (img.type() != CV_32FC1)
    throw DataError(path + ": not a single-channel float32 image");
  width = img.cols;
  height = img.rows;
  std::vector<float> layer(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    std::copy(img.ptr<float>(height - 1 - y), img.ptr<float>(height - 1 - y) + width,
              layer.begin() + static_cast<std::ptrdiff_t>(y) * width);
  return layer;
}
}  // namespace rover_turn_assist::elevation
