#pragma once
/// @file rover_sim: one simulated rover in one world, served over two pseudo-terminals (the URG-04LX
/// emulator and the C167 emulator), with ground-truth side files and a control FIFO. ROS-free.
/// The command line is documented in docs/DEVELOPING.md and docs/sim.md.
#include <functional>
#include <memory>

#include "rover_turn_assist/sim/rover_sim_options.h"

namespace rover_turn_assist::sim
{
class RoverSim
{
public:
  /// Load the scene and the URDF (urdf/outdoor_merlin.urdf of the package), open the truth files
  /// and the control FIFO (created if missing), build both emulators and expose the two ptys.
  /// @throw ConfigError for a bad scene, URDF, start pose in collision or unusable file path;
  /// IoError if a pty or its symlink cannot be created
  explicit RoverSim(const RoverSimOptions& options);
  /// Closes both ptys (hosts see a hang-up), removes the links and a FIFO it created.
  ~RoverSim();
  RoverSim(const RoverSim&) = delete;
  RoverSim& operator=(const RoverSim&) = delete;

  /// Serve the links until keep_running() returns false or "quit" arrives on the control FIFO.
  /// Polls every 1 ms; the emulators advance on steady-clock seconds since construction.
  /// @throw IoError if writing a truth file fails
  void run(const std::function<bool()>& keep_running);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The whole program: parse argv (ignoring roslaunch's name:=value remappings), install
/// SIGINT/SIGTERM handlers, run.
/// @return 0 on a clean exit, 2 for a bad flag or scene (one line on stderr), 1 for other errors
int roverSimMain(int argc, char** argv);
}  // namespace rover_turn_assist::sim
