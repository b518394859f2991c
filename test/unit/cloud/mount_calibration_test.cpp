#include "rover_turn_assist/cloud/mount_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/errors.h"
#include "synthetic_sweep.h"

namespace rc = rover_turn_assist::cloud;
using rover_turn_assist::common::VehicleGeometry;
using rover_turn_assist::common::vehicleGeometryFromUrdfFile;

namespace
{
const std::string URDF = std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf";
constexpr double DEG = M_PI / 180.0;
const std::vector<rc::test::Wall> WALL_AHEAD{{3.0, -4.0, 4.0, 1.0}};

VehicleGeometry misaligned(const VehicleGeometry& g, double roll_deg, double yaw_deg, double z_m = 0.0)
{
  rc::MountCorrection m;
  m.roll_rad = roll_deg * DEG;
  m.yaw_rad = yaw_deg * DEG;
  m.z_offset_m = z_m;
  return rc::applyMountCorrection(g, m);
}

// RMS of the floor points' z within max_range_m (horizontally) of the laser.
double floorZRms(const std::vector<rc::SweepPoint>& pts, const std::vector<rc::test::Hit>& hits,
                 const VehicleGeometry& g, double max_range_m)
{
  const Eigen::Vector3d laser = g.laserPose(0.0).translation();
  double ss = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (hits[i] == rc::test::Hit::Floor && std::hypot(pts[i].x - laser.x(), pts[i].y - laser.y()) <= max_range_m)
    {
      ss += double(pts[i].z) * pts[i].z;
      ++n;
    }
  EXPECT_GT(n, 1000u);
  return std::sqrt(ss / n);
}

struct Case
{
  double noise_m;
};
class MountCalibrationRecovery : public ::testing::TestWithParam<Case>
{
};
}  // namespace

TEST_P(MountCalibrationRecovery, RecoversRoll2YawOnePointFiveAndFlattensTheFloor)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const auto truth = misaligned(nominal, 2.0, 1.5);
  const auto sweep = rc::test::synthesiseSweep(truth, 91, WALL_AHEAD, {}, GetParam().noise_m);
  std::vector<rc::test::Hit> hits;
  const auto cloud = rc::test::reconstruct(sweep, nominal, &hits);

  const auto r = rc::calibrateMount(rc::test::toEigen(cloud), nominal, rc::MountCalibrationConfig{});
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.roll_rad / DEG, 2.0, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, 1.5, 0.1);
  EXPECT_NEAR(r.height_error_m, 0.0, 0.002);
  EXPECT_NEAR(r.pitch_rad / DEG, 0.0, 0.1);
  EXPECT_GT(r.inlier_count, 10000u);

  const double before = floorZRms(cloud, hits, nominal, 3.0);
  const auto correction = rc::composeCorrection(rc::MountCorrection{}, r.roll_rad, r.yaw_rad, r.height_error_m);
  const auto corrected = rc::applyMountCorrection(nominal, correction);
  std::vector<rc::test::Hit> hits2;
  const auto fixed_cloud = rc::test::reconstruct(sweep, corrected, &hits2);
  const double after = floorZRms(fixed_cloud, hits2, corrected, 3.0);
  EXPECT_GT(before, 0.02);
  EXPECT_LE(after, 0.005);
}

INSTANTIATE_TEST_SUITE_P(NoiseFreeAndNoisy, MountCalibrationRecovery, ::testing::Values(Case{0.0}, Case{0.005}));

TEST(MountCalibration, MeasuresTheHeightError)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  // The laser really sits 12 mm lower than the URDF says: the floor looks 12 mm too high.
  const auto sweep = rc::test::synthesiseSweep(misaligned(nominal, -1.0, 0.5, -0.012), 91, WALL_AHEAD);
  const auto r = rc::calibrateMount(rc::test::toEigen(rc::test::reconstruct(sweep, nominal)), nominal,
                                    rc::MountCalibrationConfig{});
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.height_error_m, 0.012, 0.001);
  EXPECT_NEAR(r.roll_rad / DEG, -1.0, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, 0.5, 0.1);
  EXPECT_NEAR(rc::composeCorrection(rc::MountCorrection{}, r.roll_rad, r.yaw_rad, r.height_error_m).z_offset_m,
              -0.012, 0.001);
}

TEST(MountCalibration, CorridorSideWallsDoNotBiasTheYaw)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const auto sweep =
      rc::test::synthesiseSweep(misaligned(nominal, 2.0, -1.5), 91, WALL_AHEAD, {{1.2, 1.0}, {-1.2, 1.0}});
  const auto r = rc::calibrateMount(rc::test::toEigen(rc::test::reconstruct(sweep, nominal)), nominal,
                                    rc::MountCalibrationConfig{});
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.roll_rad / DEG, 2.0, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, -1.5, 0.1);
}

TEST(MountCalibration, YawNeedsAnEdgeAhead)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const auto sweep = rc::test::synthesiseSweep(misaligned(nominal, 2.0, 1.5), 91, {});
  const auto cloud = rc::test::toEigen(rc::test::reconstruct(sweep, nominal));
  auto r = rc::calibrateMount(cloud, nominal, rc::MountCalibrationConfig{});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("unobservable"), std::string::npos) << r.message;
  rc::MountCalibrationConfig roll_only;
  roll_only.estimate_yaw = false;
  r = rc::calibrateMount(cloud, nominal, roll_only);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.roll_rad / DEG, 2.0, 0.1);
  EXPECT_EQ(r.yaw_rad, 0.0);
}

TEST(MountCalibration, BadInputFailsWithAReason)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const rc::MountCalibrationConfig config;

  auto r = rc::calibrateMount({}, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("no valid rays"), std::string::npos) << r.message;

  const double nan = std::nan("");
  r = rc::calibrateMount({Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(1, 0, INFINITY)}, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("no valid rays"), std::string::npos) << r.message;

  std::vector<Eigen::Vector3d> few;
  for (int i = 0; i < 100; ++i)
    few.emplace_back(1.0 + 0.01 * i, 0.0, 0.0);
  r = rc::calibrateMount(few, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("too few floor points"), std::string::npos) << r.message;

  // Rubble: heights vary by +-10 cm over the whole area.
  std::vector<Eigen::Vector3d> rubble;
  for (double x = 0.6; x < 3.0; x += 0.02)
    for (double y = -1.5; y < 1.5; y += 0.02)
      rubble.emplace_back(x, y, 0.1 * std::sin(4.0 * x) * std::cos(4.0 * y));
  r = rc::calibrateMount(rubble, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("not planar"), std::string::npos) << r.message;
}

TEST(MountCalibration, RejectsInvalidConfigurations)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  auto bad = [](auto edit) {
    rc::MountCalibrationConfig c;
    edit(c);
    return c;
  };
  const std::vector<rc::MountCalibrationConfig> configs{
      bad([](auto& c) { c.max_range_m = 0.0; }),        bad([](auto& c) { c.floor_threshold_m = -1.0; }),
      bad([](auto& c) { c.max_floor_tilt_rad = 2.0; }), bad([](auto& c) { c.min_floor_fraction = 1.5; }),
      bad([](auto& c) { c.edge_min_height_m = 0.6; }),  bad([](auto& c) { c.min_floor_points = 2; }),
      bad([](auto& c) { c.max_iterations = 0; }),        bad([](auto& c) { c.max_residual_rms_m = std::nan(""); })};
  for (const auto& c : configs)
    EXPECT_THROW(rc::calibrateMount({}, nominal, c), rover_turn_assist::ConfigError);
  EXPECT_NO_THROW(rc::validate(rc::MountCalibrationConfig{}));
}
