// Known ground after one sweep by distance from the laser (issue 16): rover_sim's laser model
// (noise, error codes, grazing incidence, per-step tilt) on flat_floor, stop-and-scan and
// continuous nodding, through the whole mapper with the default chain and thresholds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/mapper.h"
#include "rover_turn_assist/elevation/shadow.h"
#include "rover_turn_assist/sim/laser_model.h"
#include "rover_turn_assist/sim/world.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
const std::string SRC = RTA_SOURCE_DIR;
constexpr double DEG = M_PI / 180.0;
constexpr double SCAN_PERIOD_S = 0.1;  // URG-04LX at 600 rpm

struct Coverage
{
  double band[3] = {0, 0, 0};  // known fraction of the traversability cells, 0.5-1, 1-2, 2-3 m
  std::size_t points[3] = {0, 0, 0};
  Mapper::Output out;
};

/// One sweep from tilt_min to tilt_max: stop_and_scan holds each tilt for a whole scan; continuous
/// moves the tilt at step_rad per scan period while the sensor streams (every step at its own tilt).
/// The 8 m map is centred map_ahead_m ahead of the rover (along x).
Coverage sweepCoverage(const std::string& scene, const sim::Pose2& pose, double step_rad, bool continuous,
                       double map_ahead_m = 0.0)
{
  const auto vehicle = common::vehicleGeometryFromUrdfFile(SRC + "/urdf/outdoor_merlin.urdf");
  const auto world = sim::World::load(scene, vehicle);
  sim::LaserModelConfig lc;
  sim::LaserModel model(world.get(), vehicle, lc);
  std::vector<Point3f> pts;
  const double t_total = (vehicle.tilt_max_rad - vehicle.tilt_min_rad) / step_rad * SCAN_PERIOD_S;
  const int scans = static_cast<int>(std::floor(t_total / SCAN_PERIOD_S + 1e-9)) + 1;
  const double rate = step_rad / SCAN_PERIOD_S;
  for (int k = 0; k < scans; ++k)
  {
    const double t0 = k * SCAN_PERIOD_S;
    std::function<double(double)> tilt_at;
    if (continuous)
      tilt_at = [&](double t) { return std::min(vehicle.tilt_max_rad, vehicle.tilt_min_rad + rate * t); };
    else
    {
      const double tilt = std::min(vehicle.tilt_max_rad, vehicle.tilt_min_rad + k * step_rad);
      tilt_at = [tilt](double) { return tilt; };
    }
    sim::UrgRawScan raw;
    model.scan(pose, tilt_at, t0, raw);
    for (int s = sim::UrgGeometry::FIRST_STEP; s <= sim::UrgGeometry::LAST_STEP; ++s)
    {
      if (raw[s] < sim::UrgCodes::MIN_RANGE_MM || raw[s] > sim::UrgCodes::MAX_RANGE_MM)
        continue;
      const double r = raw[s] * 1e-3, a = sim::UrgGeometry::angle(s);
      const Eigen::Vector3d p = model.laserInWorld(pose, tilt_at(t0 + s * sim::UrgGeometry::STEP_TIME_S)) *
                                Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      pts.push_back(Point3f{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
    }
  }
  MapperConfig config = loadMapperConfigFile(SRC + "/config/outdoor_merlin.yaml", vehicle);
  Mapper mapper(config, FilterChain(loadFilterChainFile(SRC + "/config/elevation_filters.yaml")),
                pose.x_m + map_ahead_m, pose.y_m);
  mapper.integrate(pts);
  Coverage c;
  // From the laser origin as the node takes it: fill_gaps and the shadow stage see the shadows.
  c.out = mapper.compute("odom", std::nullopt, boundingLaserOrigin(vehicle, world->baseTransform(pose)));
  const Eigen::Vector3d laser = model.laserInWorld(pose, 0.0).translation();
  const auto& grid = c.out.traversability;
  const GridGeometry& g = c.out.map.geometry();
  const double lo[3] = {0.5, 1.0, 2.0}, hi[3] = {1.0, 2.0, 3.0};
  int known[3] = {0, 0, 0}, total[3] = {0, 0, 0};
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double dx = g.cellCenterX(cx) - laser.x(), dy = g.cellCenterY(cy) - laser.y();
      const double d = std::hypot(dx, dy);
      const double bearing = std::remainder(std::atan2(dy, dx) - pose.yaw_rad, 2 * M_PI);
      if (std::fabs(bearing) > 60 * DEG)
        continue;
      for (int b = 0; b < 3; ++b)
        if (d >= lo[b] && d < hi[b])
        {
          ++total[b];
          known[b] += grid.data[static_cast<std::size_t>(cy) * g.width + cx] != common::OccupancyGrid::UNKNOWN;
        }
    }
  for (const Point3f& p : pts)
  {
    const double d = std::hypot(p.x - laser.x(), p.y - laser.y());
    for (int b = 0; b < 3; ++b)
      c.points[b] += d >= lo[b] && d < hi[b];
  }
  for (int b = 0; b < 3; ++b)
    c.band[b] = total[b] > 0 ? static_cast<double>(known[b]) / total[b] : 0.0;
  return c;
}

void print(const char* what, const Coverage& c)
{
  std::printf("%-28s known 0.5-1 m %5.1f %%, 1-2 m %5.1f %%, 2-3 m %5.1f %%  (points %zu, %zu, %zu)\n", what,
              100 * c.band[0], 100 * c.band[1], 100 * c.band[2], c.points[0], c.points[1], c.points[2]);
}
}  // namespace

// The default sweep (continuous, 0.25 deg per scan, 200 scans in 20 s) sees and fills the ground
// out to 3 m (measured 91.8 / 100 / 99.7 %; 0.5-1 m is capped by the blind zone of the lowest
// tilt at the band's +-60 deg edges); 1 deg lines lie too far apart beyond 1.6 m for fill_gaps
// (0.15 m) in either mode (91 / 89-91 / 25-27 %).
TEST(Coverage, DefaultSweepKnowsNinetyPercentOfTheGroundInEveryBandOutToThreeMetres)
{
  const Coverage fine = sweepCoverage("flat_floor", {0, 0, 0}, 0.25 * DEG, true);
  print("continuous 0.25 deg", fine);
  for (int b = 0; b < 3; ++b)
    EXPECT_GE(fine.band[b], 0.90) << "band " << b;
  const Coverage quick = sweepCoverage("flat_floor", {0, 0, 0}, 1 * DEG, true);
  const Coverage stop = sweepCoverage("flat_floor", {0, 0, 0}, 1 * DEG, false);
  print("continuous 1 deg", quick);
  print("stop_and_scan 1 deg", stop);
  // The same spacing gives the same coverage whether the servo stops or not.
  for (int b = 0; b < 3; ++b)
    EXPECT_NEAR(quick.band[b], stop.band[b], 0.05) << "band " << b;
  EXPECT_LT(stop.band[2], 0.6) << "1 deg lines lie 16-40 cm apart at 2-3 m: not all of it can be filled";
}

// Filling between scan lines must not hide a 10 cm cube 2.5 m away: lines every 8 cm on the floor
// (11 cm on its top) hit its top and face; fill_gaps leaves the top between them unknown (an
// obstacle to the planner) and every cell of the top a line hit is lethal. (Measured: 3 of its 36
// inner cells hit, all lethal, the others unknown; before fill_gaps refused edges it filled the
// top, 28 lethal.)
TEST(Coverage, FillingKeepsATenCentimetreCubeAtTwoAndAHalfMetresLethal)
{
  const Coverage c = sweepCoverage(SRC + "/test/data/scenes/box_at_2_5m.yaml", {0, 0, 0}, 0.25 * DEG, true);
  const auto& grid = c.out.traversability;
  const GridGeometry& g = c.out.map.geometry();
  const auto& count = c.out.map.layer(layer::COUNT);
  int inside = 0, measured = 0, lethal = 0, free = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      if (std::fabs(x - 2.95) > 0.03 || std::fabs(y - 0.3) > 0.03)
        continue;  // 2 cm inside the cube's faces
      ++inside;
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      const std::int8_t v = grid.data[i];
      measured += count[i] > 0.0f;
      lethal += count[i] > 0.0f && v == common::OccupancyGrid::LETHAL;
      free += v != common::OccupancyGrid::LETHAL && v != common::OccupancyGrid::UNKNOWN;
    }
  ASSERT_GT(inside, 0);
  std::printf("cube: %d inner cells, %d measured, %d of them lethal, %d free\n", inside, measured, lethal, free);
  EXPECT_EQ(free, 0) << free << " of " << inside << " cells of the cube free";
  ASSERT_GT(measured, 0) << "no line hit the cube's top";
  EXPECT_EQ(lethal, measured) << "cells of the cube's top the lines hit";
}

// Around the same cube nothing is interpolated where filling would invent ground: not its top (a
// line or two hit it, beside its edges), not its shadow (the cells the cube hides from the laser,
// by rover_sim's ray caster), not the ramp a gap from its top or face down to the floor would
// make (the ring 3 cm around its footprint, outside the shadow). The map reaches 1.5 m beyond
// the shadow's end (3.6 m from the laser): a shadow that runs off the map is not found.
TEST(Coverage, FillingInterpolatesNeitherTheCubesTopNorItsShadowNorARamp)
{
  const std::string scene = SRC + "/test/data/scenes/box_at_2_5m.yaml";
  const Coverage c = sweepCoverage(scene, {0, 0, 0}, 0.25 * DEG, true, 1.5);
  const auto vehicle = common::vehicleGeometryFromUrdfFile(SRC + "/urdf/outdoor_merlin.urdf");
  const auto world = sim::World::load(scene, vehicle);
  const Eigen::Vector3d laser = boundingLaserOrigin(vehicle, world->baseTransform({0, 0, 0}));
  const auto& k = c.out.map.layer(layer::KNOWLEDGE);
  const GridGeometry& g = c.out.map.geometry();
  const char* names[3] = {"top", "shadow", "ramp"};
  int cells[3] = {0, 0, 0}, interpolated[3] = {0, 0, 0}, measured[3] = {0, 0, 0};
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const double x = g.cellCenterX(cx), y = g.cellCenterY(cy);
      if (x < 2.85 || x > 4.0 || std::fabs(y - 0.3) > 0.4)
        continue;
      const double out = std::max(std::fabs(x - 2.95), std::fabs(y - 0.3)) - 0.05;  // outside the footprint [m]
      const Eigen::Vector3d ground(x, y, 0.0);
      double incidence;
      const double hit = world->castRay(laser, ground - laser, 10.0, incidence);
      const bool hidden = out > 0.0 && hit < (ground - laser).norm() - 0.01;
      const int what = out <= 0.0 ? 0 : hidden ? 1 : out <= 0.03 ? 2 : -1;
      if (what < 0)
        continue;
      const float v = k[static_cast<std::size_t>(cy) * g.width + cx];
      ++cells[what];
      interpolated[what] += v == static_cast<float>(Knowledge::INTERPOLATED);
      measured[what] += v == static_cast<float>(Knowledge::MEASURED);
    }
  for (int w = 0; w < 3; ++w)
  {
    std::printf("cube %-6s %4d cells, %4d measured, %d interpolated\n", names[w], cells[w], measured[w],
                interpolated[w]);
    ASSERT_GT(cells[w], 0) << names[w];
    EXPECT_EQ(interpolated[w], 0) << names[w];
  }
  EXPECT_GT(measured[0], 0) << "the lines hit the top";
}

// The knowledge layer tells measured from interpolated cells, and marks the ground between 1 deg
// lines that fill_gaps could not bridge as between lines, not as never seen.
TEST(Coverage, KnowledgeLayerSeparatesMeasuredInterpolatedAndBetweenLines)
{
  const Coverage stop = sweepCoverage("flat_floor", {0, 0, 0}, 1 * DEG, false);
  const auto& k = stop.out.map.layer(layer::KNOWLEDGE);
  const auto& count = stop.out.map.layer(layer::COUNT);
  const GridGeometry& g = stop.out.map.geometry();
  int measured = 0, interpolated = 0, between = 0, mismatched = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
    {
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      const double x = g.cellCenterX(cx) - 0.45, y = g.cellCenterY(cy);
      measured += k[i] == static_cast<float>(Knowledge::MEASURED);
      interpolated += k[i] == static_cast<float>(Knowledge::INTERPOLATED);
      mismatched += (k[i] == static_cast<float>(Knowledge::MEASURED)) != (count[i] > 0);
      if (x > 2.0 && x < 2.5 && std::fabs(y) < 0.5)
        between += k[i] == static_cast<float>(Knowledge::BETWEEN_LINES);
    }
  EXPECT_GT(measured, 1000);
  EXPECT_GT(interpolated, measured) << "most 1 cm cells between lines are filled near the rover";
  EXPECT_EQ(mismatched, 0);
  EXPECT_GT(between, 0.5 * 50 * 100) << "2-2.5 m ahead: lines 20-30 cm apart, beyond fill_gaps' 15 cm";
}

// Box tops after one sweep from the start at the same spacing, the servo stopped per scan and
// moving throughout: the same error against the true top (every ray projected at its own tilt).
// From 0.35 m up only the sill's top (8 cm high, 1.4 m away) is seen well from the start
// (measured: 0.4 mm stopping, 0.3 mm moving); the taller boxes' tops hardly at all.
TEST(Coverage, ContinuousBoxTopsAsAccurateAsStopAndScan)
{
  const auto vehicle = common::vehicleGeometryFromUrdfFile(SRC + "/urdf/outdoor_merlin.urdf");
  const auto world = sim::World::load("box_field", vehicle);
  std::map<std::string, double> median[2];
  for (const bool continuous : {false, true})
  {
    const Coverage c = sweepCoverage("box_field", {0, 0, 0}, 0.25 * DEG, continuous);
    const auto& f = c.out.map.layer(layer::FILTERED);
    const GridGeometry& g = c.out.map.geometry();
    for (const auto& box : world->scene().boxes)
    {
      const double top = box.z_base_m + box.size_z_m;
      const double cb = std::cos(box.yaw_rad), sb = std::sin(box.yaw_rad);
      std::vector<double> err;
      for (int cy = 0; cy < g.height; ++cy)
        for (int cx = 0; cx < g.width; ++cx)
        {
          const double dx = g.cellCenterX(cx) - box.center_x_m, dy = g.cellCenterY(cy) - box.center_y_m;
          const double lx = cb * dx + sb * dy, ly = -sb * dx + cb * dy;
          if (std::fabs(lx) > box.size_x_m / 2 - 0.02 || std::fabs(ly) > box.size_y_m / 2 - 0.02)
            continue;
          const float h = f[static_cast<std::size_t>(cy) * g.width + cx];
          if (std::isfinite(h))
            err.push_back(std::fabs(h - top));
        }
      if (err.size() < 100)
        continue;  // the top is hardly seen from the start (block_a: 30 grazing cells)
      std::sort(err.begin(), err.end());
      median[continuous][box.name] = err[err.size() / 2];
      std::printf("%-13s %-8s: %3zu top cells, median error %.4f m\n", continuous ? "continuous" : "stop_and_scan",
                  box.name.c_str(), err.size(), err[err.size() / 2]);
    }
  }
  ASSERT_FALSE(median[0].empty());
  for (const auto& [name, stop] : median[0])
  {
    ASSERT_TRUE(median[1].count(name)) << name << ": top seen stopping but not moving";
    EXPECT_LE(stop, 0.01) << name;
    EXPECT_LE(median[1][name], 0.01) << name;
    EXPECT_LE(median[1][name], stop + 0.002) << name;
  }
}
