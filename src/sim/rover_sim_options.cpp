#include "rover_turn_assist/sim/rover_sim_options.h"

#include <cmath>
#include <cstdlib>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::sim
{
namespace
{
constexpr double DEG = M_PI / 180.0;

[[noreturn]] void fail(const std::string& flag, const std::string& what)
{
  throw ConfigError("rover_sim: " + flag + ": " + what + " (see --help)");
}

double toNumber(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    fail(flag, "expected a number, got '" + text + "'");
  return v;
}

double inRange(const std::string& flag, const std::string& text, double lo, double hi)
{
  const double v = toNumber(flag, text);
  if (v < lo || v > hi)
    fail(flag, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'");
  return v;
}
}  // namespace

std::string roverSimUsage()
{
  return "usage: rover_sim --scene NAME|PATH --urg-link PATH --c167-link PATH\n"
         "          [--urg-profile ug01|classic] [--truth-file PATH] [--scan-truth-file PATH]\n"
         "          [--control-fifo PATH] [--start-pose X,Y,YAW_DEG] [--seed N]\n"
         "          [--range-noise-m S] [--no-mixed-pixels] [--range-gain-error G] [--range-offset-error-m O]\n"
         "          [--max-incidence-deg D]\n"
         "          [--mount-roll-deg D] [--mount-yaw-deg D] [--clock-drift-ppm P] [--initial-clock-ms MS]\n"
         "          [--checksum-corruption-rate R] [--truncation-rate R] [--garbage-rate R]\n"
         "          [--stuck-tm] [--stuck-streaming] [--vv-quirk]\n";
}

RoverSimOptions parseRoverSimArgs(const std::vector<std::string>& args)
{
  RoverSimOptions o;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& flag = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        fail(flag, "needs a value");
      return args[++i];
    };
    if (flag == "-h" || flag == "--help")
      o.help = true;
    else if (flag == "--scene")
      o.scene = value();
    else if (flag == "--urg-link")
      o.urg_link = value();
    else if (flag == "--c167-link")
      o.c167_link = value();
    else if (flag == "--urg-profile")
    {
      const std::string& p = value();
      if (p == "ug01")
        o.urg_profile = UrgProfile::Ug01;
      else if (p == "classic")
        o.urg_profile = UrgProfile::Classic;
      else
        fail(flag, "expected 'ug01' or 'classic', got '" + p + "'");
    }
    else if (flag == "--truth-file")
      o.truth_file = value();
    else if (flag == "--scan-truth-file")
      o.scan_truth_file = value();
    else if (flag == "--control-fifo")
      o.control_fifo = value();
    else if (flag == "--start-pose")
    {
      const std::string& text = value();
      std::vector<std::string> parts(1);
      for (char c : text)
      {
        if (c == ',')
          parts.emplace_back();
        else
          parts.back().push_back(c);
      }
      if (parts.size() != 3)
        fail(flag, "expected X,Y,YAW_DEG, got '" + text + "'");
      o.start_pose = Pose2{toNumber(flag, parts[0]), toNumber(flag, parts[1]), toNumber(flag, parts[2]) * DEG};
      o.has_start_pose = true;
    }
    else if (flag == "--seed")
    {
      const double v = inRange(flag, value(), 0.0, 4294967295.0);
      if (v != std::floor(v))
        fail(flag, "expected a whole number");
      o.seed = static_cast<std::uint32_t>(v);
    }
    else if (flag == "--range-noise-m")
      o.laser.range_noise_m = inRange(flag, value(), 0.0, 1.0);
    else if (flag == "--max-incidence-deg")
      o.laser.max_incidence_rad = inRange(flag, value(), 1.0, 90.0) * DEG;
    else if (flag == "--no-mixed-pixels")
      o.laser.mixed_pixels = false;
    else if (flag == "--range-gain-error")
      o.laser.range_gain = inRange(flag, value(), 0.5, 2.0);
    else if (flag == "--range-offset-error-m")
      o.laser.range_offset_m = inRange(flag, value(), -1.0, 1.0);
    else if (flag == "--mount-roll-deg")
      o.laser.mount_roll_rad = inRange(flag, value(), -45.0, 45.0) * DEG;
    else if (flag == "--mount-yaw-deg")
      o.laser.mount_yaw_rad = inRange(flag, value(), -45.0, 45.0) * DEG;
    else if (flag == "--clock-drift-ppm")
      o.urg_faults.clock_drift_ppm = inRange(flag, value(), -1e5, 1e5);
    else if (flag == "--initial-clock-ms")
      o.urg_faults.initial_clock_ms = inRange(flag, value(), 0.0, 16777215.0);
    else if (flag == "--checksum-corruption-rate")
      o.urg_faults.checksum_corruption_rate = inRange(flag, value(), 0.0, 1.0);
    else if (flag == "--truncation-rate")
      o.urg_faults.truncation_rate = inRange(flag, value(), 0.0, 1.0);
    else if (flag == "--garbage-rate")
      o.urg_faults.garbage_rate = inRange(flag, value(), 0.0, 1.0);
    else if (flag == "--stuck-tm")
      o.urg_faults.stuck_tm_mode = true;
    else if (flag == "--stuck-streaming")
      o.urg_faults.stuck_streaming = true;
    else if (flag == "--vv-quirk")
      o.urg_faults.vv_quirk = true;
    else
      fail(flag, "unknown flag");
  }
  if (o.help)
    return o;
  if (o.scene.empty())
    fail("--scene", "is required");
  if (o.urg_link.empty())
    fail("--urg-link", "is required");
  if (o.c167_link.empty())
    fail("--c167-link", "is required");
  if (o.urg_link == o.c167_link)
    fail("--c167-link", "must differ from --urg-link");
  o.laser.seed = o.seed;
  o.urg_faults.seed = o.seed;
  o.c167.seed = o.seed;
  return o;
}
}  // namespace rover_turn_assist::sim
