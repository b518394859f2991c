#include "rover_turn_assist/sim/rover_sim.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/c167_emulator.h"
#include "rover_turn_assist/sim/laser_model.h"
#include "rover_turn_assist/sim/urg_emulator.h"
#include "rover_turn_assist/sim/world.h"

namespace rover_turn_assist::sim
{
namespace
{
constexpr double TRUTH_PERIOD_S = 0.02;
constexpr double MAX_STALL_S = 10.0;  // a longer "stall" is a typo, not a loaded machine
constexpr double POSE_HISTORY_S = 1.0;
// A host that stops reading must not make rover_sim block or grow without bound: beyond this many
// unsent bytes the oldest are dropped (a real serial line loses them too).
constexpr std::size_t MAX_PENDING_BYTES = 1 << 16;

// One emulated serial device: its pty (absent while "unplugged") and the bytes not yet written.
struct Link
{
  std::string name;  // "urg" or "c167", as in the control commands
  std::string path;
  std::unique_ptr<common::PtyMaster> pty;
  std::string pending;
  double replug_at_s = -1.0;  // >= 0 while unplugged
  bool powered_off = false;   // c167 only: unplugged by a power cycle, powered on at the replug

  void send(const std::string& bytes)
  {
    if (!pty || bytes.empty())
      return;
    pending += bytes;
    if (pending.size() > MAX_PENDING_BYTES)
      pending.erase(0, pending.size() - MAX_PENDING_BYTES);
  }

  void flush()
  {
    while (pty && !pending.empty())
    {
      const ssize_t n = ::write(pty->fd(), pending.data(), pending.size());
      if (n > 0)
        pending.erase(0, static_cast<std::size_t>(n));
      else if (n < 0 && errno == EINTR)
        continue;
      else
        return;  // EAGAIN: the pty buffer is full, try again on the next cycle
    }
  }

  std::string receive()
  {
    std::string bytes;
    if (!pty)
      return bytes;
    char buf[4096];
    std::size_t n;
    while ((n = pty->readSome(buf, sizeof(buf))) > 0)
      bytes.append(buf, n);
    return bytes;
  }
};

struct PoseSample
{
  double t_s;
  Pose2 pose;
};

std::ofstream openOutput(const std::string& path, const char* flag)
{
  std::ofstream out(path, std::ios::trunc);
  if (!out)
    throw ConfigError(std::string("rover_sim: ") + flag + ": cannot write '" + path + "': " + std::strerror(errno));
  return out;
}
}  // namespace

struct RoverSim::Impl
{
  RoverSimOptions options;
  common::VehicleGeometry geometry;
  std::unique_ptr<World> world;
  std::unique_ptr<LaserModel> laser;
  std::unique_ptr<C167Emulator> c167;
  std::unique_ptr<UrgEmulator> urg;
  Link urg_link, c167_link;
  std::ofstream truth_out, scan_truth_out;
  int fifo_fd = -1;
  int fifo_keep_fd = -1;  // our own writer: without one the FIFO reads EOF whenever a writer leaves
  bool created_fifo = false;
  std::string fifo_buffer;
  bool quit = false;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  std::deque<PoseSample> poses;
  double next_truth_s = 0.0;

  double now() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

  // Rover pose at time t (the pose history is linear between 1 ms samples).
  Pose2 poseAt(double t) const
  {
    if (poses.empty())
      return c167->truth().pose;
    if (t >= poses.back().t_s)
      return poses.back().pose;
    if (t <= poses.front().t_s)
      return poses.front().pose;
    std::size_t hi = 1;
    while (poses[hi].t_s < t)
      ++hi;
    const PoseSample& a = poses[hi - 1];
    const PoseSample& b = poses[hi];
    const double u = (t - a.t_s) / (b.t_s - a.t_s);
    const double dyaw = std::remainder(b.pose.yaw_rad - a.pose.yaw_rad, 2.0 * M_PI);
    return Pose2{a.pose.x_m + u * (b.pose.x_m - a.pose.x_m), a.pose.y_m + u * (b.pose.y_m - a.pose.y_m),
                 a.pose.yaw_rad + u * dyaw};
  }

  void scan(double step0_s, UrgRawScan& out)
  {
    // One pose per scan (the middle of the sweep); the tilt is taken per step.
    const Pose2 pose = poseAt(step0_s + UrgGeometry::FRONT_STEP * UrgGeometry::STEP_TIME_S);
    laser->scan(
        pose, [this](double t) { return c167->tiltAt(t); }, step0_s, out);
  }

  void writeTruth(double t)
  {
    if (!truth_out.is_open() || t < next_truth_s)
      return;
    next_truth_s = std::max(next_truth_s + TRUTH_PERIOD_S, t);
    const RoverTruth r = c167->truth();
    char line[320];
    std::snprintf(line, sizeof(line), "%.4f %.5f %.5f %.6f %.5f %.6f %.6f %.6f %.4f %.6f %u\n", t, r.pose.x_m,
                  r.pose.y_m, r.pose.yaw_rad, r.contact.z_m, r.contact.pitch_rad, r.contact.roll_rad, r.tilt_rad,
                  r.speed_mps, r.steering_rad, r.collisions);
    truth_out << line << std::flush;
    if (!truth_out)
      throw IoError("rover_sim: --truth-file: write failed on '" + options.truth_file + "'");
  }

  void unplug(Link& link, double seconds, double t, bool power_cycle = false)
  {
    if (!link.pty)
      return;
    link.pty.reset();  // the host's open slave now reads a hang-up; the symlink is gone
    link.pending.clear();
    link.replug_at_s = t + seconds;
    link.powered_off = power_cycle;
    if (&link == &c167_link)
    {
      if (power_cycle)
        c167->powerCycle(t);
      else
        c167->linkReset();
    }
    std::cerr << "rover_sim: " << link.name << (power_cycle ? " powered off" : " unplugged") << " for " << seconds
              << " s" << std::endl;
  }

  void replugIfDue(Link& link, double t)
  {
    if (link.pty || t < link.replug_at_s)
      return;
    link.pty = std::make_unique<common::PtyMaster>(link.path);
    link.replug_at_s = -1.0;
    if (&link == &urg_link)
      urg->powerCycle(t);
    else if (link.powered_off)
      c167->powerCycle(t);  // power on: the clock counts from here
    else
      c167->linkReset();
    link.powered_off = false;
    std::cerr << "rover_sim: " << link.name << " plugged in again at " << link.path << std::endl;
  }

  void command(const std::string& line, double t)
  {
    std::istringstream in(line);
    std::string verb, device, extra;
    double seconds = -1.0;
    in >> verb;
    if (verb.empty())
      return;
    if (verb == "quit" && !(in >> extra))
    {
      quit = true;
      return;
    }
    if (verb == "unplug" && (in >> device >> seconds) && !(in >> extra) && seconds >= 0.0 &&
        (device == "urg" || device == "c167"))
    {
      unplug(device == "urg" ? urg_link : c167_link, seconds, t);
      return;
    }
    if (verb == "powercycle" && (in >> device >> seconds) && !(in >> extra) && seconds >= 0.0 && device == "c167")
    {
      unplug(c167_link, seconds, t, true);
      return;
    }
    if (verb == "stall" && (in >> seconds) && !(in >> extra) && seconds >= 0.0 && seconds <= MAX_STALL_S)
    {
      // What a loaded machine does to the simulator (the soak saw 0.31 s): nothing is read, written
      // or advanced meanwhile; the hosts' bytes wait in the pseudo-terminals.
      std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
      return;
    }
    double x = 0.0, y = 0.0, radius = 0.0, height = 0.0;
    if (verb == "place_rock" && (in >> x >> y >> radius >> height) && !(in >> extra) && std::isfinite(x) &&
        std::isfinite(y) && radius > 0.0 && height > 0.0)
    {
      // Sunk 2 cm into the ground like the scenes' rocks, so no ray passes under its edge.
      const double z = world->groundHeight(x, y) - 0.02;
      world->addCylinder({"placed_rock", x, y, radius, height + 0.02, z});
      std::cerr << "rover_sim: rock placed at (" << x << ", " << y << "), radius " << radius << " m, " << height
                << " m high" << std::endl;
      return;
    }
    // A typo on the control FIFO must not kill a running test's simulator: report and go on.
    std::cerr << "rover_sim: control fifo: unknown command '" << line
              << "' (expected 'unplug urg|c167 SECONDS', 'powercycle c167 SECONDS', 'stall SECONDS', "
                 "'place_rock X Y RADIUS_M HEIGHT_M' or 'quit')"
              << std::endl;
  }

  void readFifo(double t)
  {
    if (fifo_fd < 0)
      return;
    char buf[512];
    ssize_t n;
    while ((n = ::read(fifo_fd, buf, sizeof(buf))) > 0)
      fifo_buffer.append(buf, static_cast<std::size_t>(n));
    std::size_t eol;
    while ((eol = fifo_buffer.find('\n')) != std::string::npos)
    {
      const std::string line = fifo_buffer.substr(0, eol);
      fifo_buffer.erase(0, eol + 1);
      command(line, t);
    }
  }

  void openFifo(const std::string& path)
  {
    struct stat st
    {};
    if (::stat(path.c_str(), &st) == 0)
    {
      if (!S_ISFIFO(st.st_mode))
        throw ConfigError("rover_sim: --control-fifo: '" + path + "' exists and is not a FIFO");
    }
    else if (::mkfifo(path.c_str(), 0600) == 0)
      created_fifo = true;
    else
      throw ConfigError("rover_sim: --control-fifo: cannot create '" + path + "': " + std::strerror(errno));
    fifo_fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fifo_fd >= 0)
      fifo_keep_fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fifo_fd < 0 || fifo_keep_fd < 0)
      throw ConfigError("rover_sim: --control-fifo: cannot open '" + path + "': " + std::strerror(errno));
  }

  void closeFifo()
  {
    if (fifo_keep_fd >= 0)
      ::close(fifo_keep_fd);
    if (fifo_fd >= 0)
      ::close(fifo_fd);
    if (created_fifo)
      ::unlink(options.control_fifo.c_str());
  }
};

RoverSim::RoverSim(const RoverSimOptions& options) : impl_(std::make_unique<Impl>())
{
  Impl& s = *impl_;
  s.options = options;
  s.geometry = common::vehicleGeometryFromUrdfFile(common::packageFile("urdf/outdoor_merlin.urdf"));
  s.world = World::load(options.scene, s.geometry);
  const Pose2 start = options.has_start_pose ? options.start_pose : s.world->scene().start_pose;
  if (s.world->footprintCollides(start))
    throw ConfigError("rover_sim: --start-pose: the rover would start inside an obstacle of scene '" +
                      s.world->scene().source + "'");
  s.laser = std::make_unique<LaserModel>(s.world.get(), s.geometry, options.laser);
  if (!options.truth_file.empty())
  {
    s.truth_out = openOutput(options.truth_file, "--truth-file");
    s.truth_out << "# t_s x_m y_m yaw_rad z_m pitch_rad roll_rad tilt_rad speed_mps steering_rad collisions"
                << std::endl;
  }
  if (!options.scan_truth_file.empty())
    s.scan_truth_out = openOutput(options.scan_truth_file, "--scan-truth-file");
  try
  {
    if (!options.control_fifo.empty())
      s.openFifo(options.control_fifo);
    const double t = s.now();
    s.c167 = std::make_unique<C167Emulator>(s.geometry, s.world.get(), options.c167, start, t);
    s.urg = std::make_unique<UrgEmulator>(
        options.urg_profile, options.urg_faults, [this](double step0_s, UrgRawScan& out) { impl_->scan(step0_s, out); },
        t);
    if (s.scan_truth_out.is_open())
      s.urg->setScanObserver([this](std::uint32_t stamp_ms, const UrgRawScan& raw) {
        std::ofstream& out = impl_->scan_truth_out;
        out << stamp_ms;
        for (std::uint32_t v : raw)
          out << ' ' << v;
        out << '\n' << std::flush;
      });
    s.urg_link.name = "urg";
    s.urg_link.path = options.urg_link;
    s.urg_link.pty = std::make_unique<common::PtyMaster>(options.urg_link);
    s.c167_link.name = "c167";
    s.c167_link.path = options.c167_link;
    s.c167_link.pty = std::make_unique<common::PtyMaster>(options.c167_link);
  }
  catch (...)
  {
    s.closeFifo();
    throw;
  }
}

RoverSim::~RoverSim() { impl_->closeFifo(); }

void RoverSim::run(const std::function<bool()>& keep_running)
{
  Impl& s = *impl_;
  while (keep_running() && !s.quit)
  {
    pollfd fds[3];
    nfds_t n = 0;
    for (Link* link : {&s.urg_link, &s.c167_link})
      if (link->pty)
        fds[n++] = pollfd{link->pty->fd(), POLLIN, 0};
    if (s.fifo_fd >= 0)
      fds[n++] = pollfd{s.fifo_fd, POLLIN, 0};
    // EINTR (a signal) just ends this cycle early; keep_running() decides.
    ::poll(fds, n, 1);

    const double t = s.now();
    const std::string from_urg = s.urg_link.receive();
    if (!from_urg.empty())
      s.urg_link.send(s.urg->receive(from_urg, t));
    const std::string from_c167 = s.c167_link.receive();
    if (!from_c167.empty())
      s.c167_link.send(s.c167->receive(from_c167, t));
    // The C167 first, so that scans made in this cycle see the rover's latest pose and servo angle.
    s.c167_link.send(s.c167->advance(t));
    s.poses.push_back(PoseSample{t, s.c167->truth().pose});
    while (s.poses.size() > 2 && s.poses.front().t_s < t - POSE_HISTORY_S)
      s.poses.pop_front();
    // While unplugged the sensor has no power: nothing to advance until powerCycle().
    if (s.urg_link.pty)
      s.urg_link.send(s.urg->advance(t));
    s.urg_link.flush();
    s.c167_link.flush();
    s.writeTruth(t);
    s.readFifo(t);
    s.replugIfDue(s.urg_link, t);
    s.replugIfDue(s.c167_link, t);
  }
}

namespace
{
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }
}  // namespace

int roverSimMain(int argc, char** argv)
{
  try
  {
    // roslaunch appends remappings such as __name:=rover_sim and __log:=...; they are not ours.
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]).find(":=") == std::string::npos)
        args.emplace_back(argv[i]);
    const RoverSimOptions options = parseRoverSimArgs(args);
    if (options.help)
    {
      std::cout << roverSimUsage();
      return 0;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    // A host closing its end must not kill us with SIGPIPE (writes report EIO instead).
    std::signal(SIGPIPE, SIG_IGN);
    RoverSim sim(options);
    std::cerr << "rover_sim: scene '" << options.scene << "', URG at " << options.urg_link << ", C167 at "
              << options.c167_link << std::endl;
    sim.run([] { return g_stop == 0; });
    return 0;
  }
  catch (const ConfigError& e)
  {
    std::cerr << e.what() << std::endl;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "rover_sim: " << e.what() << std::endl;
    return 1;
  }
}
}  // namespace rover_turn_assist::sim
