#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/laser_model.h"
#include "rover_turn_assist/sim/world.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::sim;

namespace
{
common::VehicleGeometry geometry()
{
  return common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
}

LaserModelConfig exact()
{
  LaserModelConfig c;
  c.range_noise_m = 0.0;
  c.mixed_pixels = false;
  return c;
}

Scene floorScene()
{
  Scene s;
  s.source = "test";
  return s;
}

BoxSpec box(double cx, double cy, double sx, double sy, double sz)
{
  BoxSpec b;
  b.center_x_m = cx;
  b.center_y_m = cy;
  b.size_x_m = sx;
  b.size_y_m = sy;
  b.size_z_m = sz;
  return b;
}

std::function<double(double)> constant(double tilt)
{
  return [tilt](double) { return tilt; };
}

// Range of step s to the floor z = 0 for a laser at height h pitched down by `down` (the URDF
// mount has no rotation): direction (cos a cos d, sin a, -cos a sin d).
double floorRange(double h, double down, int step) { return h / (std::cos(UrgGeometry::angle(step)) * std::sin(down)); }
}  // namespace

TEST(LaserModel, StepAngles)
{
  EXPECT_DOUBLE_EQ(UrgGeometry::angle(384), 0.0);
  EXPECT_NEAR(UrgGeometry::angle(640), M_PI / 2, 1e-12);
  EXPECT_NEAR(UrgGeometry::angle(44), -340 * 2 * M_PI / 1024, 1e-12);
}

TEST(LaserModel, FlatFloorMatchesTheAnalyticRanges)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  LaserModel model(&world, g, exact());
  UrgRawScan raw;
  std::vector<double> truth;
  model.scan({0, 0, 0}, constant(-0.5), 0.0, raw, &truth);
  ASSERT_EQ(raw.size(), 769u);
  const double h = g.laserPose(0.0).translation().z();
  for (int s = 0; s <= 768; ++s)
  {
    SCOPED_TRACE(s);
    const double a = std::abs(UrgGeometry::angle(s));
    if (s < UrgGeometry::FIRST_STEP || s > UrgGeometry::LAST_STEP)
    {
      EXPECT_EQ(raw[s], UrgCodes::NOT_MEASURABLE);
    }
    else if (a < 65 * M_PI / 180)
    {
      EXPECT_EQ(raw[s], static_cast<std::uint32_t>(std::round(1000 * floorRange(h, 0.5, s))));
      EXPECT_NEAR(truth[s], floorRange(h, 0.5, s), 1e-9);
    }
    else if (a > 80 * M_PI / 180 && a < 82 * M_PI / 180)
    {
      EXPECT_EQ(raw[s], UrgCodes::OTHERS);  // incidence above 85 deg, range below 5.6 m
    }
    else if (a > 83 * M_PI / 180)
    {
      EXPECT_EQ(raw[s], UrgCodes::NO_RETURN);  // beyond 5.6 m, or looking up and backwards
    }
  }
}

TEST(LaserModel, HorizontalLaserSeesNothing)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  LaserModel model(&world, g, LaserModelConfig());
  UrgRawScan raw;
  model.scan({0, 0, 0}, constant(0.0), 0.0, raw);
  for (int s = UrgGeometry::FIRST_STEP; s <= UrgGeometry::LAST_STEP; ++s)
    EXPECT_EQ(raw[s], UrgCodes::NO_RETURN) << s;
}

TEST(LaserModel, GainOffsetAndMaximumRange)
{
  const auto g = geometry();
  Scene s = floorScene();
  s.boxes.push_back(box(g.laserPose(0).translation().x() + 5.0 + 0.5, 0.0, 1.0, 20.0, 2.0));  // face 5 m ahead
  const World world(s, g);
  LaserModelConfig c = exact();
  c.range_gain = 1.02;
  c.range_offset_m = 0.015;
  LaserModel model(&world, g, c);
  UrgRawScan raw;
  model.scan({0, 0, 0}, constant(0.0), 0.0, raw);
  EXPECT_EQ(raw[384], static_cast<std::uint32_t>(std::round(1000 * (1.02 * 5.0 + 0.015))));
  // 20 steps off the axis the wall is at 5 / cos(a) > 5.6 m / 1.02: no return.
  const double far = 5.0 / std::cos(UrgGeometry::angle(384 + 100));
  ASSERT_GT(1.02 * far, 5.6);
  EXPECT_EQ(raw[384 + 100], UrgCodes::NO_RETURN);
}

TEST(LaserModel, NoiseHasTheConfiguredSpread)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  LaserModelConfig c = exact();
  c.range_noise_m = 0.005;
  c.seed = 7;
  LaserModel model(&world, g, c);
  const double h = g.laserPose(0.0).translation().z();
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int scan = 0; scan < 5; ++scan)
  {
    UrgRawScan raw;
    model.scan({0, 0, 0}, constant(-0.5), 0.0, raw);
    for (int s = 384 - 150; s <= 384 + 150; ++s)
    {
      const double e = raw[s] - 1000 * floorRange(h, 0.5, s);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 1.0);
  EXPECT_GT(sd, 4.0);
  EXPECT_LT(sd, 6.0);
}

TEST(LaserModel, TooCloseIsCodeSixAndALoneReturnIsCodeSeven)
{
  const auto g = geometry();
  const double lx = g.laserPose(0).translation().x();
  Scene s = floorScene();
  s.boxes.push_back(box(lx + 0.01 + 0.05, 3.0, 0.1, 0.1, 1.0));  // 1 cm in front of a rover at y = 3
  CylinderSpec pole;
  pole.center_x_m = lx + 2.0;
  pole.radius_m = 0.004;  // narrower than the 12 mm between neighbouring beams at 2 m
  pole.height_m = 1.0;
  s.cylinders.push_back(pole);
  const World world(s, g);
  LaserModel model(&world, g, exact());
  UrgRawScan raw;
  model.scan({0, 0, 0}, constant(0.0), 0.0, raw);
  EXPECT_EQ(raw[383], UrgCodes::NO_RETURN);
  EXPECT_EQ(raw[385], UrgCodes::NO_RETURN);
  EXPECT_EQ(raw[384], UrgCodes::NEIGHBOURS);  // 1996 mm, but alone between two errors
  model.scan({0, 3.0, 0}, constant(0.0), 0.0, raw);
  EXPECT_EQ(raw[384], UrgCodes::OTHERS);  // 10 mm: below DMIN
}

TEST(LaserModel, MixedPixelAtADepthEdge)
{
  const auto g = geometry();
  const double lx = g.laserPose(0).translation().x();
  Scene s = floorScene();
  // Foreground face 1 m ahead ending 1.5 mm left of the front beam; background wall 3 m ahead.
  s.boxes.push_back(box(lx + 1.05, -0.5 + 0.0015, 0.1, 1.0, 1.0));
  s.boxes.push_back(box(lx + 3.05, 0.0, 0.1, 6.0, 1.0));
  const World world(s, g);
  const auto far = static_cast<std::uint32_t>(std::round(3000 / std::cos(UrgGeometry::angle(385))));
  UrgRawScan raw;
  LaserModel sharp(&world, g, exact());
  sharp.scan({0, 0, 0}, constant(0.0), 0.0, raw);
  EXPECT_EQ(raw[384], 1000u);
  EXPECT_EQ(raw[385], far);
  LaserModelConfig c = exact();
  c.mixed_pixels = true;
  LaserModel mixed(&world, g, c);
  mixed.scan({0, 0, 0}, constant(0.0), 0.0, raw);
  // The beam at step 384 covers both surfaces: a value between them; its neighbours stay pure.
  EXPECT_GT(raw[384], 1100u);
  EXPECT_LT(raw[384], 2900u);
  EXPECT_EQ(raw[385], far);
  EXPECT_EQ(raw[383], static_cast<std::uint32_t>(std::round(1000 / std::cos(UrgGeometry::angle(383)))));
}

namespace
{
// Floor range of a step for a laser pitched down by `down` whose scan plane is turned by R_mount
// after the tilt (the misalignment rides on the bracket).
double misalignedFloorRange(double h, double down, const Eigen::Matrix3d& R_mount, int step)
{
  const double a = UrgGeometry::angle(step);
  const Eigen::Vector3d d =
      Eigen::AngleAxisd(down, Eigen::Vector3d::UnitY()) * R_mount * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
  return h / -d.z();
}
}  // namespace

TEST(LaserModel, MountRollIsAppliedAfterTheTilt)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  const double h = g.laserPose(0.0).translation().z();
  const double roll = 5.0 * M_PI / 180;
  LaserModelConfig c = exact();
  c.mount_roll_rad = roll;
  LaserModel model(&world, g, c);
  UrgRawScan raw;
  model.scan({0, 0, 0}, constant(-0.5), 0.0, raw);
  // The roll turns the scan plane about the laser's own x axis: the front beam stays where it was
  // (a roll before the tilt would have lengthened it by 1 / cos(roll)) ...
  EXPECT_EQ(raw[384], static_cast<std::uint32_t>(std::round(1000 * floorRange(h, 0.5, 384))));
  // ... and the sides are no longer symmetric: the right side (negative angles) hits nearer.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int step : {284, 484})
    EXPECT_EQ(raw[step], static_cast<std::uint32_t>(std::round(1000 * misalignedFloorRange(h, 0.5, R, step)))) << step;
  EXPECT_LT(raw[384 - 100], raw[384 + 100]);
}

TEST(LaserModel, MountYawIsAppliedAfterTheTilt)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  const double h = g.laserPose(0.0).translation().z();
  LaserModelConfig c = exact();
  c.mount_yaw_rad = 5.0 * M_PI / 180;
  LaserModel model(&world, g, c);
  UrgRawScan raw;
  model.scan({0, 0, 0}, constant(-0.5), 0.0, raw);
  // The yaw turns the beams within the tilted scan plane: step s measures what step s + 14.2 would
  // measure without it, so the nearest floor return moves to the right (a yaw before the tilt
  // would leave the ranges symmetric about the front step).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(c.mount_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int step : {300, 370, 384, 450})
    EXPECT_EQ(raw[step], static_cast<std::uint32_t>(std::round(1000 * misalignedFloorRange(h, 0.5, R, step)))) << step;
  EXPECT_LT(raw[384 - 50], raw[384 + 50]);
  const Eigen::Vector3d front = model.laserInBase(-0.5).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(front.y(), front.x()),
              std::atan2(std::sin(c.mount_yaw_rad), std::cos(c.mount_yaw_rad) * std::cos(0.5)), 1e-9);
}

TEST(LaserModel, EachStepUsesTheTiltAtItsOwnTime)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  const double h = g.laserPose(0.0).translation().z();
  LaserModel model(&world, g, exact());
  const double t0 = 10.0;
  const double t_switch = t0 + 300.5 * UrgGeometry::STEP_TIME_S;
  UrgRawScan raw;
  model.scan(
      {0, 0, 0}, [&](double t) { return t < t_switch ? -0.5 : -0.3; }, t0, raw);
  EXPECT_EQ(raw[300], static_cast<std::uint32_t>(std::round(1000 * floorRange(h, 0.5, 300))));
  EXPECT_EQ(raw[301], static_cast<std::uint32_t>(std::round(1000 * floorRange(h, 0.3, 301))));
}

TEST(LaserModel, InvalidConfigIsRejected)
{
  const auto g = geometry();
  const World world(floorScene(), g);
  LaserModelConfig c;
  c.range_noise_m = -0.1;
  EXPECT_THROW(LaserModel(&world, g, c), ConfigError);
  c = LaserModelConfig();
  c.range_gain = 0.0;
  EXPECT_THROW(LaserModel(&world, g, c), ConfigError);
  c = LaserModelConfig();
  c.mount_yaw_rad = NAN;
  EXPECT_THROW(LaserModel(&world, g, c), ConfigError);
}

TEST(Sweep, StopAndScanSweepOnTheFlatFloor)
{
  const auto g = geometry();
  const auto world = World::load("flat_floor", g);
  const std::vector<double> tilts = {-0.6, -0.4, -0.2};
  const auto sweep = generateSweep(*world, g, {0, 0, 0}, tilts, exact());
  ASSERT_EQ(sweep.size(), 3u);
  for (std::size_t i = 0; i < tilts.size(); ++i)
  {
    EXPECT_EQ(sweep[i].tilt_rad, tilts[i]);
    EXPECT_TRUE(sweep[i].T_world_laser.isApprox(g.laserPose(tilts[i]), 1e-12));
    EXPECT_TRUE(sweep[i].T_world_base.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
    EXPECT_EQ(sweep[i].raw[384], static_cast<std::uint32_t>(std::round(1000 * 0.35 / std::sin(-tilts[i]))));
  }
}

TEST(Sweep, MarsYardPointsLieOnOrAboveTheGround)
{
  const auto g = geometry();
  const auto world = World::load("mars_yard", g);
  std::vector<double> tilts;
  for (double t = g.tilt_min_rad; t <= 0.0; t += 0.1)
    tilts.push_back(t);
  const Pose2 pose{0.5, -0.5, 0.3};
  const auto sweep = generateSweep(*world, g, pose, tilts, exact());
  int valid = 0;
  for (const auto& scan : sweep)
    for (int s = UrgGeometry::FIRST_STEP; s <= UrgGeometry::LAST_STEP; ++s)
    {
      if (scan.raw[s] < UrgCodes::MIN_RANGE_MM)
        continue;
      ++valid;
      const double r = scan.raw[s] / 1000.0, a = UrgGeometry::angle(s);
      const Eigen::Vector3d p = scan.T_world_laser * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      // mm rounding moves a point by at most 0.5 mm along the beam, which may carry a grazing
      // ground return just past the edge of an object's footprint: the lowest support within 1 mm.
      double support = world->supportHeight(p.x(), p.y());
      for (double dx : {-0.001, 0.0, 0.001})
        for (double dy : {-0.001, 0.0, 0.001})
          support = std::min(support, world->supportHeight(p.x() + dx, p.y() + dy));
      ASSERT_GE(p.z(), support - 0.002) << s << " at " << p.transpose();
    }
  EXPECT_GT(valid, 2000);
}
