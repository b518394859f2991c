#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/world.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::sim;

namespace
{
common::VehicleGeometry geometry()
{
  return common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
}

Scene flat(double z = 0.0)
{
  Scene s;
  s.source = "test";
  s.ground.z_m = z;
  return s;
}

BoxSpec box(double cx, double cy, double sx, double sy, double sz, double yaw = 0.0, double zb = 0.0)
{
  BoxSpec b;
  b.center_x_m = cx;
  b.center_y_m = cy;
  b.size_x_m = sx;
  b.size_y_m = sy;
  b.size_z_m = sz;
  b.yaw_rad = yaw;
  b.z_base_m = zb;
  return b;
}

CylinderSpec cylinder(double cx, double cy, double r, double h, double zb = 0.0)
{
  CylinderSpec c;
  c.center_x_m = cx;
  c.center_y_m = cy;
  c.radius_m = r;
  c.height_m = h;
  c.z_base_m = zb;
  return c;
}

RampSpec ramp(double cx, double cy, double length, double width, double height, double yaw)
{
  RampSpec r;
  r.center_x_m = cx;
  r.center_y_m = cy;
  r.length_m = length;
  r.width_m = width;
  r.height_m = height;
  r.yaw_rad = yaw;
  return r;
}
}  // namespace

TEST(RayCaster, PlaneDistanceAndIncidence)
{
  const World w(flat(0.2), geometry());
  double inc = 0.0;
  EXPECT_NEAR(w.castRay({0, 0, 1.2}, {0, 0, -1}, 5.0, inc), 1.0, 1e-12);
  EXPECT_NEAR(inc, 0.0, 1e-9);
  // 30 deg below the horizon from 1 m above the plane: d = 1 / sin 30 = 2, incidence 60 deg.
  const double d = w.castRay({0, 0, 1.2}, {std::cos(M_PI / 6), 0.0, -std::sin(M_PI / 6)}, 5.0, inc);
  EXPECT_NEAR(d, 2.0, 1e-12);
  EXPECT_NEAR(inc, M_PI / 3, 1e-9);
  EXPECT_LT(w.castRay({0, 0, 1.2}, {1, 0, 0}, 5.0, inc), 0.0);    // parallel
  EXPECT_LT(w.castRay({0, 0, 1.2}, {0, 0, 1}, 5.0, inc), 0.0);    // away
  EXPECT_LT(w.castRay({0, 0, 1.2}, {0, 0, -1}, 0.99, inc), 0.0);  // beyond max range
  // The direction need not be normalised.
  EXPECT_NEAR(w.castRay({0, 0, 1.2}, {0, 0, -7}, 5.0, inc), 1.0, 1e-12);
}

TEST(RayCaster, BoxFacesAndFloatingBoxes)
{
  Scene s = flat();
  s.boxes.push_back(box(3.0, 0.0, 1.0, 2.0, 0.5));            // faces at x = 2.5 .. 3.5
  s.boxes.push_back(box(0.0, 5.0, 1.0, 1.0, 0.1, 0.0, 0.4));  // floats: z 0.4 .. 0.5
  const World w(s, geometry());
  double inc = 0.0;
  EXPECT_NEAR(w.castRay({0, 0, 0.25}, {1, 0, 0}, 5.0, inc), 2.5, 1e-12);
  EXPECT_NEAR(inc, 0.0, 1e-9);
  // Oblique: 45 deg in the horizontal plane hits the face x = 2.5 at y = 0.9.
  EXPECT_NEAR(w.castRay({0, -1.6, 0.25}, {1, 1, 0}, 10.0, inc), 2.5 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(inc, M_PI / 4, 1e-9);
  // Top face from above.
  EXPECT_NEAR(w.castRay({3.0, 0.0, 2.0}, {0, 0, -1}, 5.0, inc), 1.5, 1e-12);
  // Under the floating box a horizontal ray at 0.2 m passes; at 0.45 m it hits the box.
  EXPECT_LT(w.castRay({0, 3.0, 0.2}, {0, 1, 0}, 5.0, inc), 0.0);
  EXPECT_NEAR(w.castRay({0, 3.0, 0.45}, {0, 1, 0}, 5.0, inc), 1.5, 1e-12);
  // From above, its top face is hit before the ground.
  EXPECT_NEAR(w.castRay({0, 5.0, 1.0}, {0, 0, -1}, 5.0, inc), 0.5, 1e-12);
}

TEST(RayCaster, RotatedBox)
{
  Scene s = flat();
  s.boxes.push_back(box(2.0, 0.0, 1.0, 1.0, 1.0, M_PI / 4));  // a diamond: corner at x = 2 - sqrt(0.5)
  const World w(s, geometry());
  double inc = 0.0;
  EXPECT_NEAR(w.castRay({0, 0.1, 0.5}, {1, 0, 0}, 5.0, inc), 2.0 - std::sqrt(0.5) + 0.1, 1e-9);
  EXPECT_NEAR(inc, M_PI / 4, 1e-9);
}

TEST(RayCaster, CylinderSideAndCap)
{
  Scene s = flat();
  s.cylinders.push_back(cylinder(3.0, 0.0, 0.5, 1.0));
  const World w(s, geometry());
  double inc = 0.0;
  EXPECT_NEAR(w.castRay({0, 0, 0.5}, {1, 0, 0}, 5.0, inc), 2.5, 1e-12);
  EXPECT_NEAR(inc, 0.0, 1e-9);
  // Offset by b: hit at x = 3 - sqrt(r^2 - b^2), incidence asin(b / r).
  const double b = 0.3;
  EXPECT_NEAR(w.castRay({0, b, 0.5}, {1, 0, 0}, 5.0, inc), 3.0 - std::sqrt(0.25 - b * b), 1e-12);
  EXPECT_NEAR(inc, std::asin(b / 0.5), 1e-9);
  EXPECT_LT(w.castRay({0, 0.51, 0.5}, {1, 0, 0}, 5.0, inc), 0.0);  // just misses
  EXPECT_NEAR(w.castRay({3.2, 0.1, 3.0}, {0, 0, -1}, 5.0, inc), 2.0, 1e-12);
  EXPECT_NEAR(inc, 0.0, 1e-9);
  EXPECT_LT(w.castRay({0, 0, 1.1}, {1, 0, 0}, 5.0, inc), 0.0);  // over it
}

TEST(RayCaster, APlacedCylinderIsSeenAndCollides)
{
  World w(flat(), geometry());
  double inc = 0.0;
  EXPECT_LT(w.castRay({0, 0, 0.1}, {1, 0, 0}, 5.0, inc), 0.0);
  EXPECT_FALSE(w.footprintCollides({3.0, 0.0, 0.0}));
  w.addCylinder(cylinder(3.0, 0.0, 0.2, 0.3, -0.02));
  EXPECT_NEAR(w.castRay({0, 0, 0.1}, {1, 0, 0}, 5.0, inc), 2.8, 1e-12);
  EXPECT_TRUE(w.footprintCollides({3.0, 0.0, 0.0}));
  EXPECT_THROW(w.addCylinder(cylinder(NAN, 0.0, 0.2, 0.3)), ConfigError);
  EXPECT_THROW(w.addCylinder(cylinder(1.0, 0.0, 0.0, 0.3)), ConfigError);
}

TEST(RayCaster, RampTopRisesLinearly)
{
  Scene s = flat();
  s.ramps.push_back(ramp(2.0, 0.0, 2.0, 1.0, 0.4, 0.0));  // x 1..3, top 0 .. 0.4
  const World w(s, geometry());
  double inc = 0.0;
  EXPECT_NEAR(w.castRay({1.5, 0.0, 1.0}, {0, 0, -1}, 5.0, inc), 1.0 - 0.1, 1e-12);
  EXPECT_NEAR(inc, std::atan(0.2), 1e-9);
  EXPECT_NEAR(w.supportHeight(2.5, 0.2), 0.3, 1e-12);
  EXPECT_NEAR(w.supportHeight(2.5, 0.6), 0.0, 1e-12);  // beside it: the floor
  // The high end is a vertical face.
  EXPECT_NEAR(w.castRay({5.0, 0.0, 0.2}, {-1, 0, 0}, 5.0, inc), 2.0, 1e-12);
}

TEST(RayCaster, HeightmapSlope)
{
  // 20 x 10 pixels of 0.1 m; height rises 0.01 m per column (grey = col * 10 of 16 bit, scale 65.535 m).
  cv::Mat img(10, 20, CV_16U);
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c)
      img.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(10 * c);
  const std::string path = "/tmp/rta_sim_world_test_" + std::to_string(::getpid()) + ".pgm";
  ASSERT_TRUE(cv::imwrite(path, img));
  Scene s = flat();
  s.ground.type = GroundSpec::Type::Heightmap;
  s.ground.image_path = path;
  s.ground.resolution_m = 0.1;
  s.ground.height_scale_m = 65.535;
  s.ground.origin_x_m = -1.0;
  s.ground.origin_y_m = 0.0;
  s.ground.z_m = 0.5;
  const World w(s, geometry());
  std::remove(path.c_str());
  // Pixel centre of column c is at x = -1 + (c + 0.5) * 0.1: height 0.5 + 0.01 c, i.e. slope 0.1.
  EXPECT_NEAR(w.groundHeight(-0.95, 0.5), 0.5, 1e-9);
  EXPECT_NEAR(w.groundHeight(-0.5, 0.5), 0.5 + 0.045, 1e-9);
  EXPECT_NEAR(w.groundHeight(-5.0, 0.5), 0.5, 1e-9);  // clamped to the edge
  double inc = 0.0;
  EXPECT_NEAR(w.castRay({-0.5, 0.5, 2.0}, {0, 0, -1}, 5.0, inc), 2.0 - 0.545, 1e-6);
  EXPECT_NEAR(inc, std::atan(0.1), 1e-6);
  // Horizontal ray into the slope at height 0.6: the ground reaches 0.6 at x = -0.95 + 1.0.
  EXPECT_NEAR(w.castRay({-0.95, 0.5, 0.6}, {1, 0, 0}, 5.0, inc), 1.0, 1e-6);
}

TEST(Collision, ChassisBandDecidesWhatCollides)
{
  const auto g = geometry();
  Scene s = flat();
  s.boxes.push_back(box(2.0, 0.0, 0.2, 2.0, 1.0));                            // wall-like
  s.boxes.push_back(box(2.0, 5.0, 0.2, 2.0, 0.05, 0.0, g.height_m + 0.02));   // bar above the rover
  s.boxes.push_back(box(2.0, 10.0, 0.2, 2.0, 0.05, 0.0, g.height_m - 0.05));  // table lower than it
  s.boxes.push_back(box(2.0, 15.0, 0.2, 2.0, g.ground_clearance_m - 0.02));   // sill below the clearance
  const World w(s, g);
  // Front of the footprint at x + footprint_max_x: touching the face at 1.9 collides.
  const double x_touch = 1.9 - g.footprint_max_x_m;
  EXPECT_FALSE(w.footprintCollides({x_touch - 0.01, 0.0, 0.0}));
  EXPECT_TRUE(w.footprintCollides({x_touch + 0.01, 0.0, 0.0}));
  EXPECT_FALSE(w.footprintCollides({2.0, 5.0, 0.0}));
  EXPECT_TRUE(w.footprintCollides({2.0, 10.0, 0.0}));
  EXPECT_FALSE(w.footprintCollides({2.0, 15.0, 0.0}));
  // Beside the wall (the lane ends at y = 1) with the rover's half width clear of it.
  EXPECT_FALSE(w.footprintCollides({2.0 - 0.3, 1.0 + g.footprint_half_width_m + 0.01, 0.0}));
  EXPECT_TRUE(w.footprintCollides({2.0 - 0.3, 1.0 + g.footprint_half_width_m - 0.01, 0.0}));
}

TEST(Collision, RotatedFootprintAgainstCylinder)
{
  const auto g = geometry();
  Scene s = flat();
  s.cylinders.push_back(cylinder(0.0, 1.0, 0.1, 0.5));
  const World w(s, g);
  // Facing +y, the front edge is at y = footprint_max_x: the cylinder's near side is at 0.9.
  const double y_touch = 0.9 - g.footprint_max_x_m;
  EXPECT_FALSE(w.footprintCollides({0.0, y_touch - 0.01, M_PI / 2}));
  EXPECT_TRUE(w.footprintCollides({0.0, y_touch + 0.01, M_PI / 2}));
  // Facing +x at the same place, the rover's left side is at y = half width: far from it.
  EXPECT_FALSE(w.footprintCollides({0.0, y_touch + 0.01, 0.0}));
}

TEST(GroundContact, FlatRampAndSideSlope)
{
  const auto g = geometry();
  Scene s = flat(0.1);
  s.ramps.push_back(ramp(0.0, 0.0, 4.0, 4.0, 0.4, 0.0));        // slope 0.1 along +x over x -2..2
  s.ramps.push_back(ramp(10.0, 0.0, 4.0, 4.0, 0.4, M_PI / 2));  // slope 0.1 along +y
  s.ramps.back().z_base_m = 0.1;
  s.ramps.front().z_base_m = 0.1;
  const World w(s, g);
  const GroundContact on_floor = w.groundContact({0.0, 10.0, 0.3});
  EXPECT_NEAR(on_floor.z_m, 0.1, 1e-12);
  EXPECT_NEAR(on_floor.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(on_floor.roll_rad, 0.0, 1e-12);
  // Driving uphill (+x): nose up = negative pitch (REP-103).
  const GroundContact up = w.groundContact({-0.5, 0.0, 0.0});
  EXPECT_NEAR(up.z_m, 0.1 + 0.1 * 1.5, 1e-9);
  EXPECT_NEAR(up.pitch_rad, -std::atan(0.1), 1e-9);
  EXPECT_NEAR(up.roll_rad, 0.0, 1e-9);
  // Facing +x on the +y slope: the left side is higher, roll positive.
  const GroundContact side = w.groundContact({10.0, 0.0, 0.0});
  EXPECT_NEAR(side.roll_rad, std::atan(0.1), 1e-9);
  EXPECT_NEAR(side.pitch_rad, 0.0, 1e-9);
  // baseTransform puts the front axle on the slope.
  const Eigen::Vector3d front = w.baseTransform({-0.5, 0.0, 0.0}) * Eigen::Vector3d(g.wheelbase_m, 0, 0);
  EXPECT_NEAR(front.z(), w.supportHeight(-0.5 + g.wheelbase_m * std::cos(std::atan(0.1)), 0.0), 1e-3);
}
