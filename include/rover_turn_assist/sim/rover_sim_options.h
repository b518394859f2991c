#pragma once
/// @file Command line of rover_sim (the contract in docs/DEVELOPING.md). ROS-free.
#include <cstdint>
#include <string>
#include <vector>

#include "rover_turn_assist/sim/c167_emulator.h"
#include "rover_turn_assist/sim/laser_model.h"
#include "rover_turn_assist/sim/terrain.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace rover_turn_assist::sim
{
/// Everything rover_sim is told on its command line.
struct RoverSimOptions
{
  std::string scene;                          ///< --scene NAME|PATH (required)
  std::string urg_link;                       ///< --urg-link PATH (required): symlink to the URG pty slave
  std::string c167_link;                      ///< --c167-link PATH (required): symlink to the C167 pty slave
  UrgProfile urg_profile = UrgProfile::Ug01;  ///< --urg-profile ug01|classic
  std::string truth_file;                     ///< --truth-file PATH (empty: none)
  std::string scan_truth_file;                ///< --scan-truth-file PATH (empty: none)
  std::string control_fifo;                   ///< --control-fifo PATH (empty: none)
  bool has_start_pose = false;                ///< --start-pose given (else the scene's start pose)
  Pose2 start_pose;                           ///< --start-pose X,Y,YAW_DEG [m, m, rad after parsing]
  std::uint32_t seed = 1;                     ///< --seed N: laser noise, URG faults and C167 noise
  /// --range-noise-m, --no-mixed-pixels, --range-gain-error, --range-offset-error-m,
  /// --max-incidence-deg, --mount-roll-deg, --mount-yaw-deg (stored in radians)
  LaserModelConfig laser;
  /// --clock-drift-ppm, --initial-clock-ms, --checksum-corruption-rate, --truncation-rate,
  /// --garbage-rate, --stuck-tm, --stuck-streaming, --vv-quirk
  UrgFaults urg_faults;
  C167Options c167;   ///< defaults; seed from --seed
  bool help = false;  ///< -h / --help: print roverSimUsage() and exit 0
};

/// Parse the arguments (without the program name).
/// @throw ConfigError one line naming the flag and the problem (unknown flag, missing value,
/// a value out of range, a required flag missing)
RoverSimOptions parseRoverSimArgs(const std::vector<std::string>& args);

/// The usage text (several lines).
std::string roverSimUsage();
}  // namespace rover_turn_assist::sim
