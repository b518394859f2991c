#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <unistd.h>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/map_io.h"
#include "rover_turn_assist/elevation/pcd_reader.h"
#include "rover_turn_assist/elevation/traversability.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;
namespace fs = std::filesystem;

namespace
{
/// A fresh directory under the build's temporary folder, removed at the end of the test.
class TempDir
{
public:
  TempDir()
  {
    path_ =
        fs::temp_directory_path() / ("rta_elevation_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str(const std::string& name = "") const { return (path_ / name).string(); }

private:
  static inline int counter_ = 0;
  fs::path path_;
};

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

pcl::PointCloud<pcl::PointXYZI> sampleCloud()
{
  pcl::PointCloud<pcl::PointXYZI> c;
  for (int i = 0; i < 50; ++i)
  {
    pcl::PointXYZI p;
    p.x = 0.013f * i - 0.2f;
    p.y = 0.5f - 0.007f * i;
    p.z = 0.001f * i * i;
    p.intensity = static_cast<float>(i);
    c.push_back(p);
  }
  c.points[7].z = std::nanf("");
  c.is_dense = false;
  return c;
}
}  // namespace

TEST(PcdReader, ReadsPclAsciiAndBinaryFiles)
{
  TempDir dir;
  const auto cloud = sampleCloud();
  for (bool binary : {false, true})
  {
    const std::string path = dir.str(binary ? "b.pcd" : "a.pcd");
    ASSERT_EQ(pcl::io::savePCDFile(path, cloud, binary), 0);
    const auto pts = loadPcd(path);
    ASSERT_EQ(pts.size(), cloud.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
      EXPECT_NEAR(pts[i].x, cloud.points[i].x, 1e-6) << i;
      EXPECT_NEAR(pts[i].y, cloud.points[i].y, 1e-6) << i;
      if (i == 7)
        EXPECT_TRUE(std::isnan(pts[i].z));
      else
        EXPECT_NEAR(pts[i].z, cloud.points[i].z, 1e-6) << i;
    }
  }
}

TEST(PcdReader, RejectsMalformedInputNamingTheProblem)
{
  auto expectError = [](const std::string& text, const std::string& needle) {
    try
    {
      parsePcd(text, "t.pcd");
      ADD_FAILURE() << "no error for " << needle;
    }
    catch (const DataError& e)
    {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string hdr =
      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n";
  expectError("", "empty file");
  expectError(hdr, "before the DATA line");
  expectError(hdr + "DATA ascii\n1 2 3\n", "ascii data ends after 1 of 2");
  expectError(hdr + "DATA ascii\n1 2 3\n1 2\n", "has 2 values, expected 3");
  expectError(hdr + "DATA ascii\n1 2 3\n1 2 zz\n", "bad number 'zz'");
  expectError(hdr + "DATA binary\n" + std::string(20, '\0'), "binary data truncated");
  expectError(hdr + "DATA binary_compressed\n", "not supported");
  expectError("FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2\n", "x, y and z are required");
  expectError("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 99999999999\nHEIGHT 99999\nDATA ascii\n", "too large");
  EXPECT_THROW(loadPcd("/nonexistent/cloud.pcd"), DataError);
  // Mixed types and an extra array field are fine.
  const auto pts = parsePcd(
      "FIELDS rgb x y z n\nSIZE 4 8 4 2 1\nTYPE U F F I U\nCOUNT 1 1 1 1 3\nWIDTH 1\nHEIGHT 1\nDATA ascii\n7 1.5 -2 3 "
      "1 2 3\n",
      "t.pcd");
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_FLOAT_EQ(pts[0].x, 1.5f);
  EXPECT_FLOAT_EQ(pts[0].y, -2.0f);
  EXPECT_FLOAT_EQ(pts[0].z, 3.0f);
}

TEST(MapIo, WritesFloatTiffsWithNaNAndMapServerFiles)
{
  TempDir dir;
  GridGeometry g;
  g.resolution_m = 0.05;
  g.width = 4;
  g.height = 3;
  g.origin_x_m = -1.0;
  g.origin_y_m = 2.0;
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION);
  m.add(layer::CLASS, 0.0f);
  e = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, NAN, 0.7f, 0.8f, 0.9f, 1.0f, 1.1f, 1.2345678f};
  common::OccupancyGrid occ;
  occ.width = 4;
  occ.height = 3;
  occ.data = {0, 50, 100, -1, 0, 0, 0, 0, 0, 0, 0, 0};
  writeMapDirectory(dir.str(), m, occ);

  int w, h;
  const auto back = readLayerTiff(dir.str("elevation.tiff"), w, h);
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 3);
  for (std::size_t i = 0; i < e.size(); ++i)
    if (std::isnan(e[i]))
      EXPECT_TRUE(std::isnan(back[i]));
    else
      EXPECT_EQ(back[i], e[i]);  // bit-exact float32
  // Image row 0 is the highest y: its first pixel is cell (0, 2).
  const cv::Mat raw = cv::imread(dir.str("elevation.tiff"), cv::IMREAD_UNCHANGED);
  EXPECT_FLOAT_EQ(raw.at<float>(0, 0), 0.9f);
  EXPECT_FLOAT_EQ(raw.at<float>(2, 3), 0.4f);

  const cv::Mat pgm = cv::imread(dir.str("traversability.pgm"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(pgm.type(), CV_8UC1);
  EXPECT_EQ(pgm.at<std::uint8_t>(2, 0), 254);  // free
  EXPECT_EQ(pgm.at<std::uint8_t>(2, 1), 254);  // cost 50: below lethal
  EXPECT_EQ(pgm.at<std::uint8_t>(2, 2), 0);    // lethal
  EXPECT_EQ(pgm.at<std::uint8_t>(2, 3), 205);  // unknown
  const std::string yaml = slurp(dir.str("traversability.yaml"));
  EXPECT_NE(yaml.find("image: traversability.pgm"), std::string::npos);
  EXPECT_NE(yaml.find("resolution: 0.05"), std::string::npos);
  EXPECT_NE(yaml.find("origin: [-1, 2, 0.0]"), std::string::npos);
  EXPECT_NE(yaml.find("negate: 0"), std::string::npos);
  EXPECT_NE(yaml.find("occupied_thresh: 0.65"), std::string::npos);
  EXPECT_NE(yaml.find("free_thresh: 0.196"), std::string::npos);

  const auto j = nlohmann::json::parse(slurp(dir.str("grid.json")));
  EXPECT_DOUBLE_EQ(j["origin_x_m"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["origin_y_m"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["resolution_m"].get<double>(), 0.05);
  EXPECT_EQ(j["width"].get<int>(), 4);
  EXPECT_EQ(j["height"].get<int>(), 3);
  EXPECT_EQ(j["layers"].get<std::vector<std::string>>(), (std::vector<std::string>{"elevation", "class"}));
  const cv::Mat preview = cv::imread(dir.str("preview.png"));
  EXPECT_EQ(preview.cols, 4);
  EXPECT_EQ(preview.rows, 3);
  EXPECT_EQ(preview.at<cv::Vec3b>(1, 1), cv::Vec3b(40, 40, 40));  // the NaN cell (1, 1)

  common::OccupancyGrid wrong = occ;
  wrong.width = 3;
  EXPECT_THROW(writeMapDirectory(dir.str("x"), m, wrong), DataError);
  EXPECT_THROW(writeMapDirectory("/proc/no_such_dir/x", m, occ), IoError);
}

TEST(ElevationMapTool, MapsAPcdAndReportsBadInput)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  // A 0.2 m box (0.30..0.50 x 0.30..0.50) on a 1 m floor, sampled every 5 mm.
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j)
    {
      const float x = 0.0025f + 0.005f * i - 0.3f, y = 0.0025f + 0.005f * j + 0.1f;
      const bool box = x >= 0.0f && x < 0.2f && y >= 0.4f && y < 0.6f;
      cloud.push_back(pcl::PointXYZ(x, y, box ? 0.2f : 0.0f));
    }
  ASSERT_EQ(pcl::io::savePCDFileBinary(dir.str("in.pcd"), cloud), 0);
  const std::string tool = ELEVATION_MAP_TOOL;
  const std::string ok =
      tool + " --input " + dir.str("in.pcd") + " --output-dir " + dir.str("out") + " > " + dir.str("log") + " 2>&1";
  ASSERT_EQ(std::system(ok.c_str()), 0) << slurp(dir.str("log"));
  const auto j = nlohmann::json::parse(slurp(dir.str("out/grid.json")));
  EXPECT_NEAR(j["origin_x_m"].get<double>(), -0.30, 1e-9);  // min x floored to the resolution
  EXPECT_NEAR(j["origin_y_m"].get<double>(), 0.10, 1e-9);
  EXPECT_EQ(j["width"].get<int>(), 100);
  EXPECT_EQ(j["height"].get<int>(), 100);
  for (const char* f : {"mean.tiff", "variance.tiff", "count.tiff", "min.tiff", "max.tiff", "filtered.tiff",
                        "class.tiff", "traversability.pgm", "traversability.yaml", "preview.png"})
    EXPECT_TRUE(fs::exists(dir.str(std::string("out/") + f))) << f;
  int w, h;
  const auto filtered = readLayerTiff(dir.str("out/filtered.tiff"), w, h);
  EXPECT_NEAR(filtered[static_cast<std::size_t>(40) * w + 40], 0.2f, 1e-3);  // box centre (0.1, 0.5)
  EXPECT_NEAR(filtered[static_cast<std::size_t>(10) * w + 10], 0.0f, 1e-3);

  auto fails = [&](const std::string& args, const std::string& needle) {
    const std::string cmd = tool + " " + args + " > " + dir.str("log") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_NE(rc, 0) << args;
    EXPECT_NE(slurp(dir.str("log")).find(needle), std::string::npos) << slurp(dir.str("log"));
  };
  std::ofstream(dir.str("empty.pcd")).close();
  fails("--input " + dir.str("empty.pcd") + " --output-dir " + dir.str("o2"), "empty file");
  fails("--input " + dir.str("in.pcd") + " --output-dir " + dir.str("o2") + " --filter blur",
        "unknown filter type 'blur'");
  fails("--input " + dir.str("in.pcd"), "--input and --output-dir are required");
  std::ofstream(dir.str("bad.yaml")) << "elevation_filters:\n  - {name: m, type: mean, params: {size: 4}}\n";
  fails("--input " + dir.str("in.pcd") + " --output-dir " + dir.str("o2") + " --filter-chain " + dir.str("bad.yaml"),
        "filter 'm' (mean): parameter 'size' = 4 must be odd");
  pcl::PointCloud<pcl::PointXYZ> far;
  far.push_back(pcl::PointXYZ(0, 0, 0));
  far.push_back(pcl::PointXYZ(5000, 5000, 0));
  ASSERT_EQ(pcl::io::savePCDFileBinary(dir.str("far.pcd"), far), 0);
  fails("--input " + dir.str("far.pcd") + " --output-dir " + dir.str("o2"), "exceed the limit");
}
