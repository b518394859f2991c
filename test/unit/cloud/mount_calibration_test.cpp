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

VehicleGeometry misaligned(const VehicleGeometry& g, double roll_deg, double pitch_deg, double yaw_deg,
                           double z_m = 0.0)
{
  rc::MountCorrection m;
  m.roll_rad = roll_deg * DEG;
  m.pitch_rad = pitch_deg * DEG;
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

rc::MountCalibrationResult calibrate(const std::vector<rc::test::SyntheticScan>& sweep, const VehicleGeometry& model,
                                     const rc::MountCalibrationConfig& config = {})
{
  return rc::calibrateMount(rc::test::toTilted(rc::test::reconstruct(sweep, model)), model, config);
}

struct Case
{
  double noise_m;
};
class MountCalibrationRecovery : public ::testing::TestWithParam<Case>
{};
}  // namespace

// The case on a featureless floor: the misalignment after the tilt makes the yaw visible.
TEST_P(MountCalibrationRecovery, RecoversRoll2YawOnePointFiveAndFlattensTheFloor)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const auto sweep = rc::test::synthesiseSweep(misaligned(nominal, 2.0, 0.0, 1.5), 91, {}, {}, GetParam().noise_m);
  std::vector<rc::test::Hit> hits;
  const auto cloud = rc::test::reconstruct(sweep, nominal, &hits);

  const auto r = rc::calibrateMount(rc::test::toTilted(cloud), nominal, rc::MountCalibrationConfig{});
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.roll_rad / DEG, 2.0, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, 1.5, 0.1);
  EXPECT_NEAR(r.pitch_rad / DEG, 0.0, 0.1);
  EXPECT_NEAR(r.height_error_m, 0.0, 0.002);
  EXPECT_GT(r.inlier_count, 10000u);

  const double before = floorZRms(cloud, hits, nominal, 3.0);
  const auto corrected =
      rc::applyMountCorrection(nominal, rc::composeCorrection(rc::MountCorrection{}, r.correction()));
  std::vector<rc::test::Hit> hits2;
  const auto fixed_cloud = rc::test::reconstruct(sweep, corrected, &hits2);
  const double after = floorZRms(fixed_cloud, hits2, corrected, 3.0);
  EXPECT_GT(before, 0.02);
  EXPECT_LE(after, 0.005);

  // Calibrating again on the corrected robot description finds nothing left to correct.
  const auto again = calibrate(sweep, corrected);
  ASSERT_TRUE(again.success) << again.message;
  EXPECT_NEAR(again.roll_rad / DEG, 0.0, 0.01);
  EXPECT_NEAR(again.pitch_rad / DEG, 0.0, 0.01);
  EXPECT_NEAR(again.yaw_rad / DEG, 0.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(NoiseFreeAndNoisy, MountCalibrationRecovery, ::testing::Values(Case{0.0}, Case{0.005}));

TEST(MountCalibration, MeasuresThePitchOffsetAndTheHeightError)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  // The laser sits 12 mm lower than the URDF says (the floor looks 12 mm too high) and its tilt
  // zero is 0.8 deg off.
  const auto sweep = rc::test::synthesiseSweep(misaligned(nominal, -1.0, 0.8, 0.5, -0.012), 91, {});
  const auto r = calibrate(sweep, nominal);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.height_error_m, 0.012, 0.001);
  EXPECT_NEAR(r.roll_rad / DEG, -1.0, 0.1);
  EXPECT_NEAR(r.pitch_rad / DEG, 0.8, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, 0.5, 0.1);
  EXPECT_NEAR(r.correction().z_offset_m, -0.012, 0.001);
}

TEST(MountCalibration, WallsAheadAndAlongsideDoNotBiasIt)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const auto sweep = rc::test::synthesiseSweep(misaligned(nominal, 2.0, 0.0, -1.5), 91, {{3.0, -4.0, 4.0, 1.0}},
                                               {{1.2, 1.0}, {-1.2, 1.0}});
  const auto r = calibrate(sweep, nominal);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.roll_rad / DEG, 2.0, 0.1);
  EXPECT_NEAR(r.yaw_rad / DEG, -1.5, 0.1);
  EXPECT_NEAR(r.pitch_rad / DEG, 0.0, 0.1);
}

TEST(MountCalibration, FloorSeenOverTooFewTiltAnglesIsUnobservable)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  // Five scans within 0.6 deg: each floor line tilts by a mix of roll and yaw that depends on the
  // depression, and these depressions are too alike to separate the two.
  auto truth = misaligned(nominal, 2.0, 0.0, 1.5);
  truth.tilt_min_rad = -0.40;
  truth.tilt_max_rad = -0.39;
  const auto sweep = rc::test::synthesiseSweep(truth, 5, {}, {}, 0.005);
  rc::MountCalibrationConfig config;
  config.min_floor_points = 100;  // a few scans have fewer returns than a sweep
  const auto r = calibrate(sweep, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("unobservable"), std::string::npos) << r.message;
}

TEST(MountCalibration, BadInputFailsWithAReason)
{
  const auto nominal = vehicleGeometryFromUrdfFile(URDF);
  const rc::MountCalibrationConfig config;

  auto r = rc::calibrateMount({}, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("no valid rays"), std::string::npos) << r.message;

  const double nan = std::nan("");
  r = rc::calibrateMount(
      {{Eigen::Vector3d(nan, 0, 0), 0.0}, {Eigen::Vector3d(1, 0, INFINITY), 0.0}, {Eigen::Vector3d(1, 0, 0), nan}},
      nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("no valid rays"), std::string::npos) << r.message;

  std::vector<rc::TiltedPoint> few;
  for (int i = 0; i < 100; ++i)
    few.push_back({Eigen::Vector3d(1.0 + 0.01 * i, 0.0, 0.0), -0.3});
  r = rc::calibrateMount(few, nominal, config);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("too few floor points"), std::string::npos) << r.message;

  // Rubble: heights vary by +-10 cm over the whole area.
  std::vector<rc::TiltedPoint> rubble;
  for (double x = 0.6; x < 3.0; x += 0.02)
    for (double y = -1.5; y < 1.5; y += 0.02)
      rubble.push_back({Eigen::Vector3d(x, y, 0.1 * std::sin(4.0 * x) * std::cos(4.0 * y)), -0.3});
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
      bad([](auto& c) { c.floor_band_m = 0.01; }),      bad([](auto& c) { c.min_floor_points = 4; }),
      bad([](auto& c) { c.max_iterations = 0; }),       bad([](auto& c) { c.max_residual_rms_m = std::nan(""); }),
      bad([](auto& c) { c.max_angle_std_rad = 0.0; })};
  for (const auto& c : configs)
    EXPECT_THROW(rc::calibrateMount({}, nominal, c), rover_turn_assist::ConfigError);
  EXPECT_NO_THROW(rc::validate(rc::MountCalibrationConfig{}));
}
