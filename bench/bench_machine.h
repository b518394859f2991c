#pragma once
/// @file The machine line every benchmark writes beside its figures.
#include <sys/utsname.h>

#include <fstream>
#include <string>

namespace rover_turn_assist::bench
{
/// Kernel, CPU model and the 1-minute load average: the load tells a reader whether other work
/// shared the cores during the run.
inline std::string machineDescription()
{
  utsname u{};
  uname(&u);
  std::string cpu = "unknown cpu";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0)
    {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::string load;
  std::getline(std::ifstream("/proc/loadavg") >> std::ws, load);
  return std::string(u.sysname) + " " + u.release + " " + u.machine + "; " + cpu + "; load average " +
         load.substr(0, load.find(' '));
}
}  // namespace rover_turn_assist::bench
