#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/planning/map_io.h"

using namespace rover_turn_assist::planning;
using rover_turn_assist::DataError;
using rover_turn_assist::common::OccupancyGrid;

namespace
{
const std::string MAPS = std::string(RTA_SOURCE_DIR) + "/test/data/maps/";

// Expect a DataError whose message contains `needle`.
template <typename F>
void expectDataError(F f, const std::string& needle)
{
  try
  {
    f();
    ADD_FAILURE() << "no DataError (wanted one naming '" << needle << "')";
  }
  catch (const DataError& e)
  {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::vector<std::uint8_t> png(const cv::Mat& image)
{
  std::vector<std::uint8_t> out;
  cv::imencode(".png", image, out);
  return out;
}

class TempDir
{
public:
  TempDir()
  {
    char tmpl[] = "/tmp/rta_map_io_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string write(const std::string& name, const std::string& text) const
  {
    std::ofstream(path_ + "/" + name, std::ios::binary) << text;
    return path_ + "/" + name;
  }
  const std::string& path() const { return path_; }

private:
  std::string path_;
};
}  // namespace

TEST(MapServer, LoadsTheTinyMapWithRowZeroOnTop)
{
  const OccupancyGrid g = loadMapServerMap(MAPS + "tiny.yaml");
  ASSERT_EQ(g.width, 4);
  ASSERT_EQ(g.height, 3);
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(g.origin_x_m, -1.0);
  EXPECT_DOUBLE_EQ(g.origin_y_m, 2.0);
  EXPECT_EQ(g.frame_id, "map");
  // Image row 0 (0, 254, 205, 255) is grid row 2.
  EXPECT_EQ(g.at(0, 2), 100);
  EXPECT_EQ(g.at(1, 2), 0);
  EXPECT_EQ(g.at(2, 2), -1);  // p = 0.196 exactly: not below free_thresh
  EXPECT_EQ(g.at(3, 2), 0);
  EXPECT_EQ(g.at(2, 1), 100);
  EXPECT_EQ(g.at(0, 0), -1);   // p = 0.61
  EXPECT_EQ(g.at(1, 0), 100);  // p = 0.80
  EXPECT_EQ(g.at(3, 0), 0);
}

TEST(MapServer, NegateScaleAndRaw)
{
  cv::Mat image(1, 3, CV_8UC1);
  image.at<std::uint8_t>(0, 0) = 0;
  image.at<std::uint8_t>(0, 1) = 128;
  image.at<std::uint8_t>(0, 2) = 255;
  MapServerInfo info;
  info.resolution_m = 1.0;
  auto g = decodeMapServerImage(info, png(image), "t");
  EXPECT_EQ(g.data, (std::vector<std::int8_t>{100, -1, 0}));
  info.negate = true;
  g = decodeMapServerImage(info, png(image), "t");
  EXPECT_EQ(g.data, (std::vector<std::int8_t>{0, -1, 100}));
  info.negate = false;
  info.mode = "scale";
  g = decodeMapServerImage(info, png(image), "t");
  EXPECT_EQ(g.data[0], 100);
  EXPECT_GT(g.data[1], 0);
  EXPECT_LT(g.data[1], 100);
  EXPECT_EQ(g.data[2], 0);
  info.mode = "raw";
  image.at<std::uint8_t>(0, 1) = 42;
  g = decodeMapServerImage(info, png(image), "t");
  EXPECT_EQ(g.data, (std::vector<std::int8_t>{0, 42, -1}));
}

TEST(MapServer, ColourAndAlphaChannels)
{
  cv::Mat bgr(1, 2, CV_8UC3, cv::Scalar(255, 255, 255));
  bgr.at<cv::Vec3b>(0, 1) = cv::Vec3b(0, 0, 30);  // mean 10: occupied
  MapServerInfo info;
  info.resolution_m = 1.0;
  EXPECT_EQ(decodeMapServerImage(info, png(bgr), "t").data, (std::vector<std::int8_t>{0, 100}));
  cv::Mat bgra(1, 2, CV_8UC4, cv::Scalar(255, 255, 255, 255));
  bgra.at<cv::Vec4b>(0, 1) = cv::Vec4b(255, 255, 255, 0);
  EXPECT_EQ(decodeMapServerImage(info, png(bgra), "t").data, (std::vector<std::int8_t>{0, 0}));
  info.mode = "scale";  // transparent means unknown only in scale mode, as in map_server
  EXPECT_EQ(decodeMapServerImage(info, png(bgra), "t").data, (std::vector<std::int8_t>{0, -1}));
}

TEST(MapServer, YamlErrorsNameTheKey)
{
  const std::string ok = "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  EXPECT_NO_THROW(parseMapServerYaml(ok, "m.yaml"));
  expectDataError([] { parseMapServerYaml("resolution: 0.1\norigin: [0, 0, 0]\n", "m.yaml"); }, "'image' is missing");
  expectDataError([] { parseMapServerYaml("image: a.pgm\norigin: [0, 0, 0]\n", "m.yaml"); }, "'resolution'");
  expectDataError([] { parseMapServerYaml("image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n", "m.yaml"); },
                  "'resolution'");
  expectDataError([] { parseMapServerYaml("image: a.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", "m.yaml"); },
                  "'resolution'");
  expectDataError([] { parseMapServerYaml("image: a.pgm\nresolution: 0.1\norigin: [0, 0]\n", "m.yaml"); }, "'origin'");
  expectDataError([] { parseMapServerYaml("image: a.pgm\nresolution: 0.1\norigin: [0, 0, 1.5]\n", "m.yaml"); }, "yaw");
  expectDataError([&] { parseMapServerYaml(ok + "mode: fancy\n", "m.yaml"); }, "'mode'");
  expectDataError([&] { parseMapServerYaml(ok + "negate: maybe\n", "m.yaml"); }, "'negate'");
  expectDataError([&] { parseMapServerYaml(ok + "occupied_thresh: 1.5\n", "m.yaml"); }, "'occupied_thresh'");
  expectDataError([&] { parseMapServerYaml(ok + "free_thresh: 0.9\n", "m.yaml"); }, "'free_thresh'");
  expectDataError([] { parseMapServerYaml("image: [a\n", "m.yaml"); }, "m.yaml");
  expectDataError([] { parseMapServerYaml("- 1\n- 2\n", "m.yaml"); }, "mapping");
  EXPECT_TRUE(parseMapServerYaml(ok + "negate: 1\n", "m.yaml").negate);
}

TEST(MapServer, FileErrorsNameTheFile)
{
  TempDir dir;
  expectDataError([&] { loadMapServerMap(dir.path() + "/missing.yaml"); }, "missing.yaml");
  const auto yaml = dir.write("m.yaml", "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  expectDataError([&] { loadMapServerMap(yaml); }, "nothere.pgm");
  dir.write("garbage.pgm", "P5\n4 3\n255\nxx");
  const auto bad = dir.write("b.yaml", "image: garbage.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  expectDataError([&] { loadMapServerMap(bad); }, "garbage.pgm");
  cv::Mat deep(2, 2, CV_16UC1, cv::Scalar(1000));
  std::vector<std::uint8_t> bytes;
  cv::imencode(".png", deep, bytes);
  MapServerInfo info;
  info.resolution_m = 1.0;
  expectDataError([&] { decodeMapServerImage(info, bytes, "deep.png"); }, "8 bits");
  expectDataError([&] { decodeMapServerImage(info, {}, "empty.png"); }, "empty.png");
}

TEST(MovingAi, ParsesRowsTopFirst)
{
  std::istringstream in("type octile\nheight 2\nwidth 3\nmap\n.@T\nGS.\n");
  const OccupancyGrid g = parseMovingAiMap(in, 0.1, "t.map");
  ASSERT_EQ(g.width, 3);
  ASSERT_EQ(g.height, 2);
  EXPECT_EQ(g.data, (std::vector<std::int8_t>{0, 0, 0, 0, 100, 100}));
  const Point2 c = movingAiCellCentre(g, 1, 0);  // the '@'
  int cx = 0, cy = 0;
  g.worldToCell(c.x_m, c.y_m, cx, cy);
  EXPECT_EQ(g.at(cx, cy), 100);
}

TEST(MovingAi, MalformedMapsThrow)
{
  const auto parse = [](const std::string& text) {
    std::istringstream in(text);
    return parseMovingAiMap(in, 0.1, "bad.map");
  };
  expectDataError([&] { parse("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"); }, "bad.map:6");
  expectDataError([&] { parse("type octile\nheight 3\nwidth 3\nmap\n...\n...\n"); }, "rows announced");
  expectDataError([&] { parse("type octile\nheight -2\nwidth 3\nmap\n"); }, "height");
  expectDataError([&] { parse("type octile\nwidth 3\nmap\n...\n"); }, "missing");
  expectDataError([&] { parse("type octile\nheight 1\nwidth 1\n"); }, "'map'");
  expectDataError([&] { parse("hello\n"); }, "unexpected");
  std::istringstream in("type octile\nheight 1\nwidth 1\nmap\n.\n");
  expectDataError([&] { parseMovingAiMap(in, 0.0, "r.map"); }, "resolution");
}

TEST(MovingAi, LoadsTheBenchMapsAndScenarios)
{
  const std::string base = std::string(RTA_BENCH_MAPS_DIR) + "/Berlin_0_256.map";
  const OccupancyGrid g = loadMovingAiMap(base, 0.1);
  EXPECT_EQ(g.width, 256);
  EXPECT_EQ(g.height, 256);
  const auto s = loadMovingAiScenarios(base + ".scen");
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s[0].map, "Berlin_0_256.map");
  EXPECT_EQ(s[0].start_col, 248);
  EXPECT_EQ(s[0].start_row, 165);
  EXPECT_EQ(s[0].goal_col, 249);
  EXPECT_EQ(s[0].goal_row, 164);
  EXPECT_DOUBLE_EQ(s[0].optimal_length, 2.0);
  for (const auto& sc : s)
  {
    const Point2 a = movingAiCellCentre(g, sc.start_col, sc.start_row);
    int cx = 0, cy = 0;
    g.worldToCell(a.x_m, a.y_m, cx, cy);
    EXPECT_EQ(g.at(cx, cy), 0) << "scenario start on an obstacle: " << sc.start_col << ", " << sc.start_row;
  }
  expectDataError([] { loadMovingAiMap("/nonexistent.map", 0.1); }, "/nonexistent.map");
}

TEST(MovingAi, MalformedScenariosThrow)
{
  std::istringstream short_line("version 1\n0\tm.map\t10\t10\t1\t1\t2\n");
  expectDataError([&] { parseMovingAiScenarios(short_line, "s.scen"); }, "s.scen:2");
  std::istringstream outside("version 1\n0\tm.map\t10\t10\t1\t1\t20\t2\t3.0\n");
  expectDataError([&] { parseMovingAiScenarios(outside, "s.scen"); }, "outside");
}
