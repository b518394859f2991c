#include "rover_turn_assist/cloud/scan_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/errors.h"
#include "synthetic_sweep.h"

namespace rc = rover_turn_assist::cloud;
using rover_turn_assist::common::vehicleGeometryFromUrdfFile;

namespace
{
const std::string URDF = std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf";
}

TEST(ScanProjection, StationaryScanMatchesTheClosedFormForEveryRay)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  const auto model = rc::tiltUnitModel(g);
  const auto sweep = rc::test::synthesiseSweep(g, 91, {{3.0, -2.0, 2.0, 1.0}});
  std::size_t checked = 0;
  for (const auto& sc : sweep)
  {
    rc::ScanPoses poses;
    poses.T_fixed_laser_first = poses.T_fixed_laser_last = g.laserPose(sc.tilt_rad);
    poses.tilt_first_rad = poses.tilt_last_rad = sc.tilt_rad;
    std::vector<rc::SweepPoint> pts;
    rc::projectScan(sc.rays, poses, pts);
    std::size_t k = 0;
    for (std::size_t i = 0; i < sc.rays.ranges_m.size(); ++i)
    {
      if (!std::isfinite(sc.rays.ranges_m[i]))
        continue;
      const Eigen::Vector3d expected = rc::closedFormPoint(
          model, sc.rays.ranges_m[i], sc.rays.angle_min_rad + i * sc.rays.angle_increment_rad, sc.tilt_rad);
      ASSERT_LT(k, pts.size());
      EXPECT_LT((Eigen::Vector3d(pts[k].x, pts[k].y, pts[k].z) - expected).norm(), 1e-5);  // float storage
      EXPECT_FLOAT_EQ(pts[k].tilt_rad, static_cast<float>(sc.tilt_rad));
      EXPECT_NEAR(pts[k].time_offset_s, i * sc.rays.time_increment_s, 1e-7);
      ++k;
      ++checked;
    }
    EXPECT_EQ(k, pts.size());
  }
  EXPECT_GT(checked, 20000u);
}

TEST(ScanProjection, InvalidRangesNeverBecomePoints)
{
  rc::ScanRays s = rc::test::urgScanTemplate();
  s.ranges_m.assign(6, 1.0f);
  s.ranges_m[0] = std::numeric_limits<float>::quiet_NaN();
  s.ranges_m[1] = std::numeric_limits<float>::infinity();
  s.ranges_m[2] = -std::numeric_limits<float>::infinity();
  s.ranges_m[3] = 0.01f;  // below range_min
  s.ranges_m[4] = 6.0f;   // above range_max
  std::vector<rc::SweepPoint> pts;
  EXPECT_EQ(rc::projectScan(s, rc::ScanPoses{}, pts), 1u);
  ASSERT_EQ(pts.size(), 1u);
  const double a = s.angle_min_rad + 5 * s.angle_increment_rad;
  EXPECT_NEAR(pts[0].x, std::cos(a), 1e-6);
  EXPECT_NEAR(pts[0].y, std::sin(a), 1e-6);
}

TEST(ScanProjection, MovingLaserIsInterpolatedPerRay)
{
  rc::ScanRays s;
  s.angle_min_rad = 0.0;
  s.angle_increment_rad = 0.0;  // every ray along x, so only the pose changes
  s.time_increment_s = 0.01;
  s.range_min_m = 0.0;
  s.range_max_m = 10.0;
  s.ranges_m.assign(3, 1.0f);
  rc::ScanPoses poses;
  poses.T_fixed_laser_first = Eigen::Isometry3d::Identity();
  poses.T_fixed_laser_last = Eigen::Translation3d(0.2, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  poses.tilt_first_rad = 0.0;
  poses.tilt_last_rad = 0.1;
  std::vector<rc::SweepPoint> pts;
  ASSERT_EQ(rc::projectScan(s, poses, pts), 3u);
  EXPECT_NEAR(pts[0].x, 1.0, 1e-6);
  EXPECT_NEAR(pts[0].y, 0.0, 1e-6);
  // Middle ray: half the translation, half the rotation (45 deg).
  EXPECT_NEAR(pts[1].x, 0.1 + std::cos(M_PI / 4), 1e-6);
  EXPECT_NEAR(pts[1].y, std::sin(M_PI / 4), 1e-6);
  EXPECT_NEAR(pts[1].tilt_rad, 0.05, 1e-7);
  EXPECT_NEAR(pts[2].x, 0.2, 1e-6);
  EXPECT_NEAR(pts[2].y, 1.0, 1e-6);
  EXPECT_NEAR(pts[2].time_offset_s, 0.02, 1e-7);
}

TEST(ScanProjection, KnotRaysCoverTheScanAtTheStride)
{
  EXPECT_EQ(rc::knotRays(682, 16).size(), 44u);  // 0, 16, ..., 672, and 681
  EXPECT_EQ(rc::knotRays(682, 16).back(), 681u);
  EXPECT_EQ(rc::knotRays(33, 16), (std::vector<std::size_t>{0, 16, 32}));
  EXPECT_EQ(rc::knotRays(1, 16), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(rc::knotRays(0, 16).empty());
  EXPECT_THROW(rc::knotRays(10, 0), rover_turn_assist::DataError);
}

// A servo that rests for the first half of the scan and then moves at a constant rate: the tilt
// has a kink at the middle ray. With a knot there every ray lands on its closed-form point; the
// two-pose slerp of the whole scan misses the rays of the resting half.
TEST(ScanProjection, KnotsFollowATiltThatStartsMovingDuringTheScan)
{
  const auto g = vehicleGeometryFromUrdfFile(URDF);
  const auto model = rc::tiltUnitModel(g);
  rc::ScanRays s = rc::test::urgScanTemplate();
  s.ranges_m.assign(682, 2.0f);
  const std::size_t n = s.ranges_m.size(), kink = 340;
  const double rate_per_ray = 2e-4;  // rad per ray: 2 rad/s at 97.7 us per ray
  auto tilt = [&](std::size_t i) { return -0.3 + (i > kink ? (i - kink) * rate_per_ray : 0.0); };
  std::vector<rc::PoseKnot> knots;
  for (std::size_t i : rc::knotRays(n, 20))  // 340 is a multiple of 20
    knots.push_back({i, g.laserPose(tilt(i)), tilt(i)});
  std::vector<rc::SweepPoint> pts, two;
  ASSERT_EQ(rc::projectScan(s, knots, pts), n);
  rc::ScanPoses ends;
  ends.T_fixed_laser_first = g.laserPose(tilt(0));
  ends.T_fixed_laser_last = g.laserPose(tilt(n - 1));
  ends.tilt_first_rad = tilt(0);
  ends.tilt_last_rad = tilt(n - 1);
  ASSERT_EQ(rc::projectScan(s, ends, two), n);
  double worst_knots = 0.0, worst_two = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d expected =
        rc::closedFormPoint(model, s.ranges_m[i], s.angle_min_rad + i * s.angle_increment_rad, tilt(i));
    worst_knots = std::max(worst_knots, (Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z) - expected).norm());
    worst_two = std::max(worst_two, (Eigen::Vector3d(two[i].x, two[i].y, two[i].z) - expected).norm());
    EXPECT_NEAR(pts[i].tilt_rad, tilt(i), 1e-6);
  }
  EXPECT_LT(worst_knots, 1e-5);  // float storage
  EXPECT_GT(worst_two, 0.025);   // at ray 170: 17 mrad of tilt at 2 m
}

TEST(ScanProjection, KnotsThatDoNotSpanTheScanAreRejected)
{
  rc::ScanRays s = rc::test::urgScanTemplate();
  s.ranges_m.assign(10, 1.0f);
  std::vector<rc::SweepPoint> pts;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_THROW(rc::projectScan(s, std::vector<rc::PoseKnot>{{0, I, 0.0}}, pts), rover_turn_assist::DataError);
  EXPECT_THROW(rc::projectScan(s, std::vector<rc::PoseKnot>{{1, I, 0.0}, {9, I, 0.0}}, pts),
               rover_turn_assist::DataError);
  EXPECT_THROW(rc::projectScan(s, std::vector<rc::PoseKnot>{{0, I, 0.0}, {5, I, 0.0}, {5, I, 0.0}, {9, I, 0.0}}, pts),
               rover_turn_assist::DataError);
  EXPECT_TRUE(pts.empty());
}

namespace
{
// A scan of 21 rays 0.35 deg apart, centred on the laser's x axis, of a plane x = 1 m for rays 0..9
// and x = 1.5 m from ray 11 on: ray 10 straddles the edge and returns the average of both.
rc::ScanRays edgeScan()
{
  rc::ScanRays s;
  s.angle_increment_rad = 0.35 * M_PI / 180.0;
  s.angle_min_rad = -10 * s.angle_increment_rad;
  s.range_min_m = 0.02;
  s.range_max_m = 5.6;
  for (int i = 0; i <= 20; ++i)
  {
    const double c = std::cos(s.angle_min_rad + i * s.angle_increment_rad);
    s.ranges_m.push_back(static_cast<float>(i < 10 ? 1.0 / c : i > 10 ? 1.5 / c : 1.25 / c));
  }
  return s;
}
}  // namespace

TEST(DropMixedPixels, TheRayBetweenTwoSurfacesIsDroppedTheSurfacesKept)
{
  rc::ScanRays s = edgeScan();
  EXPECT_EQ(rc::dropMixedPixels(s, 10.0 * M_PI / 180.0), 3u);
  // The mixed ray, and the two rays beside it whose line to it is as grazing; the planes' other
  // rays are seen at 90 deg to their neighbours.
  for (int i = 0; i <= 20; ++i)
    EXPECT_EQ(std::isnan(s.ranges_m[i]), i >= 9 && i <= 11) << "ray " << i;
}

TEST(DropMixedPixels, ZeroAngleKeepsEveryRay)
{
  rc::ScanRays s = edgeScan();
  const auto given = s.ranges_m;
  EXPECT_EQ(rc::dropMixedPixels(s, 0.0), 0u);
  EXPECT_EQ(s.ranges_m, given);
}

TEST(DropMixedPixels, InvalidNeighboursAreNoNeighbours)
{
  rc::ScanRays s = edgeScan();
  // The mixed ray alone between errors and a too-short range: nothing to compare it with.
  s.ranges_m[9] = std::numeric_limits<float>::quiet_NaN();
  s.ranges_m[11] = 0.01f;
  EXPECT_EQ(rc::dropMixedPixels(s, 10.0 * M_PI / 180.0), 0u);
  EXPECT_FLOAT_EQ(s.ranges_m[10], edgeScan().ranges_m[10]);
}

TEST(DropMixedPixels, AngleOutOfRangeIsRefused)
{
  rc::ScanRays s = edgeScan();
  EXPECT_THROW(rc::dropMixedPixels(s, -0.1), rover_turn_assist::DataError);
  EXPECT_THROW(rc::dropMixedPixels(s, M_PI / 2.0), rover_turn_assist::DataError);
  EXPECT_THROW(rc::dropMixedPixels(s, std::numeric_limits<double>::quiet_NaN()), rover_turn_assist::DataError);
}
