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
#include "rover_turn_assist/scip/tilt_scan_config.h"

namespace rover_turn_assist::nodes
{
// The core's names, as the node's code uses them.
using scip::sweepAngles;
using scip::SweepPlan;
using scip::SweepPlanNames;
using scip::TILT_PARAMETER_NAMES;
using scip::TiltMode;
using scip::tiltModeFromName;
using scip::URG_NOMINAL_SCAN_PERIOD_S;
using scip::UrgTiltScanConfig;
using scip::validateSweepPlan;

/// Read and validate every private parameter (the tilt range defaults to and is bounded by the
/// URDF's tilt_joint limits in nh's robot_description). @throw ConfigError naming the parameter.
UrgTiltScanConfig readConfig(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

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
