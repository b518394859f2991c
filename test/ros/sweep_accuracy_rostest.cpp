// sweep_accuracy_*.test: the same sweep (tilt range and scan-line spacing) in stop_and_scan and in
// continuous mode through the whole chain in rover_sim (URG and servo emulators, drivers, cloud
// assembler, mapper), each map compared with the scene's exact geometry: box tops, rock heights,
// open terrain and the objects' faces (walls not smeared) must be as accurate moving as stopping
// (issue 16). Each sweep replaces the map.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rover_turn_assist/ElevationMap.h>
#include <rover_turn_assist/SweepAction.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/world.h"
#include "wait_for.h"

using namespace rover_turn_assist;

namespace
{
using Client = actionlib::SimpleActionClient<rover_turn_assist::SweepAction>;
constexpr double INSET_M = 0.02;         // box-top cells this far inside the faces
constexpr double OBJECT_MARGIN_M = 0.3;  // terrain cells this far from every object
constexpr double TERRAIN_RANGE_M = 3.0;  // terrain cells within this distance of the rover
constexpr std::size_t MIN_TOP_CELLS = 30;
// An object whose highest point seen stopping is this far below its top showed only its foot
// (hidden or too far): no height to compare.
constexpr double TOP_SEEN_M = 0.05;
// Faces: lines across each face seen from the start, every FACE_LINE_STEP_M along it and
// FACE_CORNER_M clear of its corners (a box) or within FACE_ARC_RAD of the direction to the rover
// (a cylinder), searched from FACE_SEARCH_M outside to as far inside; a face counts when at least
// MIN_FACE_LINES lines find it.
constexpr double FACE_LINE_STEP_M = 0.01;
constexpr double FACE_CORNER_M = 0.03;
constexpr double FACE_ARC_RAD = 50.0 * M_PI / 180.0;
constexpr double FACE_SEARCH_M = 0.10;
constexpr double FACE_VISIBLE_COS = 0.5;  // a box face whose normal is within 60 deg of the rover
constexpr std::size_t MIN_FACE_LINES = 10;

double median(std::vector<double> v)
{
  if (v.empty())
    return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Accuracy
{
  std::map<std::string, double> top_error_m;  // box: median |filtered - top| over its top cells
  std::map<std::string, std::size_t> top_cells;
  std::map<std::string, double> height_error_m;  // box or cylinder: true top - highest point seen
  std::map<std::string, double> distance_m;      // box or cylinder: from the rover's start
  double terrain_median_m = NAN, terrain_p95_m = NAN;
  std::size_t terrain_cells = 0;
  // Face ("block_b +x", "rock_1"): where the map puts it against the scene, over its lines: median
  // and 90th percentile of |offset| (offset: the first cell along the line, from outside, holding
  // a point above half the object's height over the ground; its centre's distance from the true
  // face, positive outside).
  std::map<std::string, double> face_median_m, face_p90_m;
};

const std::vector<float>* layer(const rover_turn_assist::ElevationMap& m, const std::string& name)
{
  for (const auto& l : m.layers)
    if (l.name == name)
      return &l.data;
  return nullptr;
}

class SweepAccuracy : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("scene", scene_));
    std::vector<double> pose;
    ASSERT_TRUE(pnh.getParam("start_pose", pose));
    ASSERT_EQ(pose.size(), 3u);
    x0_ = pose[0];
    y0_ = pose[1];
    yaw0_ = pose[2] * M_PI / 180.0;
    ASSERT_TRUE(pnh.getParam("tilt_min_rad", goal_.tilt_min_rad));
    ASSERT_TRUE(pnh.getParam("tilt_max_rad", goal_.tilt_max_rad));
    ASSERT_TRUE(pnh.getParam("spacing_rad", goal_.spacing_rad));
    std::string urdf;
    ASSERT_TRUE(nh_.getParam("robot_description", urdf));
    world_ = sim::World::load(scene_, common::vehicleGeometryFromUrdf(urdf));
    map_sub_ = nh_.subscribe<rover_turn_assist::ElevationMap>("elevation_map", 1, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      map_ = m;
    });
    spinner_.start();
    client_ = std::make_unique<Client>(nh_, "sweep", false);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(120.0)));
  }

  /// One sweep in mode; @return the map of that sweep.
  rover_turn_assist::ElevationMapConstPtr sweep(const std::string& mode)
  {
    rover_turn_assist::SweepGoal g = goal_;
    g.mode = mode;
    client_->sendGoal(g);
    EXPECT_TRUE(client_->waitForResult(ros::Duration(300.0))) << mode;
    const auto result = client_->getResult();
    EXPECT_TRUE(result && result->success) << mode << ": " << client_->getState().getText();
    if (!result || !result->success)
      return nullptr;
    const ros::Time start = result->info.start_stamp;
    EXPECT_TRUE(test::waitFor(mutex_, 120.0, [&] { return map_ && map_->header.stamp >= start; })) << mode;
    std::lock_guard<std::mutex> lock(mutex_);
    return map_ && map_->header.stamp >= start ? map_ : nullptr;
  }

  Accuracy accuracy(const rover_turn_assist::ElevationMap& m, const char* mode) const
  {
    Accuracy a;
    const auto* filtered = layer(m, "filtered");
    const auto* highest = layer(m, "max");
    const auto* count = layer(m, "count");
    EXPECT_TRUE(filtered && highest && count);
    if (!filtered || !highest || !count)
      return a;
    const sim::Scene& scene = world_->scene();
    const double c0 = std::cos(yaw0_), s0 = std::sin(yaw0_);
    std::map<std::string, std::vector<double>> top_err;
    std::vector<double> terrain_err;
    for (std::uint32_t cy = 0; cy < m.height; ++cy)
      for (std::uint32_t cx = 0; cx < m.width; ++cx)
      {
        const std::size_t i = static_cast<std::size_t>(cy) * m.width + cx;
        if (!((*count)[i] > 0.0f))
          continue;  // measured cells only: interpolation is tested elsewhere
        // odom = the rover's start pose in the scene (the C167's odometry starts there).
        const double ox = m.origin.position.x + (cx + 0.5) * m.resolution_m;
        const double oy = m.origin.position.y + (cy + 0.5) * m.resolution_m;
        const double x = x0_ + c0 * ox - s0 * oy, y = y0_ + s0 * ox + c0 * oy;
        bool near_object = false;
        for (const auto& b : scene.boxes)
        {
          const double dx = x - b.center_x_m, dy = y - b.center_y_m;
          const double lx = std::cos(b.yaw_rad) * dx + std::sin(b.yaw_rad) * dy;
          const double ly = -std::sin(b.yaw_rad) * dx + std::cos(b.yaw_rad) * dy;
          const double top = b.z_base_m + b.size_z_m;
          if (std::fabs(lx) <= b.size_x_m / 2 && std::fabs(ly) <= b.size_y_m / 2)
            updateHighest(a, b.name, top, (*highest)[i], std::hypot(ox, oy));
          if (std::fabs(lx) <= b.size_x_m / 2 - INSET_M && std::fabs(ly) <= b.size_y_m / 2 - INSET_M &&
              std::isfinite((*filtered)[i]))
            top_err[b.name].push_back(std::fabs((*filtered)[i] - top));
          near_object |=
              std::fabs(lx) <= b.size_x_m / 2 + OBJECT_MARGIN_M && std::fabs(ly) <= b.size_y_m / 2 + OBJECT_MARGIN_M;
        }
        for (const auto& c : scene.cylinders)
        {
          const double d = std::hypot(x - c.center_x_m, y - c.center_y_m);
          if (d <= c.radius_m)
            updateHighest(a, c.name, c.z_base_m + c.height_m, (*highest)[i], std::hypot(ox, oy));
          near_object |= d <= c.radius_m + OBJECT_MARGIN_M;
        }
        if (!near_object && std::hypot(ox, oy) <= TERRAIN_RANGE_M && std::isfinite((*filtered)[i]))
          terrain_err.push_back(std::fabs((*filtered)[i] - world_->supportHeight(x, y)));
      }
    for (auto& [name, err] : top_err)
      if (err.size() >= MIN_TOP_CELLS)
      {
        a.top_cells[name] = err.size();
        a.top_error_m[name] = median(err);
        std::printf("%-13s box top  %-10s %4zu cells, median error %.4f m\n", mode, name.c_str(), err.size(),
                    a.top_error_m[name]);
      }
    for (const auto& [name, e] : a.height_error_m)
      std::printf("%-13s height   %-10s true top - highest point seen %+.4f m\n", mode, name.c_str(), e);
    a.terrain_cells = terrain_err.size();
    if (!terrain_err.empty())
    {
      a.terrain_median_m = median(terrain_err);
      std::sort(terrain_err.begin(), terrain_err.end());
      a.terrain_p95_m = terrain_err[terrain_err.size() * 95 / 100];
      std::printf("%-13s terrain  %zu cells, median error %.4f m, 95 %% %.4f m\n", mode, a.terrain_cells,
                  a.terrain_median_m, a.terrain_p95_m);
    }
    faces(m, mode, a);
    return a;
  }

  /// The faces of the scene's boxes and cylinders as the map shows them (Accuracy::face_*).
  void faces(const rover_turn_assist::ElevationMap& m, const char* mode, Accuracy& a) const
  {
    const auto* highest = layer(m, "max");
    const auto* count = layer(m, "count");
    if (!highest || !count)
      return;
    const double c0 = std::cos(yaw0_), s0 = std::sin(yaw0_);
    // The highest point of the measured cell under a world point, NaN if none.
    auto highestAt = [&](double x, double y, double& cell_x, double& cell_y) -> double {
      const double ox = c0 * (x - x0_) + s0 * (y - y0_), oy = -s0 * (x - x0_) + c0 * (y - y0_);
      const long cx = static_cast<long>(std::floor((ox - m.origin.position.x) / m.resolution_m));
      const long cy = static_cast<long>(std::floor((oy - m.origin.position.y) / m.resolution_m));
      if (cx < 0 || cy < 0 || cx >= static_cast<long>(m.width) || cy >= static_cast<long>(m.height))
        return NAN;
      const std::size_t i = static_cast<std::size_t>(cy) * m.width + cx;
      const double cox = m.origin.position.x + (cx + 0.5) * m.resolution_m;
      const double coy = m.origin.position.y + (cy + 0.5) * m.resolution_m;
      cell_x = x0_ + c0 * cox - s0 * coy;
      cell_y = y0_ + s0 * cox + c0 * coy;
      return (*count)[i] > 0.0f ? static_cast<double>((*highest)[i]) : NAN;
    };
    // One line through face point (qx, qy) along the outward normal (nx, ny); false if no cell
    // on it shows the face.
    auto offsetOnLine = [&](double qx, double qy, double nx, double ny, double top, double& offset) {
      const double above = world_->groundHeight(qx + nx * FACE_SEARCH_M, qy + ny * FACE_SEARCH_M);
      const double threshold = above + 0.5 * (top - above);
      for (double t = FACE_SEARCH_M; t >= -FACE_SEARCH_M; t -= 0.2 * m.resolution_m)
      {
        double cx = 0, cy = 0;
        const double z = highestAt(qx + nx * t, qy + ny * t, cx, cy);
        if (std::isfinite(z) && z > threshold)
        {
          offset = nx * (cx - qx) + ny * (cy - qy);
          return true;
        }
      }
      return false;
    };
    auto record = [&](const std::string& name, std::vector<double>& offsets) {
      if (offsets.size() < MIN_FACE_LINES)
        return;
      for (double& o : offsets)
        o = std::fabs(o);
      std::sort(offsets.begin(), offsets.end());
      a.face_median_m[name] = offsets[offsets.size() / 2];
      a.face_p90_m[name] = offsets[offsets.size() * 9 / 10];
      std::printf("%-13s face     %-13s %3zu lines, |offset| median %.4f m, 90 %% %.4f m\n", mode, name.c_str(),
                  offsets.size(), a.face_median_m[name], a.face_p90_m[name]);
    };
    for (const auto& b : world_->scene().boxes)
    {
      const double cb = std::cos(b.yaw_rad), sb = std::sin(b.yaw_rad);
      const struct
      {
        const char* side;
        double nx, ny, half_depth, half_length;
      } sides[4] = {{"+x", cb, sb, b.size_x_m / 2, b.size_y_m / 2},
                    {"-x", -cb, -sb, b.size_x_m / 2, b.size_y_m / 2},
                    {"+y", -sb, cb, b.size_y_m / 2, b.size_x_m / 2},
                    {"-y", sb, -cb, b.size_y_m / 2, b.size_x_m / 2}};
      for (const auto& f : sides)
      {
        const double fx = b.center_x_m + f.nx * f.half_depth, fy = b.center_y_m + f.ny * f.half_depth;
        const double to_rover = std::hypot(x0_ - fx, y0_ - fy);
        if ((f.nx * (x0_ - fx) + f.ny * (y0_ - fy)) / to_rover < FACE_VISIBLE_COS)
          continue;
        std::vector<double> offsets;
        for (double t = -f.half_length + FACE_CORNER_M; t <= f.half_length - FACE_CORNER_M; t += FACE_LINE_STEP_M)
        {
          double o = 0;
          if (offsetOnLine(fx - f.ny * t, fy + f.nx * t, f.nx, f.ny, b.z_base_m + b.size_z_m, o))
            offsets.push_back(o);
        }
        record(b.name + " " + f.side, offsets);
      }
    }
    for (const auto& c : world_->scene().cylinders)
    {
      const double facing = std::atan2(y0_ - c.center_y_m, x0_ - c.center_x_m);
      std::vector<double> offsets;
      for (double phi = facing - FACE_ARC_RAD; phi <= facing + FACE_ARC_RAD; phi += FACE_LINE_STEP_M / c.radius_m)
      {
        const double nx = std::cos(phi), ny = std::sin(phi);
        double o = 0;
        if (offsetOnLine(c.center_x_m + c.radius_m * nx, c.center_y_m + c.radius_m * ny, nx, ny,
                         c.z_base_m + c.height_m, o))
          offsets.push_back(o);
      }
      record(c.name, offsets);
    }
  }

  static void updateHighest(Accuracy& a, const std::string& name, double top, float seen, double distance_m)
  {
    if (!std::isfinite(seen))
      return;
    const auto it = a.height_error_m.find(name);
    if (it == a.height_error_m.end() || top - seen < it->second)
      a.height_error_m[name] = top - seen;
    a.distance_m[name] = std::max(a.distance_m[name], distance_m);
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  ros::Subscriber map_sub_;
  std::unique_ptr<Client> client_;
  std::mutex mutex_;
  rover_turn_assist::ElevationMapConstPtr map_;
  std::string scene_;
  double x0_ = 0, y0_ = 0, yaw0_ = 0;
  rover_turn_assist::SweepGoal goal_;
  std::unique_ptr<sim::World> world_;
};

TEST_F(SweepAccuracy, ContinuousAsAccurateAsStopAndScan)
{
  const auto stop_map = sweep("stop_and_scan");
  ASSERT_TRUE(stop_map);
  const Accuracy stop = accuracy(*stop_map, "stop_and_scan");
  const auto moving_map = sweep("continuous");
  ASSERT_TRUE(moving_map);
  const Accuracy moving = accuracy(*moving_map, "continuous");
  double max_top = 0, max_height = 0, max_terrain = 0;
  ros::NodeHandle pnh("~");
  ASSERT_TRUE(pnh.getParam("max_top_error_m", max_top));
  ASSERT_TRUE(pnh.getParam("max_height_error_m", max_height));
  ASSERT_TRUE(pnh.getParam("max_terrain_error_m", max_terrain));

  // Box tops: every top seen well stopping is seen moving, both within the bound, and moving is
  // no worse than stopping by more than 2 mm.
  for (const auto& [name, e] : stop.top_error_m)
  {
    EXPECT_LE(e, max_top) << name << " stop_and_scan";
    ASSERT_TRUE(moving.top_error_m.count(name)) << name << ": top seen stopping, not moving";
    EXPECT_LE(moving.top_error_m.at(name), max_top) << name << " continuous";
    EXPECT_LE(moving.top_error_m.at(name), e + 0.002) << name;
  }
  // Heights of the boxes and rocks (the highest point seen on each) within the bound either way,
  // plus one scan line's spacing on a face at the object's distance (where the top itself is not
  // seen, the highest line may pass that far below it).
  std::size_t heights = 0;
  for (const auto& [name, e] : stop.height_error_m)
  {
    if (e > TOP_SEEN_M)
      continue;
    ++heights;
    const double bound = max_height + stop.distance_m.at(name) * goal_.spacing_rad;
    EXPECT_LE(std::fabs(e), bound) << name << " stop_and_scan";
    ASSERT_TRUE(moving.height_error_m.count(name)) << name;
    EXPECT_LE(std::fabs(moving.height_error_m.at(name)), bound) << name << " continuous";
  }
  // Open terrain against the scene's ground.
  ASSERT_GT(stop.terrain_cells, 1000u);
  ASSERT_GT(moving.terrain_cells, 1000u);
  EXPECT_LE(stop.terrain_p95_m, max_terrain);
  EXPECT_LE(moving.terrain_p95_m, max_terrain);
  EXPECT_LE(moving.terrain_median_m, stop.terrain_median_m + 0.002);
  // Faces: every face seen stopping is seen moving, where it is within the bound (walls not
  // smeared by the moving tilt): the median and the 90th percentile of its lines.
  double max_face = 0;
  ASSERT_TRUE(pnh.getParam("max_face_error_m", max_face));
  for (const auto& [name, e] : stop.face_median_m)
  {
    EXPECT_LE(e, max_face) << name << " stop_and_scan";
    EXPECT_LE(stop.face_p90_m.at(name), max_face) << name << " stop_and_scan";
    ASSERT_TRUE(moving.face_median_m.count(name)) << name << ": face seen stopping, not moving";
    EXPECT_LE(moving.face_median_m.at(name), max_face) << name << " continuous";
    EXPECT_LE(moving.face_p90_m.at(name), max_face) << name << " continuous";
  }
  int min_tops = 0, min_heights = 0, min_faces = 0;
  pnh.param("min_box_tops", min_tops, 0);
  pnh.param("min_heights", min_heights, 0);
  pnh.param("min_faces", min_faces, 0);
  EXPECT_GE(static_cast<int>(stop.face_median_m.size()), min_faces);
  EXPECT_GE(static_cast<int>(stop.top_error_m.size()), min_tops);
  EXPECT_GE(static_cast<int>(heights), min_heights);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sweep_accuracy_rostest");
  return RUN_ALL_TESTS();
}
