#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "path_invariants.h"
#include "rover_turn_assist/maneuvers/plan_tool.h"
#include "rover_turn_assist/planning/map_io.h"

using namespace rover_turn_assist::maneuvers;
namespace t = rover_turn_assist::maneuvers::test;

namespace
{
const std::string CORRIDOR = std::string(RTA_SOURCE_DIR) + "/test/data/maneuvers/corridor_turn.yaml";

std::string tmp(const std::string& name) { return "/tmp/plan_tool_test_" + std::to_string(getpid()) + "_" + name; }

struct ToolRun
{
  int code;
  nlohmann::json json;
};

ToolRun run(const std::string& method, const std::string& goal, const std::string& map = CORRIDOR,
            const std::string& extra_png = "")
{
  const std::string out = tmp(method + ".json");
  std::remove(out.c_str());
  std::vector<std::string> args{"--map", map, "--start", "1,0,0", "--goal", goal, "--method", method, "--json", out};
  if (!extra_png.empty())
  {
    args.push_back("--png");
    args.push_back(extra_png);
  }
  std::ostringstream o, e;
  ToolRun r{runPlanTool(args, o, e), {}};
  std::ifstream f(out);
  if (f)
    r.json = nlohmann::json::parse(f);
  return r;
}

// The maneuver exactly as a consumer of the JSON rebuilds it.
Path pathFromJson(const nlohmann::json& j, double wheelbase_m)
{
  const auto& s0 = j["segments"][0]["start"];
  PathBuilder b({s0[0], s0[1], s0[2]}, wheelbase_m);
  for (const auto& s : j["segments"])
    b.drive(s["curvature"].get<double>(), s["direction"].get<int>() * s["length"].get<double>());
  return b.path();
}
}  // namespace

TEST(PlanTool, CorridorMapFileIsRoverSimsCorridor)
{
  const auto loaded = rover_turn_assist::planning::loadMapServerMap(CORRIDOR);
  const auto expected = t::corridorGrid();
  ASSERT_EQ(loaded.width, expected.width);
  ASSERT_EQ(loaded.height, expected.height);
  EXPECT_NEAR(loaded.origin_x_m, expected.origin_x_m, 1e-9);
  EXPECT_NEAR(loaded.origin_y_m, expected.origin_y_m, 1e-9);
  EXPECT_NEAR(loaded.resolution_m, expected.resolution_m, 1e-9);
  EXPECT_EQ(loaded.data, expected.data);
}

TEST(PlanTool, UTurnInTheCorridorWritesTheJsonAndPng)
{
  const auto v = t::roverModel();
  const auto grid = t::corridorGrid();
  const Pose2 start = t::corridorStart(), goal{start.x_m, start.y_m, M_PI};
  for (const char* method : {"seven_atomic", "smooth", "auto"})
  {
    const std::string png = tmp(std::string(method) + ".png");
    const ToolRun r = run(method, "1,0,3.141592653589793", CORRIDOR, png);
    ASSERT_EQ(r.code, EXIT_FOUND) << method << ": " << r.json.dump();
    const auto& j = r.json;
    EXPECT_TRUE(j["success"].get<bool>());
    EXPECT_EQ(j["error"], "OK");
    EXPECT_EQ(j["method"], method);
    // auto may pick a method that follows no holonomic path (the message names it).
    if (std::string(method) != "auto" || j["message"].get<std::string>().rfind("reeds_shepp", 0) != 0)
    {
      EXPECT_GE(j["holonomic_waypoints"].size(), 2u) << j["message"];
    }
    ASSERT_FALSE(j["segments"].empty());
    const Path p = pathFromJson(j, v.wheelbase_m);
    EXPECT_EQ(t::pathViolation(p, start, goal, grid, v), "") << method;
    EXPECT_NEAR(j["metrics"]["length_m"].get<double>(), p.lengthM(), 1e-9);
    EXPECT_EQ(j["metrics"]["cusps"].get<int>(), p.cusps());
    EXPECT_GT(j["metrics"]["planning_ms"].get<double>(), 0.0);
    EXPECT_LE(j["metrics"]["max_curvature"].get<double>(), 1 / v.min_radius_m + 1e-9);
    const auto& poses = j["poses"];
    ASSERT_GE(poses.size(), 2u);
    for (std::size_t i = 1; i < poses.size(); ++i)
      ASSERT_LE(std::hypot(poses[i][0].get<double>() - poses[i - 1][0].get<double>(),
                           poses[i][1].get<double>() - poses[i - 1][1].get<double>()),
                0.02 + 1e-9);
    EXPECT_NEAR(poses.back()[0].get<double>(), goal.x_m, 0.01);
    EXPECT_NEAR(std::abs(poses.back()[2].get<double>()), M_PI, 0.01);
    const int dir = poses[0][3];
    EXPECT_TRUE(dir == 1 || dir == -1);
    const cv::Mat img = cv::imread(png);
    EXPECT_GT(img.cols, grid.width);  // scaled up so footprints are visible
    std::remove(png.c_str());
  }
}

TEST(PlanTool, HolonomicMethodReturnsOnlyTheWaypoints)
{
  const ToolRun r = run("holonomic", "-1.5,0,0");
  ASSERT_EQ(r.code, EXIT_FOUND) << r.json.dump();
  EXPECT_GE(r.json["holonomic_waypoints"].size(), 2u);
  EXPECT_TRUE(r.json["segments"].empty());
  EXPECT_NEAR(r.json["holonomic_waypoints"].back()[0].get<double>(), -1.5, 1e-9);
}

TEST(PlanTool, NoPathExitsOneWithTheJsonWritten)
{
  const ToolRun r = run("turn", "2,0,3.141592653589793");  // turn cannot move the rover
  EXPECT_EQ(r.code, EXIT_NO_PATH);
  EXPECT_FALSE(r.json["success"].get<bool>());
  EXPECT_EQ(r.json["error"], "NO_PATH");
  EXPECT_FALSE(r.json["message"].get<std::string>().empty());
}

TEST(PlanTool, BadInputExitsTwo)
{
  EXPECT_EQ(run("dubins", "1,0,0").json["error"], "UNKNOWN_METHOD");
  EXPECT_EQ(run("dubins", "1,0,0").code, EXIT_BAD_INPUT);
  const ToolRun outside = run("auto", "9,0,0");
  EXPECT_EQ(outside.code, EXIT_BAD_INPUT);
  EXPECT_EQ(outside.json["error"], "GOAL_INVALID");
  EXPECT_EQ(run("auto", "1,0.6,0").json["error"], "GOAL_IN_OBSTACLE");
  EXPECT_EQ(run("auto", "nan,0,0").code, EXIT_BAD_INPUT);
  EXPECT_EQ(run("auto", "1;0;0").code, EXIT_BAD_INPUT);
  const ToolRun no_map = run("auto", "1,0,0", "/nonexistent/map.yaml");
  EXPECT_EQ(no_map.code, EXIT_BAD_INPUT);
  EXPECT_EQ(no_map.json["error"], "BAD_INPUT");
  std::ostringstream o, e;
  EXPECT_EQ(runPlanTool({"--map", CORRIDOR}, o, e), EXIT_BAD_INPUT);  // no --json
  EXPECT_EQ(runPlanTool({"--bogus", "1"}, o, e), EXIT_BAD_INPUT);
}
