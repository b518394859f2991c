// The cloud library on scans of the simulated laser (rover_turn_assist_sim: scenes, ray casting,
// range errors, noise and mixed pixels), without the emulators or ROS.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "rover_turn_assist/cloud/mount_calibration.h"
#include "rover_turn_assist/cloud/range_calibration.h"
#include "rover_turn_assist/cloud/scan_projection.h"
#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/sim/laser_model.h"
#include "rover_turn_assist/sim/scene.h"
#include "rover_turn_assist/sim/world.h"

namespace rc = rover_turn_assist::cloud;
namespace sim = rover_turn_assist::sim;
using rover_turn_assist::common::VehicleGeometry;

namespace
{
constexpr double DEG = M_PI / 180.0;

VehicleGeometry urdfGeometry()
{
  return rover_turn_assist::common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) +
                                                                "/urdf/outdoor_merlin.urdf");
}

// Raw URG values (steps 0..768) as the driver publishes them: steps 44..725, codes -> NaN.
rc::ScanRays toRays(const sim::UrgRawScan& raw)
{
  rc::ScanRays r;
  r.angle_min_rad = sim::UrgGeometry::angle(sim::UrgGeometry::FIRST_STEP);
  r.angle_increment_rad = 2.0 * M_PI / sim::UrgGeometry::RESOLUTION;
  r.time_increment_s = sim::UrgGeometry::STEP_TIME_S;
  r.range_min_m = 0.02;
  r.range_max_m = 5.6;
  for (int s = sim::UrgGeometry::FIRST_STEP; s <= sim::UrgGeometry::LAST_STEP; ++s)
    r.ranges_m.push_back(raw[s] >= sim::UrgCodes::MIN_RANGE_MM ? raw[s] * 0.001f
                                                               : std::numeric_limits<float>::quiet_NaN());
  return r;
}

std::vector<double> tilts(const VehicleGeometry& g, int n)
{
  std::vector<double> t;
  for (int k = 0; k < n; ++k)
    t.push_back(g.tilt_min_rad + (g.tilt_max_rad - g.tilt_min_rad) * k / (n - 1));
  return t;
}

// The cloud the assembler would publish in the world frame, computed with the model geometry.
// mixed_pixel_min_angle_rad: rays dropped first as the node does (rc::dropMixedPixels), 0 none.
std::vector<rc::SweepPoint> assemble(const std::vector<sim::SweepScan>& sweep, const VehicleGeometry& model,
                                     double mixed_pixel_min_angle_rad = 0.0)
{
  std::vector<rc::SweepPoint> pts;
  for (const auto& sc : sweep)
  {
    rc::ScanPoses poses;
    poses.T_fixed_laser_first = poses.T_fixed_laser_last = sc.T_world_base * model.laserPose(sc.tilt_rad);
    poses.tilt_first_rad = poses.tilt_last_rad = sc.tilt_rad;
    rc::ScanRays rays = toRays(sc.raw);
    rc::dropMixedPixels(rays, mixed_pixel_min_angle_rad);
    rc::projectScan(rays, poses, pts);
  }
  return pts;
}

sim::Scene floorWithWall(double wall_x_m)
{
  sim::Scene s;
  s.name = "floor_with_wall";
  sim::BoxSpec wall;
  wall.name = "wall";
  wall.center_x_m = wall_x_m + 0.025;
  wall.size_x_m = 0.05;
  wall.size_y_m = 8.0;
  wall.size_z_m = 0.5;
  s.boxes.push_back(wall);
  return s;
}

// Largest distance of corridor_turn's wall returns from the walls' inner faces.
struct WallErrors
{
  std::size_t points = 0;
  std::size_t beyond_2cm = 0;
  double rms_m = 0.0;
};
WallErrors corridorWallErrors(const std::vector<rc::SweepPoint>& pts)
{
  WallErrors e;
  double ss = 0.0;
  for (const auto& p : pts)
  {
    if (p.z < 0.03 || p.z > 0.5)
      continue;  // floor returns, or above the walls
    const double d = std::min({std::abs(std::abs(p.y) - 0.65), std::abs(p.x - 3.0)});
    ++e.points;
    ss += d * d;
    if (d > 0.02)
      ++e.beyond_2cm;
  }
  e.rms_m = e.points ? std::sqrt(ss / e.points) : 0.0;
  return e;
}
}  // namespace

TEST(CloudSim, CorridorTurnWallPointsLieWithin2cmOfTheWalls)
{
  const auto g = urdfGeometry();
  const auto world = sim::World::load("corridor_turn", g);
  sim::LaserModelConfig exact;
  exact.range_noise_m = 0.0;
  exact.mixed_pixels = false;
  const auto noise_free =
      corridorWallErrors(assemble(sim::generateSweep(*world, g, world->scene().start_pose, tilts(g, 91), exact), g));
  EXPECT_GT(noise_free.points, 5000u);
  EXPECT_EQ(noise_free.beyond_2cm, 0u);
  EXPECT_LT(noise_free.rms_m, 0.001);  // millimetre quantisation of the raw values

  // The simulator's default range noise (5 mm); mixed pixels off, as they are not wall points.
  sim::LaserModelConfig noisy;
  noisy.mixed_pixels = false;
  const auto e =
      corridorWallErrors(assemble(sim::generateSweep(*world, g, world->scene().start_pose, tilts(g, 91), noisy), g));
  // Gaussian noise has tails: 4 sigma = 2 cm is exceeded by about 6e-5 of the returns.
  EXPECT_GT(e.points, 5000u);
  EXPECT_LE(e.beyond_2cm, e.points / 1000) << "of " << e.points;
  EXPECT_LT(e.rms_m, 0.006);
}

TEST(CloudSim, MountCalibrationRecoversTheSimulatedMisalignmentOnTheFlatFloor)
{
  const auto g = urdfGeometry();
  const auto world = sim::World::load("flat_floor", g);
  sim::LaserModelConfig config;  // default noise and mixed pixels
  config.mount_roll_rad = 2.0 * DEG;
  config.mount_yaw_rad = 1.5 * DEG;
  const auto sweep = sim::generateSweep(*world, g, world->scene().start_pose, tilts(g, 91), config);
  std::vector<rc::TiltedPoint> cloud;
  for (const auto& p : assemble(sweep, g))
    cloud.push_back({Eigen::Vector3d(p.x, p.y, p.z), p.tilt_rad});
  const auto r = rc::calibrateMount(cloud, g, rc::MountCalibrationConfig{});
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.roll_rad / DEG, 2.0, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, 1.5, 0.1);
  EXPECT_NEAR(r.pitch_rad / DEG, 0.0, 0.1);

  const auto corrected = rc::applyMountCorrection(g, rc::composeCorrection(rc::MountCorrection{}, r.correction()));
  auto floorRms = [&](const VehicleGeometry& model) {
    double ss = 0.0;
    std::size_t n = 0;
    for (const auto& p : assemble(sweep, model))
      if (std::hypot(p.x - 0.45, p.y) <= 3.0)
      {
        ss += double(p.z) * p.z;
        ++n;
      }
    EXPECT_GT(n, 10000u);
    return std::sqrt(ss / n);
  };
  EXPECT_GT(floorRms(g), 0.02);
  EXPECT_LE(floorRms(corrected), 0.005);
}

TEST(CloudSim, RangeCalibrationCorrectsAnInjectedLinearErrorTo2mm)
{
  const auto g = urdfGeometry();
  sim::LaserModelConfig config;
  config.range_gain = 1.015;
  config.range_offset_m = -0.012;
  config.mixed_pixels = false;
  // Thesis 3.3.2: a target squarely ahead at known distances, the central two steps of each scan.
  auto measure = [&](std::uint32_t seed, std::vector<rc::RangeSample>& out) {
    config.seed = seed;
    for (double d = 0.3; d <= 3.8 + 1e-9; d += 0.1)
    {
      sim::World world(floorWithWall(0.45 + d), g);
      sim::LaserModel laser(&world, g, config);
      for (int k = 0; k < 50; ++k)
      {
        sim::UrgRawScan raw;
        std::vector<double> truth;
        laser.scan(
            sim::Pose2{}, [](double) { return 0.0; }, 0.0, raw, &truth);
        for (int s : {sim::UrgGeometry::FRONT_STEP, sim::UrgGeometry::FRONT_STEP + 1})
          if (raw[s] >= sim::UrgCodes::MIN_RANGE_MM)
            out.push_back({truth[s], raw[s] * 0.001});
      }
    }
  };
  std::vector<rc::RangeSample> fit_samples, check_samples;
  measure(11, fit_samples);
  measure(12, check_samples);
  const auto c = rc::fitRangeCalibration(fit_samples);
  EXPECT_NEAR(c.gain, 1.0 / 1.015, 1e-3);

  // Mean error per target distance, on measurements the fit has not seen.
  auto worstMeanError = [&](bool corrected) {
    std::map<double, std::pair<double, int>> by_distance;
    for (const auto& s : check_samples)
    {
      auto& acc = by_distance[std::round(s.true_m * 1000.0)];
      acc.first += (corrected ? c.correct(s.measured_m) : s.measured_m) - s.true_m;
      ++acc.second;
    }
    double worst = 0.0;
    for (const auto& [d, acc] : by_distance)
      worst = std::max(worst, std::abs(acc.first / acc.second));
    return worst;
  };
  EXPECT_GT(worstMeanError(false), 0.01);
  EXPECT_LE(worstMeanError(true), 0.002);
}

// Issue 17: mars_yard swept from the start and from beside rock_1 facing the boulder (a pose of
// the 10 m drive in e2e_mars_yard_drive.test), the simulator's default noise and mixed pixels.
// Mixed pixels float in the air beside and behind a rock's rim, where the elevation map made them
// obstacles up to 0.3 m outside the footprint; dropped as the cloud assembler does (10 deg), no
// point within 0.4 m of a rock floats more than 4 cm above the ground outside it (3 cm margin:
// range noise along the rim).
TEST(CloudSim, MixedPixelsBesideTheMarsYardRocksAreDropped)
{
  const auto g = urdfGeometry();
  const auto world = sim::World::load("mars_yard", g);
  const auto floating = [&](const std::vector<rc::SweepPoint>& pts) {
    std::size_t n = 0;
    for (const auto& p : pts)
    {
      bool near = false, outside = true;
      for (const auto& c : world->scene().cylinders)
      {
        const double d = std::hypot(p.x - c.center_x_m, p.y - c.center_y_m) - c.radius_m;
        near |= c.height_m > 0.10 && d < 0.4;
        outside &= d > 0.03;
      }
      n += near && outside && p.z > world->groundHeight(p.x, p.y) + 0.04;
    }
    return n;
  };
  for (const sim::Pose2& pose : {sim::Pose2{0.0, 0.0, 0.0}, sim::Pose2{2.68, -1.40, -111.0 * DEG}})
  {
    const auto sweep = sim::generateSweep(*world, g, pose, tilts(g, 201), sim::LaserModelConfig{});
    EXPECT_GT(floating(assemble(sweep, g)), 20u) << "the scene has mixed pixels (pose " << pose.x_m << ")";
    EXPECT_EQ(floating(assemble(sweep, g, 10.0 * DEG)), 0u) << "pose " << pose.x_m << ", " << pose.y_m;
  }
}
