#pragma once
/// @file Command line of operator_script, the scripted operator used by scripts/demo, scripts/soak
/// and the end-to-end tests (ROS-free so it is unit-tested without a master).
#include <optional>
#include <string>
#include <vector>

namespace rover_turn_assist::teleop
{
/// A planar pose: position [m] and heading [rad].
struct Pose2D
{
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// What one scripted mission does, in order: sweep -> map -> goal -> preview -> execute -> sweep.
struct MissionOptions
{
  bool sweep = true;                    ///< request a sweep first and wait for the new map
  std::optional<Pose2D> goal;           ///< absolute goal in the map frame
  Pose2D goal_relative{0.0, 0.0, 0.0};  ///< used when goal is unset: relative to the rover's pose
  bool relative_goal_set = false;       ///< --goal-relative was given
  bool execute = true;                  ///< confirm the preview (false: stop after the preview)
  bool second_sweep = false;            ///< sweep again after the maneuver
  std::string method;                   ///< replan the preview with this method first (empty: keep)
  double stage_timeout_s = 120.0;       ///< bound on each stage's wait [s]
  std::string report_path;              ///< JSON report (empty: none)
  std::string maneuver_path;            ///< JSON of the executed maneuver (empty: none)
  std::string frame = "map";
  bool help = false;
};

/// Parse the arguments after the program name (ROS remapping arguments already removed).
/// @throw ConfigError naming the flag for an unknown flag, a missing or malformed value, or a
///        timeout that is not a positive finite number.
MissionOptions parseMissionArgs(const std::vector<std::string>& args);
/// @return the usage text.
std::string missionUsage();

/// Pose reached by moving `relative` (expressed in the frame of `base`) from `base`; the heading
/// is wrapped to (-pi, pi].
Pose2D compose(const Pose2D& base, const Pose2D& relative);
/// Heading difference a - b wrapped to (-pi, pi] [rad].
double angleDiff(double a_rad, double b_rad);
}  // namespace rover_turn_assist::teleop
