#pragma once
/// @file urg_tilt_scan_node: URG-04LX driver with stop-and-scan and continuous nodding tilt sweeps
/// (docs/scip.md).
#include <actionlib/server/action_server.h>
#include <ros/ros.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <rover_turn_assist/SweepAction.h>
#include <rover_turn_assist/SweepInfo.h>

#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/scip/clock_offset.h"
#include "rover_turn_assist/scip/device.h"
#include "rover_turn_assist/scip/range_mapping.h"

namespace rover_turn_assist::nodes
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

/// The node's private parameters after validation (names and units: docs/scip.md).
struct UrgTiltScanConfig
{
  std::string port = "/dev/ttyACM0";
  int baud = 19200;  ///< [bit/s], RS-232 only (no effect over USB)
  std::string frame_id = "laser";
  double angle_min = -M_PI;  ///< [rad], clipped to PP's AMIN
  double angle_max = M_PI;   ///< [rad], clipped to PP's AMAX
  int cluster = 1;
  scip::RangeMapping range;        ///< range_gain, range_offset [m], error6_as_inf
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

/// Read and validate every private parameter (the tilt range defaults to and is bounded by the
/// URDF's tilt_joint limits in nh's robot_description). @throw ConfigError naming the parameter.
UrgTiltScanConfig readConfig(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

/// Tilt angles of one sweep from min to max (inclusive) in steps of step [rad]; the last step is
/// shortened to end exactly at max. Reversed when descending.
std::vector<double> sweepAngles(double min_rad, double max_rad, double step_rad, bool descending);

/// The driver: a device thread (connect, stream, publish, reconnect) and, in tilt mode, a sweep
/// thread (command the servo, wait until settled, take the first scan measured after settling).
class UrgTiltScanNode
{
public:
  /// @throw ConfigError for an invalid parameter (before any device or topic is touched).
  UrgTiltScanNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~UrgTiltScanNode();
  UrgTiltScanNode(const UrgTiltScanNode&) = delete;
  UrgTiltScanNode& operator=(const UrgTiltScanNode&) = delete;

  /// Serve until ROS shuts down.
  /// @throw ConfigError if ~angle_min..~angle_max turned out not to overlap the sensor's field of
  ///        view (known only from PP after connecting); the node then shuts itself down.
  void run();

private:
  struct ScanSlot  // one scan the sweep thread waits for
  {
    bool pending = false;
    bool done = false;
    ros::Time not_before;
    sensor_msgs::LaserScan scan;
  };
  struct ScanWindow  // continuous mode: every scan whose first ray lies in [start, end) is published
  {
    bool open = false;
    ros::Time start, end;     // end zero while the servo still moves
    bool passed_end = false;  // a scan starting at or after end arrived: the window is complete
    std::uint32_t count = 0;
    ros::Time first_stamp, last_stamp;
    double scan_time_s = 0.0;
    double last_ray_offset_s = 0.0;
  };

  void deviceLoop();
  void connect();
  void disconnect(const std::string& why);
  void handleScan(const scip::RawScan& raw);
  void sweepLoop();
  using SweepServer = actionlib::ActionServer<SweepAction>;
  bool runSweep(const SweepPlan& plan, bool descending, SweepInfo& info);
  bool sweepActive() const;  // running and not cancelled
  void stopServo();
  void reportProgress(std::uint32_t done, std::uint32_t expected, double time_left_s);
  SweepPlan planFromGoal(const SweepGoal& goal) const;  // @throw ConfigError
  void onSweepGoal(SweepServer::GoalHandle gh);
  void onSweepCancel(SweepServer::GoalHandle gh);
  void finishGoal(bool ok, const SweepInfo& info, const std::string& why);
  bool runContinuousSweep(const SweepPlan& plan, bool descending, SweepInfo& info);
  bool commandTilt(double angle_rad);
  bool commandTiltWithin(double angle_rad, const ros::WallTime& give_up);  // tries again until give_up
  bool waitForAngle(double angle_rad, const ros::Time& commanded, std::unique_lock<std::mutex>& lock);
  // Command the angle and wait for it; lock (on mutex_, not held) is held on return.
  bool moveTo(double angle_rad, std::unique_lock<std::mutex>& lock);
  bool takeScanAt(double angle_rad, sensor_msgs::LaserScan& scan);
  bool waitForJointStateAfter(const ros::Time& t, std::unique_lock<std::mutex>& lock, const ros::WallTime& deadline);
  bool startSweep(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void jointStates(const sensor_msgs::JointState::ConstPtr& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  bool sleepFor(double seconds);  // @return false if shutting down

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  UrgTiltScanConfig config_;
  ros::Publisher scan_pub_;
  ros::Publisher sweep_pub_;
  ros::ServiceServer start_sweep_srv_;
  ros::ServiceClient set_tilt_client_;
  ros::Subscriber joint_sub_;
  diagnostic_updater::Updater updater_;
  double min_freq_ = 9.5;
  double max_freq_ = 10.5;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> freq_;

  // Device thread only.
  std::unique_ptr<common::SerialPort> port_;
  std::unique_ptr<scip::Device> device_;
  scip::ClockOffsetEstimator clock_;
  scip::ScanRequest request_;
  sensor_msgs::LaserScan scan_template_;
  int consecutive_errors_ = 0;
  bool ever_connected_ = false;

  std::atomic<bool> running_{true};
  std::atomic<bool> connected_{false};
  std::atomic<std::uint64_t> scans_published_{0}, checksum_errors_{0}, timeouts_{0}, protocol_errors_{0}, io_errors_{0},
      reconnects_{0}, error_rays_{0}, clock_resets_{0}, sweeps_done_{0}, sweeps_aborted_{0}, tilt_failures_{0},
      goals_rejected_{0};

  std::mutex info_mutex_;  // strings shown in diagnostics
  std::string vendor_, product_, firmware_, serial_, sensor_state_, last_error_, fatal_error_;
  std::atomic<double> clock_bound_s_{0.0};
  std::atomic<double> scan_period_s_{URG_NOMINAL_SCAN_PERIOD_S};  // from PP once connected

  std::mutex mutex_;  // sweep coordination
  std::condition_variable cv_;
  ScanSlot slot_;
  ScanWindow window_;
  bool sweep_requested_ = false;
  bool have_joint_ = false;
  double joint_position_ = 0.0;
  ros::Time joint_received_;
  ros::Time joint_stamp_;  // header stamp of the latest tilt joint state (what tf interpolates)
  std::uint32_t sweep_id_ = 0;
  bool sweeping_ = false;
  bool goal_pending_ = false;  // accepted, not yet started
  SweepPlan goal_plan_;
  ros::WallTime goal_received_;

  std::mutex goal_mutex_;  // the action's goal; taken before mutex_ when both are needed
  std::unique_ptr<SweepServer> sweep_server_;
  SweepServer::GoalHandle goal_;
  bool goal_active_ = false;
  std::atomic<bool> cancel_{false};

  std::thread device_thread_;
  std::thread sweep_thread_;
};
}  // namespace rover_turn_assist::nodes
