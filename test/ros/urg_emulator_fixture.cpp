// Test fixture for the urg_* rostests: serves the URG-04LX emulator on a pseudo-terminal with
// rover_sim's URG options (DEVELOPING.md), and a synthetic scan pattern that differs in every
// scan so a test can match published scans with the --scan-truth-file lines.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace
{
volatile std::sig_atomic_t stop = 0;
void onSignal(int) { stop = 1; }

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Ranges vary with the scan index k and the step; some steps carry error codes 0 and 7.
void pattern(double step0_s, rover_turn_assist::sim::UrgRawScan& raw)
{
  const auto k = static_cast<long>(step0_s * 10.0 + 0.5);
  for (std::size_t s = 0; s < raw.size(); ++s)
  {
    const long i = static_cast<long>(s);
    if ((i + k) % 97 == 0)
      raw[s] = 0;
    else if ((i + k) % 89 == 0)
      raw[s] = 7;
    else
      raw[s] = static_cast<std::uint32_t>(300 + (i * 37 + k * 101) % 4000);
  }
}

int usage(const std::string& msg)
{
  std::cerr << "urg_emulator_fixture: " << msg
            << "\nusage: urg_emulator_fixture --urg-link PATH [--urg-profile classic|ug01] [--scan-truth-file PATH]"
               " [--checksum-corruption-rate R] [--truncation-rate R] [--garbage-rate R] [--stuck-streaming]"
               " [--vv-quirk] [--stuck-tm] [--control-fifo PATH] [--seed N]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv)
{
  using rover_turn_assist::common::PtyMaster;
  using namespace rover_turn_assist::sim;
  std::string link, truth_path, fifo_path;
  UrgProfile profile = UrgProfile::Ug01;
  UrgFaults faults;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.rfind("__", 0) == 0)
      continue;  // roslaunch's __name:= / __log:= remappings
    if (a == "--stuck-streaming" || a == "--vv-quirk" || a == "--stuck-tm")
    {
      (a == "--stuck-streaming" ? faults.stuck_streaming
       : a == "--vv-quirk"      ? faults.vv_quirk
                                : faults.stuck_tm_mode) = true;
      continue;
    }
    if (i + 1 >= argc)
      return usage("missing value for " + a);
    const std::string v = argv[++i];
    if (a == "--urg-link")
      link = v;
    else if (a == "--urg-profile" && (v == "classic" || v == "ug01"))
      profile = v == "classic" ? UrgProfile::Classic : UrgProfile::Ug01;
    else if (a == "--scan-truth-file")
      truth_path = v;
    else if (a == "--checksum-corruption-rate")
      faults.checksum_corruption_rate = std::atof(v.c_str());
    else if (a == "--truncation-rate")
      faults.truncation_rate = std::atof(v.c_str());
    else if (a == "--garbage-rate")
      faults.garbage_rate = std::atof(v.c_str());
    else if (a == "--control-fifo")
      fifo_path = v;
    else if (a == "--seed")
      faults.seed = static_cast<std::uint32_t>(std::atol(v.c_str()));
    else
      return usage("unknown option " + a + " " + v);
  }
  if (link.empty())
    return usage("--urg-link is required");
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  std::ofstream truth;
  if (!truth_path.empty())
    truth.open(truth_path);
  int fifo = -1;
  if (!fifo_path.empty())
  {
    ::mkfifo(fifo_path.c_str(), 0600);
    fifo = ::open(fifo_path.c_str(), O_RDWR | O_NONBLOCK);  // RDWR: no EOF while no writer is open
  }
  try
  {
    auto pty = std::make_unique<PtyMaster>(link);
    UrgEmulator emu(profile, faults, pattern, now());
    emu.setScanObserver([&](std::uint32_t ts, const UrgRawScan& raw) {
      if (!truth.is_open())
        return;
      truth << ts;
      for (const auto v : raw)
        truth << ' ' << v;
      truth << '\n';
      truth.flush();
    });
    std::string commands;
    char buf[512];
    while (!stop)
    {
      const std::size_t n = pty->readSome(buf, sizeof buf);
      const std::string out = emu.receive(std::string_view(buf, n), now());
      if (!out.empty())
        pty->writeAll(out);
      if (fifo >= 0)
      {
        const ssize_t m = ::read(fifo, buf, sizeof buf);
        if (m > 0)
          commands.append(buf, static_cast<std::size_t>(m));
        std::size_t lf;
        while ((lf = commands.find('\n')) != std::string::npos)
        {
          std::istringstream cmd(commands.substr(0, lf));
          commands.erase(0, lf + 1);
          std::string verb, what;
          double seconds = 0;
          cmd >> verb >> what >> seconds;
          if (verb == "quit")
            stop = 1;
          else if (verb == "unplug" && what == "urg")
          {
            pty.reset();  // the host sees a hang-up
            std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
            emu.powerCycle(now());
            pty = std::make_unique<PtyMaster>(link);
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "urg_emulator_fixture: " << e.what() << "\n";
    return 1;
  }
  if (!fifo_path.empty())
    ::unlink(fifo_path.c_str());
  return 0;
}
