#include "rover_turn_assist/maneuvers/plan_tool.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/plan_report.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/map_io.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
const char* USAGE =
    "usage: plan_tool --map MAP.yaml --start X,Y,YAW --goal X,Y,YAW --method METHOD --json OUT.json\n"
    "                 [--png OUT.png] [--urdf URDF] [--vehicle VEHICLE.yaml] [--alternatives N]\n"
    "  X, Y in metres in the map frame, YAW in radians (REP-103).\n"
    "  METHOD: turn, shift, six_atomic, seven_atomic, smooth, lattice, reeds_shepp, auto, holonomic.\n"
    "  exit 0: path found; 1: no path (JSON still written); 2: bad input.\n";

struct BadInput : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

Pose2 parsePose(const std::string& flag, const std::string& text)
{
  std::stringstream ss(text);
  double v[3];
  char comma1 = 0, comma2 = 0;
  ss >> v[0] >> comma1 >> v[1] >> comma2 >> v[2];
  if (!ss || comma1 != ',' || comma2 != ',' || !(ss >> std::ws).eof())
    throw BadInput(flag + " '" + text + "': expected X,Y,YAW");
  // NaN is accepted here and reported by the planner, which names start or goal.
  return {v[0], v[1], v[2]};
}

void writeFile(const std::string& path, const std::string& text)
{
  std::ofstream f(path);
  f << text;
  if (!f)
    throw IoError("cannot write '" + path + "'");
}
}  // namespace

int runPlanTool(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  std::map<std::string, std::string> opt{{"--alternatives", "3"}};
  const char* known[] = {"--map", "--start", "--goal",    "--method",      "--json",
                         "--png", "--urdf",  "--vehicle", "--alternatives"};
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    if (args[i] == "--help" || args[i] == "-h")
    {
      out << USAGE;
      return EXIT_FOUND;
    }
    if (std::find(std::begin(known), std::end(known), args[i]) == std::end(known) || i + 1 >= args.size())
    {
      err << "plan_tool: unknown option or missing value: " << args[i] << "\n" << USAGE;
      return EXIT_BAD_INPUT;
    }
    opt[args[i]] = args[i + 1];
    ++i;
  }
  if (!opt.count("--json"))
  {
    err << "plan_tool: --json is required\n" << USAGE;
    return EXIT_BAD_INPUT;
  }
  const std::string json_path = opt["--json"];
  const std::string method_name = opt.count("--method") ? opt["--method"] : "";
  ManeuverResult result;
  // Every failure still writes the JSON, with the error code and message.
  auto finish = [&](int code, const std::string& error_code) {
    try
    {
      writeFile(json_path, reportJson(result, error_code, method_name));
    }
    catch (const std::exception& e)
    {
      err << "plan_tool: " << e.what() << "\n";
      return EXIT_BAD_INPUT;
    }
    if (code == EXIT_BAD_INPUT)
      err << "plan_tool: " << result.message << "\n";
    else
      out << method_name << ": " << error_code << ", " << result.message << ", length " << result.metrics.length_m
          << " m, cusps " << result.metrics.cusps << ", " << 1e3 * result.metrics.planning_time_s << " ms\n";
    return code;
  };

  try
  {
    for (const char* required : {"--map", "--start", "--goal", "--method"})
      if (!opt.count(required))
        throw BadInput(std::string(required) + " is required");
    const Pose2 start = parsePose("--start", opt["--start"]);
    const Pose2 goal = parsePose("--goal", opt["--goal"]);
    int alternatives = 0;
    try
    {
      alternatives = std::stoi(opt["--alternatives"]);
    }
    catch (const std::exception&)
    {
      throw BadInput("--alternatives must be an integer");
    }
    if (alternatives < 0)
      throw BadInput("--alternatives must be >= 0");
    Method method = Method::Auto;
    const bool holonomic_only = method_name == "holonomic";
    if (!holonomic_only && !parseMethod(method_name, method))
    {
      result.message = "unknown method '" + method_name + "'";
      return finish(EXIT_BAD_INPUT, "UNKNOWN_METHOD");
    }
    const VehicleModel vehicle =
        makeVehicleModel(common::vehicleGeometryFromUrdfFile(
                             opt.count("--urdf") ? opt["--urdf"] : common::packageFile("urdf/outdoor_merlin.urdf")),
                         loadVehicleLimits(opt.count("--vehicle") ? opt["--vehicle"]
                                                                  : common::packageFile("config/outdoor_merlin.yaml")));
    const common::OccupancyGrid grid = planning::loadMapServerMap(opt["--map"]);

    // The holonomic path is for the footprint's centre with obstacles grown by the rover's half
    // width; narrower passages are rejected by the customiser's footprint check anyway.
    planning::PlannerConfig hconfig;
    hconfig.robot_radius_m = vehicle.footprint_half_width_m;
    planning::CellDecompositionPlanner holonomic(hconfig);
    const auto t0 = std::chrono::steady_clock::now();
    holonomic.setMap(grid);
    const Point2 hs = holonomicPoint(vehicle, start), hg = holonomicPoint(vehicle, goal);
    const planning::PlanResult hplan =
        holonomic.plan({hs.x_m, hs.y_m}, {hg.x_m, hg.y_m}, holonomic_only ? 0 : alternatives);
    std::vector<Waypoints> paths;
    for (const auto& p : hplan.paths)
    {
      Waypoints w;
      for (const auto& q : p.waypoints)
        w.push_back({q.x_m, q.y_m});
      paths.push_back(toBaseLinkWaypoints(w, start, goal));
    }
    const double holonomic_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    int code = EXIT_FOUND;
    std::string error_code;
    if (holonomic_only)
    {
      result.error = hplan.error == planning::PlanError::Ok ? PlanError::Ok : PlanError::NoPath;
      result.message = hplan.message.empty() ? "holonomic path" : hplan.message;
      if (!paths.empty())
      {
        result.holonomic = paths.front();
        result.metrics.length_m = hplan.paths.front().length_m;
      }
      result.metrics.planning_time_s = holonomic_s;
      error_code = common::toString(hplan.error);
      code = hplan.error == planning::PlanError::Ok       ? EXIT_FOUND
             : hplan.error == planning::PlanError::NoPath ? EXIT_NO_PATH
                                                          : EXIT_BAD_INPUT;
    }
    else
    {
      ManeuverPlanner planner(vehicle, ManeuverPlannerConfig{});
      planner.setMap(grid);
      result = planner.plan(method, start, goal, paths);
      result.metrics.planning_time_s += holonomic_s;
      if (paths.empty() && result.error == PlanError::NoPath)
        result.message += " (holonomic planner: " + hplan.message + ")";
      error_code = toString(result.error);
      code = result.error == PlanError::Ok       ? EXIT_FOUND
             : result.error == PlanError::NoPath ? EXIT_NO_PATH
                                                 : EXIT_BAD_INPUT;
      if (result.error == PlanError::Ok)
        result.message += ", holonomic planner " + std::to_string(1e3 * holonomic_s) + " ms";
    }
    if (opt.count("--png"))
      writeReportPng(opt["--png"], grid, vehicle, result);
    return finish(code, error_code);
  }
  catch (const BadInput& e)
  {
    result.message = e.what();
  }
  catch (const std::exception& e)
  {
    // ConfigError, DataError, IoError: unreadable or invalid files.
    result.message = e.what();
  }
  result.error = PlanError::NoPath;
  return finish(EXIT_BAD_INPUT, "BAD_INPUT");
}
}  // namespace rover_turn_assist::maneuvers
