#include "rover_turn_assist/scip/tilt_scan_config.h"

#include <algorithm>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::scip
{
TiltMode tiltModeFromName(const std::string& name)
{
  if (name == "stop_and_scan")
    return TiltMode::STOP_AND_SCAN;
  if (name == "continuous")
    return TiltMode::CONTINUOUS;
  throw ConfigError("tilt mode must be stop_and_scan or continuous, not '" + name + "'");
}

SweepPlan validateSweepPlan(SweepPlan p, double limit_min_rad, double limit_max_rad, double scan_period_s,
                            const SweepPlanNames& names)
{
  auto fail = [&](const std::string& what) { throw ConfigError(names.prefix + what); };
  if (!std::isfinite(p.min_rad) || !std::isfinite(p.max_rad))
    fail(names.range + " must be finite");
  if (p.min_rad > p.max_rad)
    fail(names.range + ": minimum " + std::to_string(p.min_rad) + " rad exceeds the maximum " +
         std::to_string(p.max_rad) + " rad");
  if (p.min_rad < limit_min_rad - 1e-9 || p.max_rad > limit_max_rad + 1e-9)
    fail(names.range + " [" + std::to_string(p.min_rad) + ", " + std::to_string(p.max_rad) +
         "] rad exceeds the URDF's tilt_joint limits [" + std::to_string(limit_min_rad) + ", " +
         std::to_string(limit_max_rad) + "] rad");
  if (!(p.step_rad > 1e-4) || !std::isfinite(p.step_rad))
    fail(names.step + " must be > 1e-4 rad, not " + std::to_string(p.step_rad));
  if (p.mode == TiltMode::CONTINUOUS)
  {
    if (!std::isfinite(p.rate_rad_s) || p.rate_rad_s < 0.0)
      fail(names.rate + " must be > 0 rad/s, not " + std::to_string(p.rate_rad_s));
    if (p.rate_rad_s == 0.0)
      p.rate_rad_s = p.step_rad / scan_period_s;
    // The sensor delivers one scan line per scan period: at this rate lines lie rate x period apart.
    const double spacing = p.rate_rad_s * scan_period_s;
    if (p.step_rad < 0.99 * spacing)  // 1 %: the motor speed in PP is nominal
      fail(names.step + " " + std::to_string(p.step_rad) + " rad is finer than the sensor delivers at " + names.rate +
           " " + std::to_string(p.rate_rad_s) + " rad/s (one scan per " + std::to_string(scan_period_s) +
           " s: " + std::to_string(spacing) + " rad)");
  }
  return p;
}

void UrgTiltScanConfig::validate() const
{
  if (port.empty())
    throw ConfigError("parameter ~port must not be empty");
  // The URG-04LX's RS-232 rates that termios can set [SPEC p4] (250k/750k have no termios speed).
  if (baud != 19200 && baud != 57600 && baud != 115200 && baud != 500000)
    throw ConfigError("parameter ~baud must be 19200, 57600, 115200 or 500000, not " + std::to_string(baud));
  if (frame_id.empty())
    throw ConfigError("parameter ~frame_id must not be empty");
  common::requireFinite(angle_min, "parameter ~angle_min");
  common::requireFinite(angle_max, "parameter ~angle_max");
  if (angle_min < -M_PI - 1e-9 || angle_max > M_PI + 1e-9 || angle_min >= angle_max)
    throw ConfigError("parameters ~angle_min/~angle_max must satisfy -pi <= angle_min < angle_max <= pi");
  if (cluster < 1 || cluster > 99)
    throw ConfigError("parameter ~cluster must be 1..99, not " + std::to_string(cluster));
  common::requireFinite(range.gain, "parameter ~range_gain");
  common::requireFinite(range.offset_m, "parameter ~range_offset");
  if (range.gain <= 0.5 || range.gain >= 2.0)
    throw ConfigError("parameter ~range_gain must lie in (0.5, 2)");
  if (std::fabs(range.offset_m) >= 1.0)
    throw ConfigError("parameter ~range_offset must lie in (-1, 1) m");
  common::requireFinite(time_offset_s, "parameter ~time_offset_s");
  if (std::fabs(time_offset_s) >= 1.0)
    throw ConfigError("parameter ~time_offset_s must lie in (-1, 1) s");
  if (interval < 0 || interval > 9)
    throw ConfigError("parameter ~interval must be 0..9");
  if (!(reply_timeout_s > 0.0) || reply_timeout_s > 10.0)
    throw ConfigError("parameter ~reply_timeout_s must lie in (0, 10] s");
  if (clock_sync_rounds < 1 || clock_sync_rounds > 100)
    throw ConfigError("parameter ~clock_sync_rounds must be 1..100");
  if (error_limit < 0)
    throw ConfigError("parameter ~error_limit must be >= 0");
  if (!(reconnect_interval_s > 0.0) || reconnect_interval_s > 10.0)
    throw ConfigError("parameter ~reconnect_interval_s must lie in (0, 10] s");
  if (!tilt_enabled)
    return;
  if (tilt_joint.empty())
    throw ConfigError("parameter ~tilt/joint must not be empty");
  common::requireFinite(tilt_min_angle, "parameter ~tilt/min_angle");
  common::requireFinite(tilt_max_angle, "parameter ~tilt/max_angle");
  if (tilt_rate_set && !(tilt_rate_rad_s > 0.0))
    throw ConfigError("parameter ~tilt/rate_rad_s must be > 0 rad/s (omit it to derive it from ~tilt/step)");
  validateSweepPlan(defaultPlan(), tilt_limit_min, tilt_limit_max, URG_NOMINAL_SCAN_PERIOD_S, TILT_PARAMETER_NAMES);
  if (!(tilt_settle_time >= 0.0) || tilt_settle_time > 10.0)
    throw ConfigError("parameter ~tilt/settle_time must lie in [0, 10] s");
  if (!(tilt_tolerance_rad > 0.0) || tilt_tolerance_rad > 0.2)
    throw ConfigError("parameter ~tilt/tolerance_rad must lie in (0, 0.2] rad");
  if (!(tilt_timeout_s > 0.0) || tilt_timeout_s > 60.0)
    throw ConfigError("parameter ~tilt/timeout_s must lie in (0, 60] s");
}

std::vector<double> sweepAngles(double min_rad, double max_rad, double step_rad, bool descending)
{
  std::vector<double> angles;
  const auto n = static_cast<long>(std::floor((max_rad - min_rad) / step_rad + 1e-9));
  for (long i = 0; i <= n; ++i)
    angles.push_back(min_rad + static_cast<double>(i) * step_rad);
  if (max_rad - angles.back() > 1e-9)
    angles.push_back(max_rad);
  if (descending)
    std::reverse(angles.begin(), angles.end());
  return angles;
}
}  // namespace rover_turn_assist::scip
