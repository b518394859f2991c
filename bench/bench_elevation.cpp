// bench_elevation --output FILE.json: binning 62k points into 800 x 800 cells, each filter over
// 640k cells against its OpenCV counterpart on NaN-free input (both single-threaded, timed in
// turn), and a full update (bin + two filters + traversability + messages) with the time of
// each stage. Anchors are measured in the same run.
#include <sys/utsname.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/filters.h"
#include "rover_turn_assist/elevation/mapper.h"
#include "rover_turn_assist/ros_io/elevation.h"
#include "rover_turn_assist/ros_io/occupancy_grid.h"

#include "bench_stats.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
constexpr int REPEATS = 50;
constexpr int SIDE = 800;

/// CPU time of this thread [ms]: on a shared machine (several builds on two cores) wall time
/// mostly measures preemption, which hits long calls harder than short ones and skews ratios.
double threadMs()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

std::vector<double> time(const std::function<void()>& f, int repeats = REPEATS)
{
  f();  // warm-up: page faults and caches
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i)
  {
    const double t0 = threadMs();
    f();
    ms.push_back(threadMs() - t0);
  }
  return ms;
}

/// Times of each function, called in turn: a figure and its anchors see the same load.
std::vector<std::vector<double>> timeInterleaved(const std::vector<std::function<void()>>& fs, int repeats = REPEATS)
{
  for (const auto& f : fs)
    f();
  std::vector<std::vector<double>> ms(fs.size());
  for (int i = 0; i < repeats; ++i)
    for (std::size_t k = 0; k < fs.size(); ++k)
    {
      const double t0 = threadMs();
      fs[k]();
      ms[k].push_back(threadMs() - t0);
    }
  return ms;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json entry(const std::string& name, const std::vector<double>& v, const std::string& anchor,
                     double anchor_median, const std::string& target, const std::string& note = "")
{
  const double med = median(v);
  return {{"name", name},
          {"unit", "ms"},
          {"repeats", v.size()},
          {"min", *std::min_element(v.begin(), v.end())},
          {"median", med},
          {"max", *std::max_element(v.begin(), v.end())},
          {"anchor", anchor},
          {"anchor_median", anchor_median},
          {"ratio", anchor_median > 0.0 ? med / anchor_median : 0.0},
          {"target", target},
          {"note", note}};
}

/// Rolling terrain with rocks: 62k points scattered over an 8 m x 8 m map.
std::vector<Point3f> terrainPoints(std::size_t n, std::mt19937& rng)
{
  std::uniform_real_distribution<float> u(-3.99f, 3.99f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  std::vector<Point3f> pts(n);
  for (auto& p : pts)
  {
    p.x = u(rng);
    p.y = u(rng);
    p.z = 0.05f * std::sin(p.x) * std::cos(0.7f * p.y) + noise(rng);
    if (std::hypot(p.x - 1.0f, p.y - 0.5f) < 0.3f)
      p.z += 0.2f;
  }
  return pts;
}
}  // namespace

int main(int argc, char** argv)
{
  const auto cli = bench::parseArgs(argc, argv, "elevation");
  if (!cli)
    return 2;
  cv::setNumThreads(1);  // "on one core"
  keepFreedMemory();     // as elevation_mapper_node does
  std::mt19937 rng(5);
  nlohmann::json results = nlohmann::json::array();

  // Binning.
  GridConfig gc;
  gc.gap_clearance_m = 0.415;
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = g.height = SIDE;
  g.origin_x_m = g.origin_y_m = -4.0;
  const auto pts = terrainPoints(62000, rng);
  ElevationGrid grid(gc, g);
  // Anchor: the plainest mean binning (sum and count arrays, cleared each time).
  std::vector<float> sum(g.cells()), cnt(g.cells());
  const auto naive = [&] {
    std::fill(sum.begin(), sum.end(), 0.0f);
    std::fill(cnt.begin(), cnt.end(), 0.0f);
    for (const auto& p : pts)
    {
      const int cx = static_cast<int>((p.x - g.origin_x_m) / g.resolution_m);
      const int cy = static_cast<int>((p.y - g.origin_y_m) / g.resolution_m);
      const std::size_t i = static_cast<std::size_t>(cy) * SIDE + cx;
      sum[i] += p.z;
      cnt[i] += 1.0f;
    }
  };
  const auto bin = timeInterleaved({[&] { grid.integrate(pts); }, naive});
  const auto& bin_ms = bin[0];
  results.push_back(entry("bin 62k points into 800x800 (mean, Welford, min/max, classes)", bin_ms,
                          "naive sum/count binning with clearing", median(bin[1]), "<= 2 ms"));

  // Memory (issue 17): the fused snapshot ages every kept cell and says what it knows of it; the
  // odometry marks the footprint it drives over.
  const auto vehicle = common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  GridConfig fused_config = gc;
  fused_config.fuse_sweeps = true;
  ElevationGrid fused(fused_config, g);
  for (int k = 0; k < 10; ++k)
  {
    const float dx = 0.2f * k;
    fused.updateOdometry({dx, 0.0, 0.0, 1e-4 * (k + 1), 4e-4 * (k + 1)});
    std::vector<Point3f> moved = pts;
    for (auto& p : moved)
      p.x += dx;
    fused.integrate(moved);
  }
  const auto snapshots = timeInterleaved({[&] { fused.toMap(); }, [&] { grid.toMap(); }}, 20);
  results.push_back(entry("fused snapshot after 10 sweeps from 10 poses (ageing, knowledge)", snapshots[0],
                          "replace-mode snapshot of one sweep", median(snapshots[1]), "<= 3 x the anchor",
                          "every kept cell's motion variance and knowledge; the anchor visits the last sweep's cells"));
  const RobotBox footprint = assumedFreeBoxes(vehicle, true, false, 0.0).front();
  int step = 0;
  const auto marking =
      timeInterleaved({[&] {
                         // A new pose each time (1 cm, 1 deg), so every call writes the footprint's cells.
                         ++step;
                         fused.updateOdometry({0.01 * (step % 100), 0.0, 0.0175 * (step % 7), 1e-3, 4e-3});
                         fused.markDrivenOver(footprint);
                       },
                       [&] { grid.integrate(pts); }});
  results.push_back(entry("driven-over marking of the footprint (0.62 x 0.44 m at 1 cm)", marking[0],
                          "bin 62k points (one sweep)", median(marking[1]), "<= 0.1 x the anchor",
                          "once per half cell driven; odometry comes every 20 ms"));

  // Filters on a NaN-free 800 x 800 map; OpenCV single-threaded like ours, on the same data,
  // each anchor timed in turn with its filter.
  elevation::ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION);
  auto& var = m.add(layer::VARIANCE, 1e-4f);
  m.add(layer::COUNT, 5.0f);
  std::uniform_real_distribution<float> hu(-0.1f, 0.3f);
  for (auto& v : e)
    v = hu(rng);
  const cv::Mat img(SIDE, SIDE, CV_32FC1, e.data());
  const cv::Mat var_img(SIDE, SIDE, CV_32FC1, var.data());
  cv::Mat dst, wgt, wh, num, den;
  const cv::Mat thesis = (cv::Mat_<float>(3, 3) << 1, 2, 1, 2, 4, 2, 1, 2, 1) / 16.0f;
  const cv::Mat thesis_1d = (cv::Mat_<float>(3, 1) << 0.25f, 0.5f, 0.25f);
  const std::function<void()> blur = [&] { cv::blur(img, dst, cv::Size(3, 3)); };
  const std::function<void()> median3 = [&] { cv::medianBlur(img, dst, 3); };
  const std::function<void()> median5 = [&] { cv::medianBlur(img, dst, 5); };
  const std::function<void()> filter2d = [&] { cv::filter2D(img, dst, CV_32F, thesis); };
  const std::function<void()> sep2d = [&] { cv::sepFilter2D(img, dst, CV_32F, thesis_1d, thesis_1d); };
  // The weighted convolution in OpenCV (NaN-unaware): w = 1 / max(var, floor), then
  // sepFilter2D(w h) / sepFilter2D(w).
  const std::function<void()> weighted_cv = [&] {
    cv::max(var_img, 1e-4, wgt);
    cv::divide(1.0, wgt, wgt);
    cv::multiply(wgt, img, wh);
    cv::sepFilter2D(wh, num, CV_32F, thesis_1d, thesis_1d);
    cv::sepFilter2D(wgt, den, CV_32F, thesis_1d, thesis_1d);
    cv::divide(num, den, dst);
  };
  struct Case
  {
    std::string type;
    std::vector<std::pair<std::string, std::function<void()>>> anchors;  ///< the first is reported
    std::string target;
  };
  const std::vector<Case> cases{
      {"mean", {{"cv::blur 3x3", blur}}, "<= 5 ms and <= 1.5x OpenCV"},
      {"median", {{"cv::medianBlur 3", median3}}, "<= 5 ms and <= 1.5x OpenCV"},
      {"convolution",
       {{"cv::sepFilter2D thesis kernel", sep2d}, {"cv::filter2D", filter2d}},
       "<= 5 ms and <= 1.5x OpenCV"},
      {"weighted_convolution",
       {{"OpenCV weighted: max, divide, multiply, 2 x sepFilter2D, divide", weighted_cv}, {"cv::filter2D", filter2d}},
       "<= 5 ms and <= 1.5x OpenCV"},
      {"certainty", {{"cv::medianBlur 3", median3}}, "<= 5 ms"},
      {"spike_median_5x5", {{"cv::medianBlur 5", median5}}, "(5x5, no target)"},
      {"fill_holes", {{"cv::blur 3x3", blur}}, "(no target)"},
  };
  for (const auto& c : cases)
  {
    FilterChain chain({{c.type, c.type, ParamMap()}});
    std::vector<float> out;
    std::vector<std::function<void()>> fs{[&] { chain.applyOne(0, m, e, out); }};
    for (const auto& a : c.anchors)
      fs.push_back(a.second);
    const auto ms = timeInterleaved(fs);
    std::string note;
    for (std::size_t k = 1; k < c.anchors.size(); ++k)
    {
      char other[200];
      std::snprintf(other, sizeof(other), "%svs %s (%.3g ms): ratio %.3g", note.empty() ? "" : "; ",
                    c.anchors[k].first.c_str(), median(ms[k + 1]), median(ms[0]) / median(ms[k + 1]));
      note += other;
    }
    results.push_back(entry("filter " + c.type + " over 640k cells (NaN-free)", ms[0], c.anchors[0].first,
                            median(ms[1]), c.target, note));
  }

  // Full update: bin + two filters + traversability + the two map messages.
  const MapperConfig config =
      loadMapperConfigFile(std::string(RTA_SOURCE_DIR) + "/config/outdoor_merlin.yaml", vehicle);
  Mapper mapper(config, FilterChain({{"cas", "certainty", ParamMap()}, {"smooth", "weighted_convolution", ParamMap()}}),
                g);
  std::size_t bytes = 0;
  const auto full_ms = time(
      [&] {
        mapper.integrate(pts);
        const auto out = mapper.compute("odom");
        const auto map_msg =
            ros_io::toMsg(out.map, {"mean", "variance", "count", "min", "max", "filtered", "class"}, ros::Time(0));
        const auto grid_msg = ros_io::toMsg(out.traversability, ros::Time(0));
        bytes = map_msg.layers.size() * map_msg.layers[0].data.size() * 4 + grid_msg.data.size();
      },
      20);
  // Where the time goes: the same steps one at a time.
  std::vector<std::vector<double>> stage(5);
  for (int i = 0; i < 20; ++i)
  {
    double t = threadMs();
    auto lap = [&](std::size_t k) {
      const double now = threadMs();
      stage[k].push_back(now - t);
      t = now;
    };
    mapper.integrate(pts);
    lap(0);
    elevation::ElevationMap snapshot = mapper.grid().toMap();
    lap(1);
    mapper.chain().apply(snapshot);
    lap(2);
    const auto trav = computeTraversability(snapshot, mapper.config().traversability);
    lap(3);
    const auto map_msg =
        ros_io::toMsg(snapshot, {"mean", "variance", "count", "min", "max", "filtered", "class"}, ros::Time(0));
    const auto grid_msg = ros_io::toMsg(trav, ros::Time(0));
    lap(4);
  }
  char stages[200];
  std::snprintf(stages, sizeof(stages),
                "stages (medians): bin %.2f, snapshot %.2f, filters %.2f, traversability %.2f, messages %.2f ms",
                median(stage[0]), median(stage[1]), median(stage[2]), median(stage[3]), median(stage[4]));
  results.push_back(entry("full update: bin + certainty + weighted_convolution + traversability + messages", full_ms,
                          "bin only", median(bin_ms), "<= 25 ms",
                          std::string(stages) + "; messages " + std::to_string(bytes / 1000000) +
                              " MB (7 layers + grid); allocator as in the node (keepFreedMemory)"));

  // Shadows: rays from a laser at the rover's over the whole grid, against traversability on the
  // same map (each starts from a copy of it).
  {
    const elevation::ElevationMap base = mapper.compute("odom").map;
    const Eigen::Vector3d laser(0.45, 0.0, 0.35);
    elevation::ElevationMap a, b;
    ShadowStats found;
    const auto ms = timeInterleaved({[&] {
                                       a = base;
                                       found = classifyShadows(a, laser, config.shadows);
                                     },
                                     [&] {
                                       b = base;
                                       computeTraversability(b, config.traversability);
                                     }},
                                    20);
    results.push_back(
        entry("shadow classification over 800x800 (a ray per cell at the far corner)", ms[0],
              "traversability on the same map", median(ms[1]), "<= 3 x traversability",
              std::to_string(found.shadowed) + " shadowed, " + std::to_string(found.bounded) + " bounded cells"));
  }

  // The default chain (two fill_gaps passes) with the laser origin, which makes fill_gaps refuse
  // shadows and the shadow stage run, against the same chain without it, in turn.
  {
    const auto specs = loadFilterChainFile(std::string(RTA_SOURCE_DIR) + "/config/elevation_filters.yaml");
    Mapper with(config, FilterChain(specs), g), without(config, FilterChain(specs), g);
    with.integrate(pts);
    without.integrate(pts);
    const Eigen::Vector3d laser(0.45, 0.0, 0.35);
    const auto ms =
        timeInterleaved({[&] { with.compute("odom", std::nullopt, laser); }, [&] { without.compute("odom"); }}, 20);
    results.push_back(entry("compute with the default chain and the laser origin (shadow-aware fill_gaps)", ms[0],
                            "the same without the laser origin", median(ms[1]), "(no target)",
                            "config/elevation_filters.yaml, laser at (0.45, 0, 0.35)"));
  }

  return bench::writeResults("elevation", results, cli->output) ? 0 : 1;
}
