#include "rover_turn_assist/nodes/urg_tilt_scan_node.h"

#include <rover_turn_assist/SetTilt.h>
#include <rover_turn_assist/SweepInfo.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/nodes/params.h"

namespace rover_turn_assist::nodes
{
namespace
{
double hostNow() { return ros::Time::now().toSec(); }

// robot_state_publisher skips joint states closer than 1/publish_frequency (default 50 Hz) to the
// last one it published.
constexpr double STATE_PUBLISHER_PERIOD_S = 0.02;
// Continuous mode streams servo set-points at the C167's telemetry rate (50 Hz): the servo slews
// to each within about a millisecond, so its angle stays within one set-point increment
// (rate / 50 Hz) of the constant-rate ramp, and every set-point shows in joint_states.
constexpr double SETPOINT_PERIOD_S = 0.02;
// A sweep goal that arrives while the laser is (re)connecting waits this long before it is aborted.
constexpr double GOAL_CONNECT_WAIT_S = 10.0;
}  // namespace

UrgTiltScanConfig readConfig(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
{
  UrgTiltScanConfig c;
  rejectUnknownParams(pnh, {"port",
                            "baud",
                            "frame_id",
                            "angle_min",
                            "angle_max",
                            "cluster",
                            "range_gain",
                            "range_offset",
                            "error6_as_inf",
                            "time_offset_s",
                            "timestamp_at_rear",
                            "interval",
                            "reply_timeout_s",
                            "clock_sync_rounds",
                            "error_limit",
                            "reconnect_interval_s",
                            "tilt/enabled",
                            "tilt/joint",
                            "tilt/step",
                            "tilt/mode",
                            "tilt/rate_rad_s",
                            "tilt/settle_time",
                            "tilt/tolerance_rad",
                            "tilt/timeout_s",
                            "sweep_on_start",
                            "continuous_sweeps",
                            "tilt/min_angle",
                            "tilt/max_angle"});
  readParam(pnh, "port", c.port);
  readParam(pnh, "baud", c.baud);
  readParam(pnh, "frame_id", c.frame_id);
  readParam(pnh, "angle_min", c.angle_min);
  readParam(pnh, "angle_max", c.angle_max);
  readParam(pnh, "cluster", c.cluster);
  readParam(pnh, "range_gain", c.range.gain);
  readParam(pnh, "range_offset", c.range.offset_m);
  readParam(pnh, "error6_as_inf", c.range.error6_as_inf);
  readParam(pnh, "time_offset_s", c.time_offset_s);
  readParam(pnh, "timestamp_at_rear", c.timestamp_at_rear);
  readParam(pnh, "interval", c.interval);
  readParam(pnh, "reply_timeout_s", c.reply_timeout_s);
  readParam(pnh, "clock_sync_rounds", c.clock_sync_rounds);
  readParam(pnh, "error_limit", c.error_limit);
  readParam(pnh, "reconnect_interval_s", c.reconnect_interval_s);
  readParam(pnh, "tilt/enabled", c.tilt_enabled);
  readParam(pnh, "tilt/joint", c.tilt_joint);
  readParam(pnh, "tilt/step", c.tilt_step);
  std::string mode = "stop_and_scan";
  readParam(pnh, "tilt/mode", mode);
  const bool have_rate = pnh.hasParam("tilt/rate_rad_s");
  readParam(pnh, "tilt/rate_rad_s", c.tilt_rate_rad_s);
  readParam(pnh, "tilt/settle_time", c.tilt_settle_time);
  readParam(pnh, "tilt/tolerance_rad", c.tilt_tolerance_rad);
  readParam(pnh, "tilt/timeout_s", c.tilt_timeout_s);
  readParam(pnh, "sweep_on_start", c.sweep_on_start);
  readParam(pnh, "continuous_sweeps", c.continuous_sweeps);

  // Tilt range: the URDF's tilt_joint limits are the default and the bound (never repeated here).
  std::string urdf;
  const bool have_urdf = nh.getParam("robot_description", urdf) && !urdf.empty();
  if (have_urdf)
  {
    const common::VehicleGeometry g = common::vehicleGeometryFromUrdf(urdf);
    c.tilt_limit_min = c.tilt_min_angle = g.tilt_min_rad;
    c.tilt_limit_max = c.tilt_max_angle = g.tilt_max_rad;
  }
  const bool have_min = pnh.hasParam("tilt/min_angle"), have_max = pnh.hasParam("tilt/max_angle");
  readParam(pnh, "tilt/min_angle", c.tilt_min_angle);
  readParam(pnh, "tilt/max_angle", c.tilt_max_angle);
  if (c.tilt_enabled)
  {
    if (!have_urdf && (!have_min || !have_max))
      throw ConfigError("parameters ~tilt/min_angle and ~tilt/max_angle are required without robot_description");
    try
    {
      c.tilt_mode = tiltModeFromName(mode);
    }
    catch (const ConfigError& e)
    {
      throw ConfigError(std::string("parameter ~tilt/mode: ") + e.what());
    }
    if (!have_urdf)
    {
      c.tilt_limit_min = c.tilt_min_angle;  // without a URDF the configured range is the bound
      c.tilt_limit_max = c.tilt_max_angle;
    }
    c.tilt_rate_set = have_rate;
  }
  c.validate();
  return c;
}

UrgTiltScanNode::UrgTiltScanNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    config_(readConfig(nh, pnh)),
    updater_(nh, pnh)
{
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  updater_.setHardwareID("unknown");
  updater_.add("URG-04LX", this, &UrgTiltScanNode::diagnose);
  if (config_.tilt_enabled)
  {
    min_freq_ = 0.0;  // stop-and-scan publishes at the servo's pace
    sweep_pub_ = nh_.advertise<SweepInfo>("sweep", 2, true);
    set_tilt_client_ = nh_.serviceClient<SetTilt>("set_tilt_angle");
    joint_sub_ = nh_.subscribe("joint_states", 20, &UrgTiltScanNode::jointStates, this);
  }
  else
    min_freq_ = max_freq_ = 10.0 / (config_.interval + 1);
  freq_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
      diagnostic_updater::FrequencyStatusParam(&min_freq_, &max_freq_, 0.05, 50));
  updater_.add(*freq_);
  start_sweep_srv_ = nh_.advertiseService("start_sweep", &UrgTiltScanNode::startSweep, this);
  sweep_server_ = std::make_unique<SweepServer>(
      nh_, "sweep", [this](SweepServer::GoalHandle gh) { onSweepGoal(gh); },
      [this](SweepServer::GoalHandle gh) { onSweepCancel(gh); }, false);
  sweep_server_->start();
  sweep_requested_ = config_.tilt_enabled && (config_.sweep_on_start || config_.continuous_sweeps);
}

UrgTiltScanNode::~UrgTiltScanNode()
{
  running_ = false;
  cv_.notify_all();
  if (sweep_thread_.joinable())
    sweep_thread_.join();
  if (device_thread_.joinable())
    device_thread_.join();
}

void UrgTiltScanNode::run()
{
  ros::AsyncSpinner spinner(2);
  spinner.start();
  device_thread_ = std::thread([this] { deviceLoop(); });
  if (config_.tilt_enabled)
    sweep_thread_ = std::thread([this] { sweepLoop(); });
  ros::waitForShutdown();
  running_ = false;
  cv_.notify_all();
  if (sweep_thread_.joinable())
    sweep_thread_.join();
  device_thread_.join();
  std::lock_guard<std::mutex> lock(info_mutex_);
  if (!fatal_error_.empty())
    throw ConfigError(fatal_error_);
}

bool UrgTiltScanNode::sleepFor(double seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (running_ && ros::ok() && ros::WallTime::now() < end)
    ros::WallDuration(0.01).sleep();
  return running_ && ros::ok();
}

void UrgTiltScanNode::connect()
{
  port_ = std::make_unique<common::SerialPort>(config_.port, config_.baud);
  scip::DeviceConfig dc;
  dc.reply_timeout_s = config_.reply_timeout_s;
  dc.clock_sync_rounds = config_.clock_sync_rounds;
  device_ = std::make_unique<scip::Device>(*port_, dc, hostNow);
  const scip::SensorParameters& pp = device_->parameters();
  const double inc = pp.angleIncrementRad();
  request_ = scip::ScanRequest();
  request_.start_step = std::max(pp.amin, static_cast<int>(std::ceil(config_.angle_min / inc + pp.afrt - 1e-6)));
  request_.end_step = std::min(pp.amax, static_cast<int>(std::floor(config_.angle_max / inc + pp.afrt + 1e-6)));
  request_.cluster = config_.cluster;
  request_.interval = config_.interval;
  if (request_.start_step > request_.end_step)
    throw ConfigError("~angle_min..~angle_max do not overlap the sensor's field of view");
  device_->synchronizeClock(clock_);
  device_->startStreaming(request_);

  sensor_msgs::LaserScan& t = scan_template_;
  t.header.frame_id = config_.frame_id;
  t.angle_min = static_cast<float>(pp.stepAngleRad(request_.start_step));
  t.angle_increment = static_cast<float>(inc * request_.cluster);
  t.angle_max = static_cast<float>(t.angle_min + (request_.valueCount() - 1) * inc * request_.cluster);
  t.time_increment = static_cast<float>(pp.stepTimeS() * request_.cluster);
  t.scan_time = static_cast<float>(pp.scanPeriodS() * (request_.interval + 1));
  t.range_min = static_cast<float>(config_.range.gain * pp.dmin_mm * 0.001 + config_.range.offset_m);
  t.range_max = static_cast<float>(config_.range.gain * pp.dmax_mm * 0.001 + config_.range.offset_m);
  t.ranges.assign(static_cast<std::size_t>(request_.valueCount()), 0.0f);
  if (!config_.tilt_enabled)
    min_freq_ = max_freq_ = 1.0 / (pp.scanPeriodS() * (request_.interval + 1));
  scan_period_s_ = pp.scanPeriodS();

  const scip::VersionInfo& vv = device_->version();
  {
    std::lock_guard<std::mutex> lock(info_mutex_);
    vendor_ = vv.vendor;
    product_ = vv.product;
    firmware_ = vv.firmware;
    serial_ = vv.serial;
    const auto stat = device_->status().fields.find("STAT");
    sensor_state_ = stat == device_->status().fields.end() ? "" : stat->second;
    clock_bound_s_ = clock_.syncErrorBoundS();
  }
  updater_.setHardwareID(vv.serial.empty() ? "unknown" : vv.serial);
  if (!device_->status().sensorWorksWell())
    ROS_WARN("URG-04LX on %s reports '%s'", config_.port.c_str(), sensor_state_.c_str());
  if (ever_connected_)
    ++reconnects_;
  ever_connected_ = true;
  consecutive_errors_ = 0;
  connected_ = true;
  ROS_INFO("URG-04LX %s (firmware %s, serial %s%s) on %s: steps %d..%d, cluster %d, clock offset bound %.1f ms%s",
           vv.product.c_str(), vv.firmware.c_str(), vv.serial.c_str(), vv.serial_checksum_ok ? "" : ", bad VV sum",
           config_.port.c_str(), request_.start_step, request_.end_step, request_.cluster,
           clock_.syncErrorBoundS() * 1e3, device_->bootedInScip11() ? ", switched from SCIP 1.1" : "");
}

void UrgTiltScanNode::disconnect(const std::string& why)
{
  if (device_)
  {
    try
    {
      device_->stopStreaming();
    }
    catch (const DeviceError&)
    {
      // The port may already be gone; closing it is all that is left to do.
    }
  }
  device_.reset();
  port_.reset();
  connected_ = false;
  {
    std::lock_guard<std::mutex> lock(info_mutex_);
    last_error_ = why;
  }
  ROS_WARN_THROTTLE(5.0, "URG-04LX on %s disconnected: %s", config_.port.c_str(), why.c_str());
}

void UrgTiltScanNode::deviceLoop()
{
  while (running_ && ros::ok())
  {
    updater_.update();
    if (!device_)
    {
      try
      {
        connect();
      }
      catch (const ConfigError& e)
      {
        // Only PP shows that the angles miss the field of view: as fatal as a bad parameter.
        device_.reset();
        port_.reset();
        {
          std::lock_guard<std::mutex> lock(info_mutex_);
          fatal_error_ = e.what();
        }
        ros::requestShutdown();
        return;
      }
      catch (const std::exception& e)
      {
        device_.reset();
        port_.reset();
        {
          std::lock_guard<std::mutex> lock(info_mutex_);
          last_error_ = e.what();
        }
        ROS_WARN_THROTTLE(5.0, "cannot open URG-04LX on %s: %s (retrying every %.1f s)", config_.port.c_str(), e.what(),
                          config_.reconnect_interval_s);
        sleepFor(config_.reconnect_interval_s);
      }
      continue;
    }
    try
    {
      // Three missed scan periods mean the stream stalled.
      const double period = device_->parameters().scanPeriodS() * (request_.interval + 1);
      const scip::RawScan raw = device_->readScan(3.0 * period + 0.5);
      handleScan(raw);
      consecutive_errors_ = 0;
      continue;
    }
    catch (const ChecksumError& e)
    {
      ++checksum_errors_;  // the stream itself is in step; no reason to restart it
      ROS_WARN_THROTTLE(5.0, "%s", e.what());
      continue;
    }
    catch (const IoError& e)
    {
      ++io_errors_;
      disconnect(e.what());
      continue;
    }
    catch (const TimeoutError& e)
    {
      ++timeouts_;
      ++consecutive_errors_;
      ROS_WARN_THROTTLE(5.0, "%s; restarting the stream", e.what());
      try
      {
        // §11.2: QT and restart; a reconnect follows if that keeps failing.
        device_->stopStreaming();
        device_->startStreaming(request_);
      }
      catch (const IoError& io)
      {
        ++io_errors_;
        disconnect(io.what());
        continue;
      }
      catch (const DeviceError& d)
      {
        ++consecutive_errors_;
        ROS_WARN_THROTTLE(5.0, "stream restart failed: %s", d.what());
      }
    }
    catch (const std::exception& e)
    {
      ++protocol_errors_;
      ++consecutive_errors_;
      ROS_WARN_THROTTLE(5.0, "%s", e.what());
    }
    if (consecutive_errors_ > config_.error_limit)
      disconnect("too many consecutive errors");
  }
  if (device_)
    disconnect("shutting down");
}

void UrgTiltScanNode::handleScan(const scip::RawScan& raw)
{
  bool reset = false;
  const double step0 = clock_.observeScan(raw.timestamp_ms, raw.host_receipt_s, reset);
  if (reset)
  {
    // The sensor's clock restarted behind our back (RS, power cycle): resynchronise.
    ++clock_resets_;
    disconnect("sensor clock reset");
    return;
  }
  const scip::SensorParameters& pp = device_->parameters();
  // Steps between the clock's reference instant and the first published ray (§12).
  const double reference_step = config_.timestamp_at_rear ? pp.afrt - pp.ares / 2.0 : 0.0;
  const double first_ray = step0 + (raw.start_step - reference_step) * pp.stepTimeS() + config_.time_offset_s;
  sensor_msgs::LaserScan scan = scan_template_;
  scan.header.stamp.fromSec(first_ray);
  std::uint64_t errors = 0;
  const auto dmin = static_cast<std::uint32_t>(pp.dmin_mm);
  for (std::size_t i = 0; i < raw.values.size() && i < scan.ranges.size(); ++i)
  {
    scan.ranges[i] = scip::toRep117Range(raw.values[i], pp, config_.range);
    errors += raw.values[i] < dmin ? 1 : 0;
  }
  error_rays_ += errors;
  if (!config_.tilt_enabled)
  {
    scan_pub_.publish(scan);
    ++scans_published_;
    freq_->tick();
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (window_.open)
  {
    const ros::Time t = scan.header.stamp;
    if (t >= window_.start && (window_.end.isZero() || t < window_.end))
    {
      if (window_.count == 0)
        window_.first_stamp = t;
      window_.last_stamp = t;
      window_.scan_time_s = scan.scan_time;
      window_.last_ray_offset_s = (scan.ranges.size() - 1) * scan.time_increment;
      ++window_.count;
      scan_pub_.publish(scan);
      ++scans_published_;
      freq_->tick();
    }
    else if (!window_.end.isZero() && t >= window_.end)
    {
      window_.passed_end = true;
      cv_.notify_all();
    }
    return;
  }
  if (slot_.pending && !slot_.done && scan.header.stamp >= slot_.not_before)
  {
    slot_.scan = scan;
    slot_.done = true;
    scan_pub_.publish(scan);
    ++scans_published_;
    freq_->tick();
    cv_.notify_all();
  }
}

void UrgTiltScanNode::jointStates(const sensor_msgs::JointState::ConstPtr& msg)
{
  for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i)
  {
    if (msg->name[i] != config_.tilt_joint)
      continue;
    std::lock_guard<std::mutex> lock(mutex_);
    have_joint_ = true;
    joint_position_ = msg->position[i];
    joint_received_ = ros::Time::now();
    joint_stamp_ = msg->header.stamp;
    cv_.notify_all();
    return;
  }
}

bool UrgTiltScanNode::startSweep(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  if (!config_.tilt_enabled)
  {
    res.success = false;
    res.message = "tilt/enabled is false: the laser does not tilt";
    return true;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sweep_requested_ = true;
  }
  cv_.notify_all();
  res.success = true;
  res.message = "sweep requested";
  return true;
}

bool UrgTiltScanNode::commandTilt(double angle_rad)
{
  SetTilt srv;
  srv.request.angle_rad = angle_rad;
  srv.request.wait = false;  // arrival is judged here, from joint_states
  if (!set_tilt_client_.call(srv) || !srv.response.success)
  {
    ++tilt_failures_;
    ROS_WARN_THROTTLE(5.0, "set_tilt_angle(%.4f rad) failed: %s", angle_rad,
                      srv.response.message.empty() ? "service unavailable" : srv.response.message.c_str());
    return false;
  }
  return true;
}

bool UrgTiltScanNode::commandTiltWithin(double angle_rad, const ros::WallTime& give_up)
{
  // The bridge fails a set-point while the C167 link reconnects or when a loaded machine delays
  // the reply; the servo holds its last one meanwhile, so trying again loses nothing.
  while (!commandTilt(angle_rad))
  {
    if (!sweepActive() || ros::WallTime::now() > give_up)
      return false;
    ros::WallDuration(SETPOINT_PERIOD_S).sleep();
  }
  return true;
}

bool UrgTiltScanNode::waitForAngle(double angle_rad, const ros::Time& commanded, std::unique_lock<std::mutex>& lock)
{
  // Only joint states received after the command count: an old one may sit at the same angle.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(config_.tilt_timeout_s);
  while (!(have_joint_ && joint_received_ > commanded &&
           std::fabs(joint_position_ - angle_rad) <= config_.tilt_tolerance_rad))
  {
    if (!sweepActive() || ros::WallTime::now() > give_up)
    {
      if (sweepActive())
      {
        ++tilt_failures_;
        ROS_WARN_THROTTLE(5.0, "tilt joint did not reach %.4f rad within %.1f s", angle_rad, config_.tilt_timeout_s);
      }
      return false;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(20));
  }
  return true;
}

bool UrgTiltScanNode::waitForJointStateAfter(const ros::Time& t, std::unique_lock<std::mutex>& lock,
                                             const ros::WallTime& deadline)
{
  // tf interpolates the tilt between joint states: hold the servo until robot_state_publisher has
  // published one after t, or the next move leaks into the rays before t. A state one publisher
  // period past t guarantees that.
  while (!(joint_stamp_ >= t + ros::Duration(STATE_PUBLISHER_PERIOD_S)))
  {
    if (!sweepActive() || ros::WallTime::now() > deadline)
      return false;
    cv_.wait_for(lock, std::chrono::milliseconds(20));
  }
  return true;
}

bool UrgTiltScanNode::moveTo(double angle_rad, std::unique_lock<std::mutex>& lock)
{
  const ros::Time commanded = ros::Time::now();
  if (!commandTiltWithin(angle_rad, ros::WallTime::now() + ros::WallDuration(config_.tilt_timeout_s)))
    return false;
  lock.lock();
  return waitForAngle(angle_rad, commanded, lock);
}

bool UrgTiltScanNode::takeScanAt(double angle_rad, sensor_msgs::LaserScan& scan)
{
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (!moveTo(angle_rad, lock))
    return false;
  const ros::Time settled = joint_received_ + ros::Duration(config_.tilt_settle_time);
  // The scan's first ray must follow settling even allowing for the clock mapping's error.
  slot_ = ScanSlot();
  slot_.pending = true;
  slot_.not_before = settled + ros::Duration(clock_bound_s_);
  const ros::WallTime scan_deadline =
      ros::WallTime::now() + ros::WallDuration(config_.tilt_settle_time + config_.tilt_timeout_s);
  while (!slot_.done)
  {
    if (!sweepActive() || ros::WallTime::now() > scan_deadline)
    {
      slot_.pending = false;
      return false;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(20));
  }
  slot_.pending = false;
  scan = slot_.scan;
  const ros::Time last_ray = scan.header.stamp + ros::Duration((scan.ranges.size() - 1) * scan.time_increment);
  return waitForJointStateAfter(last_ray, lock, scan_deadline);
}

bool UrgTiltScanNode::runContinuousSweep(const SweepPlan& plan, bool descending, SweepInfo& info)
{
  const double from = descending ? plan.max_rad : plan.min_rad, to = descending ? plan.min_rad : plan.max_rad;
  const double sign = to >= from ? 1.0 : -1.0;
  const double duration = std::fabs(to - from) / plan.rate_rad_s;
  const auto expected = static_cast<std::uint32_t>(std::floor(duration / scan_period_s_)) + 1;
  reportProgress(0, expected, duration);
  {
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (!moveTo(from, lock))
      return false;
  }
  if (!sleepFor(config_.tilt_settle_time) || !sweepActive())
    return false;
  // Every ray has its own time and tf its own tilt, so each scan from the ramp's start on counts,
  // whatever the servo did during it.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    window_ = ScanWindow();
    window_.open = true;
    window_.start = ros::Time::now();
  }
  auto close = [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    window_.open = false;
  };
  const ros::WallTime w0 = ros::WallTime::now();
  ros::WallTime last_accepted = w0;
  ros::Time last_command;
  for (int k = 1;; ++k)
  {
    const double t = std::min(k * SETPOINT_PERIOD_S, duration);
    const ros::WallTime due = w0 + ros::WallDuration(t);
    while (sweepActive() && ros::WallTime::now() < due)
      ros::WallDuration(std::min(0.005, std::max(0.0, (due - ros::WallTime::now()).toSec()))).sleep();
    if (!sweepActive())
    {
      close();
      stopServo();
      return false;
    }
    if (k % 5 == 0)
    {
      std::uint32_t done;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done = window_.count;
      }
      reportProgress(done, expected, duration - t);
    }
    last_command = ros::Time::now();
    const ros::WallTime now = ros::WallTime::now();
    if (t >= duration)
    {
      if (!commandTiltWithin(to, now + ros::WallDuration(config_.tilt_timeout_s)))
      {
        close();
        return false;
      }
      break;
    }
    // A set-point the bridge could not deliver is superseded by the next one, and every ray has
    // its tilt from tf, so the ramp goes on; only a servo out of reach for tilt_timeout_s ends it.
    if (commandTilt(from + sign * plan.rate_rad_s * t))
      last_accepted = now;
    else if (now - last_accepted > ros::WallDuration(config_.tilt_timeout_s))
    {
      close();
      return false;
    }
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (!waitForAngle(to, last_command, lock))
  {
    window_.open = false;
    return false;
  }
  // Scans starting after the servo arrived are not part of this sweep; wait for the first one so
  // that every scan before it has been published.
  window_.end = joint_received_;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.tilt_timeout_s);
  while (!window_.passed_end)
  {
    if (!sweepActive() || ros::WallTime::now() > deadline)
    {
      window_.open = false;
      return false;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(20));
  }
  window_.open = false;
  if (window_.count == 0)
    return false;
  if (!waitForJointStateAfter(window_.last_stamp + ros::Duration(window_.last_ray_offset_s), lock, deadline))
    return false;
  info.start_stamp = window_.first_stamp;
  info.end_stamp = window_.last_stamp + ros::Duration(window_.scan_time_s);
  info.scan_count = window_.count;
  return true;
}

bool UrgTiltScanNode::runSweep(const SweepPlan& plan, bool descending, SweepInfo& info)
{
  info = SweepInfo();
  info.sweep_id = sweep_id_;
  info.tilt_min_rad = plan.min_rad;
  info.tilt_max_rad = plan.max_rad;
  if (plan.mode == TiltMode::CONTINUOUS)
  {
    if (!runContinuousSweep(plan, descending, info))
      return false;
  }
  else
  {
    const std::vector<double> angles = sweepAngles(plan.min_rad, plan.max_rad, plan.step_rad, descending);
    const auto expected = static_cast<std::uint32_t>(angles.size());
    const ros::WallTime t0 = ros::WallTime::now();
    reportProgress(0, expected, std::numeric_limits<double>::quiet_NaN());
    for (const double angle : angles)
    {
      sensor_msgs::LaserScan scan;
      if (!sweepActive() || !takeScanAt(angle, scan))
      {
        if (cancel_)
          stopServo();
        return false;
      }
      if (info.scan_count == 0)
        info.start_stamp = scan.header.stamp;
      info.end_stamp = scan.header.stamp + ros::Duration(scan.scan_time);
      ++info.scan_count;
      const double per_scan = (ros::WallTime::now() - t0).toSec() / info.scan_count;
      reportProgress(info.scan_count, expected, per_scan * (expected - info.scan_count));
    }
  }
  info.header.stamp = info.end_stamp;
  info.header.frame_id = config_.frame_id;
  sweep_pub_.publish(info);
  ++sweep_id_;
  return true;
}

bool UrgTiltScanNode::sweepActive() const { return running_ && !cancel_ && ros::ok(); }

void UrgTiltScanNode::stopServo()
{
  double here;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_joint_)
      return;
    here = joint_position_;
  }
  // The servo holds its last set-point: commanding where it is stops it there.
  commandTilt(std::clamp(here, config_.tilt_limit_min, config_.tilt_limit_max));
}

void UrgTiltScanNode::reportProgress(std::uint32_t done, std::uint32_t expected, double time_left_s)
{
  std::lock_guard<std::mutex> lock(goal_mutex_);
  if (!goal_active_)
    return;
  SweepFeedback fb;
  fb.scans_done = done;
  fb.scans_expected = expected;
  {
    std::lock_guard<std::mutex> jl(mutex_);
    fb.tilt_rad = joint_position_;
  }
  fb.time_left_s = time_left_s;
  goal_.publishFeedback(fb);
}

SweepPlan UrgTiltScanNode::planFromGoal(const SweepGoal& goal) const
{
  SweepPlan p = config_.defaultPlan();
  if (!goal.mode.empty())
    p.mode = tiltModeFromName(goal.mode);
  if (goal.tilt_min_rad != 0.0 || goal.tilt_max_rad != 0.0)
  {
    p.min_rad = goal.tilt_min_rad;
    p.max_rad = goal.tilt_max_rad;
  }
  if (goal.spacing_rad != 0.0)
  {
    p.step_rad = goal.spacing_rad;
    if (!config_.tilt_rate_set)
      p.rate_rad_s = 0.0;  // derived from this goal's spacing
  }
  return validateSweepPlan(p, config_.tilt_limit_min, config_.tilt_limit_max, scan_period_s_,
                           {"sweep goal: ", "tilt_min_rad..tilt_max_rad", "spacing_rad", "~tilt/rate_rad_s"});
}

void UrgTiltScanNode::onSweepGoal(SweepServer::GoalHandle gh)
{
  SweepResult result;
  result.success = false;
  if (!config_.tilt_enabled)
  {
    result.message = "tilt/enabled is false: the laser does not tilt";
    gh.setRejected(result, result.message);
    return;
  }
  SweepPlan plan;
  try
  {
    plan = planFromGoal(*gh.getGoal());
  }
  catch (const ConfigError& e)
  {
    ++goals_rejected_;
    result.message = e.what();
    ROS_WARN_THROTTLE(1.0, "%s", e.what());
    gh.setRejected(result, result.message);
    return;
  }
  {
    std::lock_guard<std::mutex> gl(goal_mutex_);
    std::lock_guard<std::mutex> lock(mutex_);
    if (goal_active_ || sweeping_ || goal_pending_)
    {
      ++goals_rejected_;
      result.message =
          "a sweep is already running (sweep " + std::to_string(sweep_id_) + "); cancel it or wait for its end";
      gh.setRejected(result, result.message);
      return;
    }
    goal_ = gh;
    goal_active_ = true;
    goal_pending_ = true;
    goal_plan_ = plan;
    goal_received_ = ros::WallTime::now();
  }
  gh.setAccepted();
  cv_.notify_all();
}

void UrgTiltScanNode::onSweepCancel(SweepServer::GoalHandle gh)
{
  std::lock_guard<std::mutex> gl(goal_mutex_);
  if (goal_active_ && goal_ == gh)
    cancel_ = true;
  cv_.notify_all();
}

void UrgTiltScanNode::finishGoal(bool ok, const SweepInfo& info, const std::string& why)
{
  std::lock_guard<std::mutex> gl(goal_mutex_);
  if (!goal_active_)
    return;
  SweepResult result;
  result.success = ok;
  if (ok)
  {
    result.info = info;
    result.message = "sweep " + std::to_string(info.sweep_id) + ": " + std::to_string(info.scan_count) + " scans";
    goal_.setSucceeded(result, result.message);
  }
  else if (cancel_)
  {
    result.message = "cancelled; the servo stopped where it was";
    goal_.setCanceled(result, result.message);
  }
  else
  {
    result.message = why.empty() ? "sweep failed (servo or laser; see the diagnostics)" : why;
    goal_.setAborted(result, result.message);
  }
  goal_active_ = false;
  cancel_ = false;
}

void UrgTiltScanNode::sweepLoop()
{
  bool descending = false;
  while (running_ && ros::ok())
  {
    SweepPlan plan = config_.defaultPlan();
    bool for_goal = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (goal_pending_)
      {
        plan = goal_plan_;
        goal_pending_ = false;
        for_goal = true;
      }
      else if (sweep_requested_)
        sweep_requested_ = config_.continuous_sweeps;
      else
      {
        cv_.wait_for(lock, std::chrono::milliseconds(100));
        continue;
      }
      sweeping_ = true;
    }
    auto done = [this] {
      std::lock_guard<std::mutex> lock(mutex_);
      sweeping_ = false;
    };
    auto retry = [this] {
      // The operator asked for a map: try the sweep again (after a reconnect, if need be).
      std::lock_guard<std::mutex> lock(mutex_);
      sweep_requested_ = true;
    };
    if (!connected_)
    {
      done();
      if (for_goal && ros::WallTime::now() - goal_received_ < ros::WallDuration(GOAL_CONNECT_WAIT_S))
      {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          goal_pending_ = true;  // the laser may be connecting (start-up, reconnect): wait a little
        }
        sleepFor(0.1);
      }
      else if (for_goal)
        finishGoal(false, SweepInfo(), "the laser is not connected");
      else
      {
        retry();  // keep the request until the laser is streaming again
        sleepFor(0.1);
      }
      continue;
    }
    SweepInfo info;
    bool ok = false;
    std::string why;
    try
    {
      if (!for_goal)
        plan = validateSweepPlan(plan, config_.tilt_limit_min, config_.tilt_limit_max, scan_period_s_,
                                 TILT_PARAMETER_NAMES);
      ok = runSweep(plan, descending, info);
    }
    catch (const std::exception& e)
    {
      why = std::string("tilt sweep failed: ") + e.what();
    }
    done();
    if (ok)
    {
      ++sweeps_done_;
      descending = !descending;  // the next sweep starts where this one ended
    }
    else if (running_)
    {
      ++sweeps_aborted_;
      ROS_WARN_THROTTLE(5.0, "tilt sweep %u %s", sweep_id_,
                        cancel_       ? "cancelled"
                        : why.empty() ? "aborted"
                                      : why.c_str());
    }
    if (for_goal)
      finishGoal(ok, info, why);
    else if (!ok && running_)
    {
      retry();
      sleepFor(0.5);
    }
  }
}

void UrgTiltScanNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(info_mutex_);
  if (!connected_)
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "not connected: %s", last_error_.c_str());
  else if (!sensor_state_.empty() && sensor_state_ != "Sensor works well.")
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "sensor reports '%s'", sensor_state_.c_str());
  else
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "streaming");
  stat.add("port", config_.port);
  stat.add("vendor", vendor_);
  stat.add("product", product_);
  stat.add("firmware", firmware_);
  stat.add("serial", serial_);
  stat.add("sensor state", sensor_state_);
  stat.add("last error", last_error_);
  stat.add("clock offset bound [ms]", clock_bound_s_ * 1e3);
  stat.add("scans published", scans_published_.load());
  stat.add("checksum errors", checksum_errors_.load());
  stat.add("timeouts", timeouts_.load());
  stat.add("protocol errors", protocol_errors_.load());
  stat.add("io errors", io_errors_.load());
  stat.add("reconnects", reconnects_.load());
  stat.add("clock resets", clock_resets_.load());
  stat.add("error-coded rays", error_rays_.load());
  if (config_.tilt_enabled)
  {
    stat.add("sweeps completed", sweeps_done_.load());
    stat.add("sweeps aborted", sweeps_aborted_.load());
    stat.add("tilt failures", tilt_failures_.load());
    stat.add("sweep goals rejected", goals_rejected_.load());
  }
}
}  // namespace rover_turn_assist::nodes
