#pragma once
/// @file urg_tilt_scan_node's parameters and sweep plans, checked without ROS (docs/scip.md);
/// the node reads them in readConfig().
#include <cmath>
#include <string>
#include <vector>

#include "rover_turn_assist/scip/range_mapping.h"

namespace rover_turn_assist::scip
{
/// How a sweep tilts the laser.
enum class TiltMode
{
  STOP_AND_SCAN,  ///< servo at rest for each scan (thesis)
  CONTINUOUS,     ///< servo at a constant rate while the sensor streams; every ray at its own tilt
};

/// The URG-04LX's nominal scan period (600 rpm) [s]; PP's motor speed replaces it once connected.
constexpr double URG_NOMINAL_SCAN_PERIOD_S = 0.1;

/// One sweep's tilt motion. The driver's parameters give the default one.
struct SweepPlan
{
  TiltMode mode = TiltMode::STOP_AND_SCAN;
  double min_rad = 0.0;
  double max_rad = 0.0;
  double step_rad = M_PI / 180.0;  ///< stop_and_scan: angle step; continuous: wanted scan-line spacing
  double rate_rad_s = 0.0;         ///< continuous: servo rate; 0 = step_rad per scan period
};

/// How a plan's values are called where they came from (parameters or a sweep goal).
struct SweepPlanNames
{
  std::string prefix;  ///< e.g. "parameter " or "sweep goal: "
  std::string range, step, rate;
};

/// Check a sweep plan against the tilt joint's limits and the sensor's scan period; fills in a
/// derived rate. @throw ConfigError with one line naming the bad value.
SweepPlan validateSweepPlan(SweepPlan plan, double limit_min_rad, double limit_max_rad, double scan_period_s,
                            const SweepPlanNames& names);

/// "stop_and_scan" / "continuous". @throw ConfigError for any other name.
TiltMode tiltModeFromName(const std::string& name);

/// The names of the ~tilt/* parameters, for validateSweepPlan() on the node's default plan.
inline const SweepPlanNames TILT_PARAMETER_NAMES{"parameter ", "~tilt/min_angle..~tilt/max_angle", "~tilt/step",
                                                 "~tilt/rate_rad_s"};

/// The node's private parameters after validation (names and units: docs/scip.md).
struct UrgTiltScanConfig
{
  std::string port = "/dev/ttyACM0";
  int baud = 19200;  ///< [bit/s], RS-232 only (no effect over USB)
  std::string frame_id = "laser";
  double angle_min = -M_PI;  ///< [rad], clipped to PP's AMIN
  double angle_max = M_PI;   ///< [rad], clipped to PP's AMAX
  int cluster = 1;
  RangeMapping range;              ///< range_gain, range_offset [m], error6_as_inf
  double time_offset_s = 0.0;      ///< added to every stamp
  bool timestamp_at_rear = false;  ///< sensor clock latched at the rear (urg_node) instead of step 0
  int interval = 0;                ///< streaming: scans skipped between published ones
  double reply_timeout_s = 1.0;
  int clock_sync_rounds = 10;
  int error_limit = 4;  ///< consecutive failures before the port is reopened
  double reconnect_interval_s = 0.5;
  bool tilt_enabled = false;
  std::string tilt_joint = "tilt_joint";
  double tilt_min_angle = 0.0;      ///< [rad], positive = laser pitched up
  double tilt_max_angle = 0.0;      ///< [rad]
  double tilt_step = M_PI / 180.0;  ///< [rad]
  TiltMode tilt_mode = TiltMode::STOP_AND_SCAN;
  double tilt_rate_rad_s = 0.0;   ///< continuous: servo rate; 0 = tilt_step per scan period
  bool tilt_rate_set = false;     ///< ~tilt/rate_rad_s given (else derived per sweep from its spacing)
  double tilt_limit_min = -M_PI;  ///< [rad] URDF tilt_joint limits (the configured range without a URDF)
  double tilt_limit_max = M_PI;
  double tilt_settle_time = 0.3;  ///< [s] after joint_states reports the angle
  double tilt_tolerance_rad = 0.01;
  double tilt_timeout_s = 5.0;  ///< for the servo to reach an angle, and for the scan after it
  bool sweep_on_start = false;
  bool continuous_sweeps = false;

  SweepPlan defaultPlan() const { return {tilt_mode, tilt_min_angle, tilt_max_angle, tilt_step, tilt_rate_rad_s}; }
  /// @throw ConfigError naming the first bad parameter (the tilt ones only with tilt_enabled).
  void validate() const;
};

/// Tilt angles of one sweep from min to max (inclusive) in steps of step [rad]; the last step is
/// shortened to end exactly at max. Reversed when descending.
std::vector<double> sweepAngles(double min_rad, double max_rad, double step_rad, bool descending);
}  // namespace rover_turn_assist::scip
