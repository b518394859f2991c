#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/scene.h"
#include "rover_turn_assist/sim/world.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::sim;

namespace
{
common::VehicleGeometry geometry()
{
  return common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
}

// The message of the ConfigError thrown while parsing text (empty if nothing was thrown).
std::string parseError(const std::string& yaml)
{
  try
  {
    parseScene(yaml, "bad.yaml", "/tmp");
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

const std::string MINIMAL = "rover: {start_pose: [1, 2, 90]}\n";
}  // namespace

TEST(Scene, ShippedScenesLoadAndBuildWorlds)
{
  const auto g = geometry();
  for (const char* name : {"flat_floor", "corridor_turn", "dead_end_long", "mars_yard", "overhang", "box_field"})
  {
    SCOPED_TRACE(name);
    const auto world = World::load(name, g);
    EXPECT_EQ(world->scene().name, name);
    EXPECT_FALSE(world->scene().description.empty());
    // No scene may start the rover inside an obstacle.
    EXPECT_FALSE(world->footprintCollides(world->scene().start_pose));
  }
}

TEST(Scene, NameOrPathResolution)
{
  EXPECT_EQ(resolveScenePath("overhang"), defaultSceneDirectory() + "/overhang.yaml");
  EXPECT_EQ(resolveScenePath("/x/y.yaml"), "/x/y.yaml");
  EXPECT_EQ(resolveScenePath("my.yaml"), "my.yaml");
  EXPECT_EQ(resolveScenePath("dir/scene"), "dir/scene");
}

TEST(Scene, MinimalSceneHasFlatGroundAndStartPose)
{
  const Scene s = parseScene(MINIMAL, "/some/dir/minimal.yaml", "/some/dir");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.ground.type, GroundSpec::Type::Flat);
  EXPECT_DOUBLE_EQ(s.start_pose.x_m, 1.0);
  EXPECT_DOUBLE_EQ(s.start_pose.y_m, 2.0);
  EXPECT_NEAR(s.start_pose.yaw_rad, M_PI / 2, 1e-12);
}

TEST(Scene, WallBecomesABoxAlongItsEndPoints)
{
  const Scene s =
      parseScene(MINIMAL + "walls:\n  - {from: [0, 0], to: [3, 4], thickness_m: 0.1, height_m: 0.5}\n", "w.yaml", ".");
  ASSERT_EQ(s.boxes.size(), 1u);
  EXPECT_NEAR(s.boxes[0].size_x_m, 5.0, 1e-12);
  EXPECT_NEAR(s.boxes[0].center_x_m, 1.5, 1e-12);
  EXPECT_NEAR(s.boxes[0].center_y_m, 2.0, 1e-12);
  EXPECT_NEAR(s.boxes[0].yaw_rad, std::atan2(4.0, 3.0), 1e-12);
}

TEST(Scene, HeightmapImagePathIsRelativeToTheSceneFile)
{
  const Scene s = parseScene(MINIMAL +
                                 "ground: {type: heightmap, image: h.pgm, resolution_m: 0.1, "
                                 "height_scale_m: 1, origin: [0, 0, 0]}\n",
                             "/a/b/s.yaml", "/a/b");
  EXPECT_EQ(s.ground.type, GroundSpec::Type::Heightmap);
  EXPECT_EQ(s.ground.image_path, "/a/b/h.pgm");
}

TEST(Scene, MalformedScenesNameFileAndKey)
{
  struct Case
  {
    std::string yaml, key;
  };
  const Case cases[] = {
      {"rover: {start_pose: [0, 0]}\n", "rover.start_pose"},
      {"name: x\n", "rover"},
      {MINIMAL + "boxs: []\n", "boxs"},
      {MINIMAL + "boxes:\n  - {center: [0, 0], size: [1, 1, -1]}\n", "boxes[0].size"},
      {MINIMAL + "boxes:\n  - {center: [0, 0], size: [1, 1, 1], colour: red}\n", "boxes[0].colour"},
      {MINIMAL + "boxes:\n  - {center: [0, zero], size: [1, 1, 1]}\n", "boxes[0].center[1]"},
      {MINIMAL + "cylinders:\n  - {center: [0, 0], radius_m: 0.1}\n", "cylinders[0].height_m"},
      {MINIMAL + "walls:\n  - {from: [1, 1], to: [1, 1], thickness_m: 0.1, height_m: 1}\n", "walls[0].to"},
      {MINIMAL + "ramps: {a: 1}\n", "ramps"},
      {MINIMAL + "ground: {type: lava}\n", "ground.type"},
      {MINIMAL + "ground: {type: heightmap, image: h.pgm, resolution_m: 0, height_scale_m: 1, origin: [0, 0, 0]}\n",
       "ground.resolution_m"},
      {MINIMAL + "ground: {type: flat, z_m: .nan}\n", "ground.z_m"},
      {MINIMAL + "ground: flat\n", "ground"},
      {MINIMAL + "ground: {type: heightmap, image: h.pgm, resolution_m: 0.0001, height_scale_m: 1, "
                 "origin: [0, 0, 0]}\n",
       "ground.resolution_m"},
      {MINIMAL + "boxes:\n  - [1, 2]\n", "boxes[0]"},
  };
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.yaml);
    const std::string msg = parseError(c.yaml);
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'" + c.key + "'"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(Scene, SyntaxErrorAndNonMappingAreRejected)
{
  EXPECT_NE(parseError("rover: [1, 2\n").find("bad.yaml"), std::string::npos);
  EXPECT_NE(parseError("- 1\n- 2\n").find("mapping"), std::string::npos);
  EXPECT_NE(parseError("").find("bad.yaml"), std::string::npos);
}

TEST(Scene, MissingFileAndMissingImageAreConfigErrors)
{
  EXPECT_THROW(loadScene("no_such_scene_anywhere"), ConfigError);
  const Scene s = parseScene(MINIMAL +
                                 "ground: {type: heightmap, image: missing.pgm, resolution_m: 0.1, "
                                 "height_scale_m: 1, origin: [0, 0, 0]}\n",
                             "img.yaml", "/nonexistent");
  try
  {
    World w(s, geometry());
    FAIL() << "a missing heightmap must throw";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("ground.image"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("img.yaml"), std::string::npos);
  }
}

TEST(Scene, FlatFloorHasNothingWithinFourMetres)
{
  const auto world = World::load("flat_floor", geometry());
  double inc = 0.0;
  // Horizontal rays at 0.3 m in every direction see nothing; the floor is the only surface.
  for (int i = 0; i < 360; ++i)
  {
    const double a = i * M_PI / 180.0;
    EXPECT_LT(world->castRay({0, 0, 0.3}, {std::cos(a), std::sin(a), 0.0}, 10.0, inc), 0.0);
  }
  EXPECT_NEAR(world->castRay({3.9, 0.5, 1.0}, {0, 0, -1}, 10.0, inc), 1.0, 1e-9);
}

TEST(Scene, CorridorIsAbout1p3MetresWideAndClosedAhead)
{
  const auto world = World::load("corridor_turn", geometry());
  const Pose2 p = world->scene().start_pose;
  double inc = 0.0;
  const Eigen::Vector3d o(p.x_m, p.y_m, 0.3);
  const double left = world->castRay(o, {0, 1, 0}, 10.0, inc);
  const double right = world->castRay(o, {0, -1, 0}, 10.0, inc);
  EXPECT_NEAR(left + right, 1.3, 0.05);
  const Eigen::Vector3d ahead(std::cos(p.yaw_rad), std::sin(p.yaw_rad), 0.0);
  EXPECT_GT(world->castRay(o, ahead, 10.0, inc), 0.0);  // closed end in front
  EXPECT_LT(world->castRay(o, -ahead, 2.9, inc), 0.0);  // open behind (at least 2.9 m)
  // Walls are 0.5 m high: a ray at 0.55 m passes over them.
  EXPECT_LT(world->castRay({p.x_m, p.y_m, 0.55}, {0, 1, 0}, 10.0, inc), 0.0);
  // The corridor is narrower than a U-turn needs: turning radius plus half the width, twice.
  const auto g = geometry();
  EXPECT_LT(left + right, 2.0 * g.minTurningRadiusM() + g.widthM());
}

TEST(Scene, OverhangBarIsAboveTheRoverAndTableIsNot)
{
  const auto g = geometry();
  const auto world = World::load("overhang", g);
  const BoxSpec* bar = nullptr;
  const BoxSpec* table = nullptr;
  for (const auto& b : world->scene().boxes)
  {
    if (b.name == "bar")
      bar = &b;
    if (b.name == "table_top")
      table = &b;
  }
  ASSERT_TRUE(bar && table);
  EXPECT_GT(bar->z_base_m, g.height_m);
  EXPECT_LT(table->z_base_m, g.height_m);
  EXPECT_GT(table->z_base_m, g.ground_clearance_m);
  // Drive under the bar: no pose along the lane collides; under the table it does.
  for (double x = 0.0; x <= 3.0; x += 0.05)
    EXPECT_FALSE(world->footprintCollides({x, 0.0, 0.0})) << x;
  EXPECT_TRUE(world->footprintCollides({table->center_x_m - 0.2, table->center_y_m, 0.0}));
}

TEST(Scene, MarsYardHasSlopeCraterAndRocks)
{
  const auto world = World::load("mars_yard", geometry());
  EXPECT_NEAR(world->groundHeight(0.0, 0.0), 0.0, 1e-3);
  EXPECT_NEAR(world->groundHeight(7.0, 0.0), 0.30, 0.015);   // plateau behind the slope
  EXPECT_NEAR(world->groundHeight(2.5, 2.5), -0.15, 0.015);  // crater bottom
  EXPECT_GT(world->groundHeight(2.5, 2.5 + 0.8), 0.03);      // rim
  EXPECT_GE(world->scene().cylinders.size(), 4u);
  EXPECT_TRUE(world->footprintCollides({2.9, -2.8, 0.0}));   // the boulder
  EXPECT_FALSE(world->footprintCollides({1.3, -0.6, 0.0}));  // over a pebble below the clearance
}
