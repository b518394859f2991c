#include "rover_turn_assist/teleop/mission_options.h"

#include <cmath>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::teleop
{
namespace
{
double number(const std::string& flag, const std::string& text)
{
  std::size_t used = 0;
  double value = 0.0;
  try
  {
    value = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value))
    throw ConfigError(flag + ": '" + text + "' is not a finite number");
  return value;
}

// "X,Y,YAW_DEG" -> pose with the heading in radians.
Pose2D pose(const std::string& flag, const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ','))
    parts.push_back(part);
  if (parts.size() != 3)
    throw ConfigError(flag + ": expected X,Y,YAW_DEG, got '" + text + "'");
  return {number(flag, parts[0]), number(flag, parts[1]), number(flag, parts[2]) * M_PI / 180.0};
}
}  // namespace

MissionOptions parseMissionArgs(const std::vector<std::string>& args)
{
  MissionOptions o;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw ConfigError(flag + ": needs a value");
      return args[++i];
    };
    if (flag == "-h" || flag == "--help")
      o.help = true;
    else if (flag == "--goal")
      o.goal = pose(flag, value());
    else if (flag == "--goal-relative")
    {
      o.goal_relative = pose(flag, value());
      o.relative_goal_set = true;
    }
    else if (flag == "--no-sweep")
      o.sweep = false;
    else if (flag == "--second-sweep")
      o.second_sweep = true;
    else if (flag == "--no-execute")
      o.execute = false;
    else if (flag == "--method")
      o.method = value();
    else if (flag == "--frame")
      o.frame = value();
    else if (flag == "--stage-timeout-s")
    {
      o.stage_timeout_s = number(flag, value());
      if (o.stage_timeout_s <= 0.0)
        throw ConfigError(flag + ": must be > 0");
    }
    else if (flag == "--report")
      o.report_path = value();
    else if (flag == "--maneuver-json")
      o.maneuver_path = value();
    else
      throw ConfigError("unknown flag '" + flag + "' (see --help)");
  }
  if (o.goal && o.relative_goal_set)
    throw ConfigError("--goal and --goal-relative exclude each other");
  if (o.frame.empty())
    throw ConfigError("--frame: must not be empty");
  return o;
}

std::string missionUsage()
{
  return "usage: operator_script [--goal X,Y,YAW_DEG | --goal-relative DX,DY,DYAW_DEG] [--no-sweep]\n"
         "                       [--method M] [--no-execute] [--second-sweep] [--stage-timeout-s S]\n"
         "                       [--frame map] [--report FILE.json] [--maneuver-json FILE.json]\n"
         "Runs sweep -> map -> goal -> preview -> execute -> (second sweep) through operator_console_node,\n"
         "prints each stage as it finishes and exits 0 only if every stage succeeded.\n"
         "Default goal: the rover's own position with the heading reversed (--goal-relative 0,0,180).\n";
}

double angleDiff(double a_rad, double b_rad)
{
  double d = std::remainder(a_rad - b_rad, 2.0 * M_PI);
  if (d <= -M_PI)
    d += 2.0 * M_PI;
  return d;
}

Pose2D compose(const Pose2D& base, const Pose2D& relative)
{
  const double c = std::cos(base.yaw_rad);
  const double s = std::sin(base.yaw_rad);
  return {base.x_m + c * relative.x_m - s * relative.y_m, base.y_m + s * relative.x_m + c * relative.y_m,
          angleDiff(base.yaw_rad + relative.yaw_rad, 0.0)};
}
}  // namespace rover_turn_assist::teleop
