#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "path_invariants.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/reeds_shepp.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

using namespace rover_turn_assist::maneuvers;

TEST(Path, WrapAngleIsInHalfOpenInterval)
{
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(wrapAngle(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.2), -0.2, 1e-15);
}

TEST(Path, IntegrateStraightAndArcInClosedForm)
{
  const Pose2 s{1.0, 2.0, 0.5};
  const Pose2 a = integrate(s, 0.0, -2.0);
  EXPECT_NEAR(a.x_m, 1.0 - 2.0 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(a.y_m, 2.0 - 2.0 * std::sin(0.5), 1e-12);
  // Quarter circle of radius 2 to the left, forward: centre at s + 2 * normal.
  const Pose2 b = integrate({0, 0, 0}, 0.5, M_PI);
  EXPECT_NEAR(b.x_m, 2.0, 1e-12);
  EXPECT_NEAR(b.y_m, 2.0, 1e-12);
  EXPECT_NEAR(b.yaw_rad, M_PI / 2, 1e-12);
  // Reverse with left steering turns clockwise.
  const Pose2 c = integrate({0, 0, 0}, 0.5, -M_PI);
  EXPECT_NEAR(c.x_m, -2.0, 1e-12);
  EXPECT_NEAR(c.y_m, 2.0, 1e-12);
  EXPECT_NEAR(c.yaw_rad, -M_PI / 2, 1e-12);
  // A full circle comes back.
  const Pose2 d = integrate(s, 1.0 / 0.83, 2 * M_PI * 0.83);
  EXPECT_NEAR(d.x_m, s.x_m, 1e-12);
  EXPECT_NEAR(d.y_m, s.y_m, 1e-12);
}

TEST(Path, BuilderMergesEqualPrimitivesAndDropsEmptyOnes)
{
  PathBuilder b({0, 0, 0}, 0.4);
  b.drive(0.0, 1.0).drive(0.0, 0.5).drive(1.0, 0.0).drive(1.0, -0.3).drive(1.0, -0.2).drive(0.0, 1.0);
  const Path& p = b.path();
  ASSERT_EQ(p.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(p.segments[0].length_m, 1.5);
  EXPECT_EQ(p.segments[1].type, SegmentType::Arc);
  EXPECT_EQ(p.segments[1].direction, -1);
  EXPECT_NEAR(p.segments[1].length_m, 0.5, 1e-15);
  EXPECT_NEAR(p.segments[1].steering_rad, std::atan(0.4), 1e-15);
  EXPECT_EQ(p.cusps(), 2);
  EXPECT_NEAR(p.lengthM(), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.maxAbsCurvature1pm(), 1.0);
}

TEST(Path, SamplesAreDenseAndIncludeSegmentEnds)
{
  PathBuilder b({0, 0, 0}, 0.4);
  b.drive(1.2, 1.0).drive(0.0, -0.77);
  const auto samples = samplePath(b.path(), 0.02);
  for (std::size_t i = 1; i < samples.size(); ++i)
    EXPECT_LE(std::hypot(samples[i].pose.x_m - samples[i - 1].pose.x_m, samples[i].pose.y_m - samples[i - 1].pose.y_m),
              0.02 + 1e-12);
  EXPECT_NEAR(samples.back().pose.x_m, b.pose().x_m, 1e-12);
  EXPECT_EQ(samples.back().direction, -1);
  EXPECT_EQ(samples.front().direction, 1);
  EXPECT_THROW(samplePath(b.path(), 0.0), std::invalid_argument);
}

TEST(VehicleModel, FromUrdfAndConfig)
{
  const VehicleModel v = rover_turn_assist::maneuvers::test::roverModel();
  EXPECT_NEAR(v.min_radius_m, v.wheelbase_m / std::tan(v.max_steering_rad), 1e-12);
  EXPECT_GT(v.footprint_max_x_m, v.footprint_min_x_m);
  EXPECT_NEAR(std::atan(v.wheelbase_m * v.maxCurvature1pm()), v.max_steering_rad, 1e-12);
}

TEST(VehicleModel, RejectsBadLimits)
{
  VehicleLimits l;
  l.maneuver_speed_mps = 0.0;
  EXPECT_THROW(validate(l), rover_turn_assist::ConfigError);
  l = {};
  l.cusp_penalty_m = -1.0;
  EXPECT_THROW(validate(l), rover_turn_assist::ConfigError);
  EXPECT_THROW(loadVehicleLimits("/nonexistent/vehicle.yaml"), rover_turn_assist::ConfigError);
  rover_turn_assist::common::VehicleGeometry g;
  EXPECT_THROW(makeVehicleModel(g, VehicleLimits{}), rover_turn_assist::ConfigError);
}

// Found by vehicle_limits_fuzz: a document that is not a map of sections must be a ConfigError,
// not a yaml-cpp exception (a scalar document leaked YAML::BadSubscript).
TEST(VehicleModel, NonMapVehicleFilesAreConfigErrors)
{
  const std::string path = "/tmp/vehicle_limits_test_" + std::to_string(getpid()) + ".yaml";
  for (const char* text :
       {"customiser\n", "- customiser\n", "customiser: [1]\n", "customiser: {cusp_penalty_m: [1]}\n"})
  {
    std::ofstream(path) << text;
    EXPECT_THROW(loadVehicleLimits(path), rover_turn_assist::ConfigError) << text;
  }
  std::ofstream(path) << "";
  EXPECT_EQ(loadVehicleLimits(path).cusp_penalty_m, VehicleLimits{}.cusp_penalty_m);
  std::remove(path.c_str());
}

TEST(ReedsShepp, SegmentsEndAtTheTargetWithOmplsLength)
{
  const VehicleModel v = rover_turn_assist::maneuvers::test::roverModel();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-3.0, 3.0), yaw(-M_PI, M_PI);
  for (int i = 0; i < 500; ++i)
  {
    const Pose2 a{xy(rng), xy(rng), yaw(rng)}, b{xy(rng), xy(rng), yaw(rng)};
    const Path p = reedsSheppPath(v, a, b, v.min_radius_m);
    const Pose2 e = p.empty() ? a : p.endPose();
    ASSERT_NEAR(e.x_m, b.x_m, 1e-6);
    ASSERT_NEAR(e.y_m, b.y_m, 1e-6);
    ASSERT_NEAR(wrapAngle(e.yaw_rad - b.yaw_rad), 0.0, 1e-6);
    ASSERT_NEAR(p.lengthM(), reedsSheppDistance(a, b, v.min_radius_m), 1e-9);
    ASSERT_LE(p.cusps(), 2);  // an optimal RS path has at most 2 cusps
    ASSERT_LE(p.maxAbsCurvature1pm(), v.maxCurvature1pm() * (1 + 1e-12));
  }
  EXPECT_THROW(reedsSheppPath(v, {}, {1, 0, 0}, 0.5 * v.min_radius_m), std::invalid_argument);
}
