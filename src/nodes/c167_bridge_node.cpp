#include "rover_turn_assist/nodes/c167_bridge_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <optional>

#include "rover_turn_assist/base_protocol/odometry_covariance.h"
#include "rover_turn_assist/base_protocol/twist_command.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/nodes/params.h"
#include "rover_turn_assist/ros_io/geometry.h"
#include "rover_turn_assist/ros_io/maneuver.h"

namespace rover_turn_assist::nodes
{
namespace bp = base_protocol;

namespace
{
double steadyNowS()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Where this node leaves its odometry for a restarted process (same ROS master, same C167 power
// cycle), and how often: the encoders cover the motion after the last write.
constexpr const char* CHECKPOINT_PARAM = "odometry_checkpoint";
constexpr double CHECKPOINT_PERIOD_S = 0.25;

bp::OutageModelInput outageModel(const C167BridgeConfig& c, const common::VehicleGeometry& g, const bp::HelloAck& info)
{
  bp::OutageModelInput m;
  m.max_speed_mps = c.max_speed_mps;
  m.max_reverse_speed_mps = c.max_reverse_speed_mps;
  m.max_steering_rad = c.max_steering_rad;
  m.wheelbase_m = g.wheelbase_m;
  m.telemetry_timeout_s = c.telemetry_timeout_s;
  m.watchdog_s = info.watchdog_s;
  return m;
}

bp::ExecutorConfig executorConfig(const C167BridgeConfig& c, const common::VehicleGeometry& g)
{
  bp::ExecutorConfig e;
  e.limits.wheelbase_m = g.wheelbase_m;
  e.limits.max_steering_rad = c.max_steering_rad;
  e.maneuver_speed_mps = c.maneuver_speed_mps;
  e.max_reverse_speed_mps = c.max_reverse_speed_mps;
  return e;
}
}  // namespace

C167BridgeConfig readConfig(const ros::NodeHandle& pnh, const common::VehicleGeometry& geometry)
{
  C167BridgeConfig c;
  rejectUnknownParams(pnh, {"port", "baud", "max_speed_mps", "max_reverse_speed_mps", "max_steering_rad",
                            "maneuver_speed_mps", "cmd_timeout_s", "heartbeat_period_s", "telemetry_timeout_s",
                            "reconnect_period_s", "handshake_timeout_s", "command_timeout_s", "tilt_tolerance_rad",
                            "tilt_timeout_s", "odom_frame", "base_frame", "publish_tf",
                            // Not a setting: written by this node for its successor (restoreOdometry).
                            CHECKPOINT_PARAM});
  readParam(pnh, "port", c.port);
  readParam(pnh, "baud", c.baud);
  readParam(pnh, "max_speed_mps", c.max_speed_mps);
  readParam(pnh, "max_reverse_speed_mps", c.max_reverse_speed_mps);
  readParam(pnh, "max_steering_rad", c.max_steering_rad);
  readParam(pnh, "maneuver_speed_mps", c.maneuver_speed_mps);
  readParam(pnh, "cmd_timeout_s", c.cmd_timeout_s);
  readParam(pnh, "heartbeat_period_s", c.heartbeat_period_s);
  readParam(pnh, "telemetry_timeout_s", c.telemetry_timeout_s);
  readParam(pnh, "reconnect_period_s", c.reconnect_period_s);
  readParam(pnh, "handshake_timeout_s", c.handshake_timeout_s);
  readParam(pnh, "command_timeout_s", c.command_timeout_s);
  readParam(pnh, "tilt_tolerance_rad", c.tilt_tolerance_rad);
  readParam(pnh, "tilt_timeout_s", c.tilt_timeout_s);
  readParam(pnh, "odom_frame", c.odom_frame);
  readParam(pnh, "base_frame", c.base_frame);
  readParam(pnh, "publish_tf", c.publish_tf);

  c.urdf_max_steering_rad = geometry.max_steering_rad;
  if (c.max_steering_rad == 0.0)
    c.max_steering_rad = c.urdf_max_steering_rad;
  c.validate();
  return c;
}

C167BridgeNode::C167BridgeNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    geometry_(vehicleFromParamServer(nh)),
    config_(readConfig(pnh, geometry_)),
    updater_(nh, pnh),
    odometry_(geometry_.track_m, geometry_.wheelbase_m, 2000.0),
    executor_(executorConfig(config_, geometry_))
{
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 50);
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 50);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 50);
  battery_pub_ = nh_.advertise<sensor_msgs::BatteryState>("battery", 5);

  updater_.setHardwareID("C167 on " + config_.port);
  updater_.add("C167 link", this, &C167BridgeNode::diagnoseLink);
  telemetry_freq_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
      diagnostic_updater::FrequencyStatusParam(&telemetry_rate_min_hz_, &telemetry_rate_max_hz_, 0.05, 5),
      "C167 telemetry rate");
  updater_.add(*telemetry_freq_);
  diag_timer_ = nh_.createTimer(ros::Duration(0.5), [this](const ros::TimerEvent&) { updater_.update(); });

  restoreOdometry();
  checkpoint_timer_ = nh_.createWallTimer(ros::WallDuration(CHECKPOINT_PERIOD_S),
                                          [this](const ros::WallTimerEvent&) { saveOdometry(); });

  drive_sub_ = nh_.subscribe("cmd_drive", 10, &C167BridgeNode::onDrive, this);
  cmd_vel_sub_ = nh_.subscribe("cmd_vel", 10, &C167BridgeNode::onCmdVel, this);
  tilt_srv_ = nh_.advertiseService("set_tilt_angle", &C167BridgeNode::onSetTilt, this);
  estop_srv_ = nh_.advertiseService("emergency_stop", &C167BridgeNode::onEmergencyStop, this);
  clear_estop_srv_ = nh_.advertiseService("clear_emergency_stop", &C167BridgeNode::onClearEmergencyStop, this);
  action_server_ = std::make_unique<ActionServer>(
      nh_, "execute_maneuver", [this](const rover_turn_assist::ExecuteManeuverGoalConstPtr& g) { onGoal(g); }, false);
  action_server_->registerPreemptCallback([this] { onPreempt(); });
  action_server_->start();
  io_thread_ = std::thread([this] { ioLoop(); });
}

C167BridgeNode::~C167BridgeNode()
{
  running_ = false;
  if (io_thread_.joinable())
    io_thread_.join();
  action_server_->shutdown();
}

void C167BridgeNode::restoreOdometry()
{
  std::vector<double> saved;
  if (!pnh_.getParam(CHECKPOINT_PARAM, saved))
    return;
  try
  {
    const bp::OdometryCheckpoint c = bp::decodeCheckpoint(saved);
    odometry_.resume(c);
    ROS_INFO("c167_bridge: continuing the odometry of the previous process from (%.3f, %.3f, %.3f rad)",
             c.state.pose.x_m, c.state.pose.y_m, c.state.pose.yaw_rad);
  }
  catch (const DataError& e)
  {
    ROS_WARN("c167_bridge: ignoring ~%s (odometry starts at 0): %s", CHECKPOINT_PARAM, e.what());
  }
}

void C167BridgeNode::saveOdometry()
{
  std::optional<bp::OdometryCheckpoint> c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c = odometry_.checkpoint();
  }
  if (c && c->host_time_s != saved_checkpoint_s_)
  {
    pnh_.setParam(CHECKPOINT_PARAM, bp::encodeCheckpoint(*c));
    saved_checkpoint_s_ = c->host_time_s;
  }
}

void C167BridgeNode::spin()
{
  ros::AsyncSpinner spinner(4);
  spinner.start();
  ros::waitForShutdown();
}

// ---------------------------------------------------------------------------------------------
// I/O thread

void C167BridgeNode::ioLoop()
{
  while (running_ && ros::ok())
  {
    const double now = steadyNowS();
    if (!device_)
    {
      runCommands();  // with the link down, every command reports failure at once
      if (now >= next_connect_s_)
        tryConnect();
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    try
    {
      runCommands();
      if (now - last_heartbeat_s_ >= config_.heartbeat_period_s)
      {
        device_->send(bp::Heartbeat{});
        last_heartbeat_s_ = now;
      }
      const bp::PollResult r = device_->poll(0.005);
      for (const bp::Telemetry& t : r.telemetry)
        onTelemetry(t);
      for (const bp::Nack& n : r.nacks)
        ROS_WARN_THROTTLE(1.0, "c167_bridge: C167 refused %s (seq %u): %s", bp::messageName(n.rejected_id).c_str(),
                          n.rejected_seq, bp::nackReasonName(n.reason).c_str());
      serviceDrive();
      serviceManeuver();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        link_stats_.update(device_->stats());
      }
      if (steadyNowS() - last_telemetry_s_ > config_.telemetry_timeout_s)
        throw TimeoutError("no telemetry for " + std::to_string(config_.telemetry_timeout_s) + " s");
    }
    catch (const DeviceError& e)
    {
      linkLost(e.what());
    }
    catch (const DataError& e)
    {
      // Only a command value that does not fit the wire gets here; validation should prevent it.
      ROS_ERROR_THROTTLE(1.0, "c167_bridge: command not sent: %s", e.what());
    }
  }
  if (device_)
  {
    // Shutting down: stop the rover now rather than waiting for the watchdog.
    try
    {
      device_->send(bp::Abort{});
    }
    catch (const DeviceError&)
    {}
  }
}

void C167BridgeNode::tryConnect()
{
  next_connect_s_ = steadyNowS() + config_.reconnect_period_s;
  try
  {
    auto port = std::make_unique<common::SerialPort>(config_.port, config_.baud);
    device_ = std::make_unique<bp::C167Device>(std::move(port), config_.handshake_timeout_s);
  }
  catch (const DeviceError& e)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_error_ = e.what();
    ROS_WARN_THROTTLE(5.0, "c167_bridge: cannot connect: %s", e.what());
    return;
  }
  const bp::HelloAck& info = device_->info();
  if (config_.heartbeat_period_s > 0.5 * info.watchdog_s)
    ROS_WARN("c167_bridge: heartbeat_period_s %.3f is more than half the C167 watchdog (%.3f s)",
             config_.heartbeat_period_s, info.watchdog_s);
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    odometry_.setTicksPerM(info.encoder_ticks_per_m);
    odometry_.setOutageLimits(bp::outageLimits(outageModel(config_, geometry_, info)));
  }
  catch (const ConfigError& e)
  {
    last_error_ = std::string("C167 reports a bad encoder resolution or watchdog: ") + e.what();
    ROS_ERROR_THROTTLE(5.0, "c167_bridge: %s", last_error_.c_str());
    device_.reset();
    return;
  }
  odometry_.restartSession();
  first_telemetry_ = true;
  drive_moving_ = false;
  drive_pending_ = false;
  last_telemetry_s_ = last_heartbeat_s_ = steadyNowS();
  telemetry_rate_min_hz_ = 0.9 * info.telemetry_rate_hz;
  telemetry_rate_max_hz_ = 1.1 * info.telemetry_rate_hz;
  connected_ = true;
  link_stats_.connected();
  ROS_INFO("c167_bridge: connected to C167 on %s (protocol %u.%u, firmware build %u, watchdog %.2f s)",
           config_.port.c_str(), info.major, info.minor, info.firmware_build, info.watchdog_s);
}

void C167BridgeNode::linkLost(const std::string& why)
{
  // Ask the C167 to stop before letting go, in case the port still works (telemetry loss only).
  try
  {
    device_->send(bp::Abort{});
  }
  catch (const DeviceError&)
  {}
  std::lock_guard<std::mutex> lock(mutex_);
  link_stats_.lost(device_->stats());
  device_.reset();
  connected_ = false;
  last_error_ = why;
  executor_.fail("C167 link lost: " + why);
  ROS_ERROR_THROTTLE(1.0, "c167_bridge: C167 link lost (%s); reconnecting", why.c_str());
  next_connect_s_ = steadyNowS() + config_.reconnect_period_s;
}

void C167BridgeNode::post(Command command, bool urgent)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (urgent)
    commands_.push_front(std::move(command));
  else
    commands_.push_back(std::move(command));
}

void C167BridgeNode::runCommands()
{
  while (true)
  {
    Command c;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (commands_.empty())
        return;
      c = std::move(commands_.front());
      commands_.pop_front();
    }
    c(device_.get());
  }
}

void C167BridgeNode::onTelemetry(const bp::Telemetry& t)
{
  last_telemetry_s_ = steadyNowS();
  telemetry_freq_->tick();
  if (first_telemetry_)
  {
    first_telemetry_ = false;
    // A watchdog latch alone is this node's own absence (restart, unplug): clear it. A collision
    // stays latched until an operator calls clear_emergency_stop.
    if ((t.faults & bp::fault::WATCHDOG) && !(t.faults & bp::fault::COLLISION))
    {
      const auto nack = device_->request(bp::ClearFaults{}, config_.command_timeout_s);
      if (nack)
        ROS_WARN("c167_bridge: CLEAR_FAULTS refused: %s", bp::nackReasonName(nack->reason).c_str());
      else
        ROS_INFO("c167_bridge: cleared the C167 watchdog latch of the previous session");
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if ((t.faults & bp::fault::COLLISION) && !(latest_.faults & bp::fault::COLLISION))
      ROS_ERROR("c167_bridge: the C167 reports a COLLISION; motion is blocked until clear_emergency_stop");
    latest_ = t;
    have_telemetry_ = true;
    ++telemetry_count_;
    odometry_.update(t, last_telemetry_s_);
    if (const auto& join = odometry_.lastJoin())
      reportJoinLocked(*join);

    executor_.onTelemetry(t);
  }
  publishState(t);
}

void C167BridgeNode::reportJoinLocked(const bp::OutageJoin& join)
{
  last_join_ = bp::outageJoinName(join.kind);
  if (join.kind == bp::OutageJoin::Kind::BRIDGED)
  {
    ROS_INFO(
        "c167_bridge: odometry kept the motion of a %.2f s link outage: rear wheels %.4f / %.4f m (model "
        "error <= %.4f m)",
        join.duration_s, join.left_m, join.right_m, join.model_error_m);
    return;
  }
  char why[160];
  if (join.kind == bp::OutageJoin::Kind::POWER_CYCLE)
    std::snprintf(why, sizeof(why), "the C167 clock restarted, so its counters were reset");
  else
    std::snprintf(why, sizeof(why), "rear wheels %.3f / %.3f m, more than the rover can drive in it", join.left_m,
                  join.right_m);
  // Not throttled: one line per reconnect at most.
  ROS_WARN(
      "c167_bridge: odometry starts a fresh reference after a %.2f s link outage (%s: %s); the motion "
      "since the last sample is lost and the pose covariance grows by it",
      join.duration_s, last_join_.c_str(), why);
}

void C167BridgeNode::serviceDrive()
{
  bp::Drive cmd;
  bool send = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = steadyNowS();
    if (drive_pending_)
    {
      cmd = drive_cmd_;
      drive_pending_ = false;
      send = true;
    }
    else if (drive_moving_ && now - drive_stamp_s_ > config_.cmd_timeout_s)
    {
      // The operator went quiet: stop instead of driving on the last command.
      cmd.speed_mps = 0.0;
      cmd.steering_rad = drive_cmd_.steering_rad;
      send = true;
      ROS_WARN_THROTTLE(5.0, "c167_bridge: cmd_drive / cmd_vel older than %.2f s, stopping", config_.cmd_timeout_s);
    }
  }
  if (!send)
    return;
  const auto nack = device_->request(cmd, config_.command_timeout_s);
  drive_moving_ = cmd.speed_mps != 0.0 && !nack;
  if (nack)
    ROS_WARN_THROTTLE(1.0, "c167_bridge: C167 refused DRIVE: %s", bp::nackReasonName(nack->reason).c_str());
}

void C167BridgeNode::serviceManeuver()
{
  std::unique_lock<std::mutex> lock(mutex_);
  if (executor_.takeAbort())
  {
    lock.unlock();
    device_->request(bp::Abort{}, config_.command_timeout_s);
    return;
  }
  const std::size_t capacity = device_->info().queue_capacity;
  std::vector<bp::Segment> next = executor_.nextSegments(capacity);
  if (!next.empty() && executor_.sentCount() == 0 && drive_moving_)
  {
    // A teleop DRIVE would make the C167 refuse the segments (BUSY): stop it first.
    lock.unlock();
    device_->request(bp::Drive{0.0, 0.0}, config_.command_timeout_s);
    drive_moving_ = false;
    lock.lock();
    next = executor_.nextSegments(capacity);
  }
  // One at a time: a cancel or a fault between two requests stops the stream.
  while (!next.empty())
  {
    const bp::Segment seg = next.front();
    lock.unlock();
    const auto nack = device_->request(seg, config_.command_timeout_s);
    lock.lock();
    executor_.segmentSent(nack ? std::optional<std::uint8_t>(nack->reason) : std::nullopt);
    if (nack)
      return;
    next = executor_.nextSegments(capacity);
  }
}

void C167BridgeNode::publishState(const bp::Telemetry& t)
{
  bp::OdometryState odo;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    odo = odometry_.state();
  }
  const ros::Time stamp = ros::Time::now();

  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = config_.odom_frame;
  o.child_frame_id = config_.base_frame;
  o.pose.pose.position.x = odo.pose.x_m;
  o.pose.pose.position.y = odo.pose.y_m;
  o.pose.pose.orientation = ros_io::toQuaternionMsg(0.0, 0.0, odo.pose.yaw_rad);
  const auto pose_cov = bp::poseCovariance(odo);
  std::copy(pose_cov.begin(), pose_cov.end(), o.pose.covariance.begin());
  o.twist.twist.linear.x = odo.speed_mps;
  o.twist.twist.angular.z = odo.yaw_rate_rad_s;
  const auto twist_cov = bp::twistCovariance();
  std::copy(twist_cov.begin(), twist_cov.end(), o.twist.covariance.begin());
  odom_pub_.publish(o);

  if (config_.publish_tf)
  {
    geometry_msgs::TransformStamped tf;
    tf.header = o.header;
    tf.child_frame_id = config_.base_frame;
    tf.transform.translation.x = odo.pose.x_m;
    tf.transform.translation.y = odo.pose.y_m;
    tf.transform.rotation = o.pose.pose.orientation;
    tf_broadcaster_.sendTransform(tf);
  }

  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  double fl = 0.0, fr = 0.0;
  bp::frontWheelAngles(t.steering_rad, geometry_.wheelbase_m, geometry_.track_m, fl, fr);
  const double r = geometry_.wheel_radius_m;
  js.name = {"tilt_joint",
             "front_left_steering_joint",
             "front_right_steering_joint",
             "rear_left_wheel_joint",
             "rear_right_wheel_joint",
             "front_left_wheel_joint",
             "front_right_wheel_joint"};
  js.position = {t.servo_rad,          fl, fr, odo.rear_left_m / r, odo.rear_right_m / r, odo.front_left_m / r,
                 odo.front_right_m / r};
  joint_pub_.publish(js);

  sensor_msgs::Imu imu;
  imu.header.stamp = stamp;
  imu.header.frame_id = config_.base_frame;
  imu.orientation = ros_io::toQuaternionMsg(t.roll_rad, t.pitch_rad, odo.pose.yaw_rad);
  const auto orientation_cov = bp::imuOrientationCovariance(odo);
  std::copy(orientation_cov.begin(), orientation_cov.end(), imu.orientation_covariance.begin());
  imu.angular_velocity.z = t.gyro_z_rad_s;
  const auto rate_cov = bp::imuAngularVelocityCovariance();
  std::copy(rate_cov.begin(), rate_cov.end(), imu.angular_velocity_covariance.begin());
  imu.linear_acceleration_covariance[0] = -1.0;  // no accelerometer (sensor_msgs/Imu convention)
  imu_pub_.publish(imu);

  sensor_msgs::BatteryState b;
  b.header.stamp = stamp;
  b.voltage = static_cast<float>(t.battery_v);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  b.temperature = b.current = b.charge = b.capacity = b.design_capacity = b.percentage = nan;
  b.power_supply_status = sensor_msgs::BatteryState::POWER_SUPPLY_STATUS_UNKNOWN;
  b.power_supply_health = sensor_msgs::BatteryState::POWER_SUPPLY_HEALTH_UNKNOWN;
  b.power_supply_technology = sensor_msgs::BatteryState::POWER_SUPPLY_TECHNOLOGY_UNKNOWN;
  b.present = true;
  battery_pub_.publish(b);
}

// ---------------------------------------------------------------------------------------------
// ROS callbacks

void C167BridgeNode::onDrive(const rover_turn_assist::DriveCommand::ConstPtr& msg)
{
  if (!std::isfinite(msg->speed_mps) || !std::isfinite(msg->steering_rad))
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++refused_commands_;
    ROS_WARN_THROTTLE(1.0, "c167_bridge: cmd_drive refused: speed %f / steering %f is not finite", msg->speed_mps,
                      msg->steering_rad);
    return;
  }
  applyDrive(msg->speed_mps, msg->steering_rad, "cmd_drive");
}

void C167BridgeNode::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg)
{
  std::optional<bp::AckermannDrive> drive;
  try
  {
    drive = bp::twistToAckermann(msg->linear.x, msg->angular.z, geometry_.wheelbase_m);
  }
  catch (const DataError& e)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++refused_commands_;
    ROS_WARN_THROTTLE(1.0, "c167_bridge: cmd_vel refused: %s", e.what());
    return;
  }
  if (!drive)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++refused_commands_;
    ROS_WARN_THROTTLE(1.0,
                      "c167_bridge: cmd_vel refused: a turn in place (angular.z %.3f rad/s at standstill) "
                      "cannot be driven by Ackermann steering; give linear.x too",
                      msg->angular.z);
    return;
  }
  applyDrive(drive->speed_mps, drive->steering_rad, "cmd_vel");
}

void C167BridgeNode::applyDrive(double speed_mps, double steering_rad, const char* source)
{
  const double speed = std::clamp(speed_mps, -config_.max_reverse_speed_mps, config_.max_speed_mps);
  const double steering = std::clamp(steering_rad, -config_.max_steering_rad, config_.max_steering_rad);
  if (speed != speed_mps || steering != steering_rad)
    ROS_WARN_THROTTLE(5.0, "c167_bridge: %s clamped to the limits (%.3f m/s, %.3f rad)", source, speed, steering);
  std::lock_guard<std::mutex> lock(mutex_);
  if (estop_ || (executor_.active() && speed != 0.0))
  {
    ++refused_commands_;
    ROS_WARN_THROTTLE(1.0, "c167_bridge: %s refused: %s", source,
                      estop_ ? "emergency stop is active" : "a maneuver is running");
    return;
  }
  if (executor_.active())
    return;  // a zero command must not interfere with a running maneuver either
  drive_cmd_.speed_mps = speed;
  drive_cmd_.steering_rad = steering;
  drive_stamp_s_ = steadyNowS();
  drive_pending_ = true;
}

bool C167BridgeNode::onSetTilt(rover_turn_assist::SetTilt::Request& req, rover_turn_assist::SetTilt::Response& res)
{
  res.success = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    res.reached_angle_rad = latest_.servo_rad;
  }
  if (!std::isfinite(req.angle_rad) || req.angle_rad < geometry_.tilt_min_rad || req.angle_rad > geometry_.tilt_max_rad)
  {
    res.message = "angle_rad " + std::to_string(req.angle_rad) + " outside the tilt_joint limits [" +
                  std::to_string(geometry_.tilt_min_rad) + ", " + std::to_string(geometry_.tilt_max_rad) + "]";
    return true;
  }
  auto reply = std::make_shared<std::promise<std::string>>();
  std::future<std::string> outcome = reply->get_future();
  const double angle = req.angle_rad;
  const double timeout = config_.command_timeout_s;
  post([this, reply, angle, timeout](bp::C167Device* dev) {
    if (!dev)
    {
      reply->set_value("C167 link is down");
      return;
    }
    try
    {
      const auto nack = dev->request(bp::Servo{angle}, timeout);
      reply->set_value(nack ? "C167 refused SERVO: " + bp::nackReasonName(nack->reason) : "");
    }
    catch (const TimeoutError& e)
    {
      // A set-point moves only the laser and a repeat replaces it, so a late reply (a stalled
      // host or device) fails this request alone; the link is judged by its telemetry
      // (telemetry_timeout_s), as the protocol says. Ending the session here would stop joint_states
      // for a reconnect and fail every set-point meanwhile.
      std::lock_guard<std::mutex> lock(mutex_);
      ++unanswered_servo_;
      reply->set_value(e.what());
    }
    catch (const std::exception& e)
    {
      reply->set_value(e.what());
      throw;  // the I/O loop handles the link error
    }
  });
  if (outcome.wait_for(std::chrono::duration<double>(timeout + 1.0)) != std::future_status::ready)
  {
    res.message = "the I/O thread did not send the command";
    return true;
  }
  res.message = outcome.get();
  if (!res.message.empty())
    return true;
  if (!req.wait)
  {
    res.success = true;
    res.message = "commanded";
    return true;
  }
  // Wait for two fresh telemetry samples that report the servo settled at the target.
  std::uint64_t seen;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seen = telemetry_count_;
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.tilt_timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      res.reached_angle_rad = latest_.servo_rad;
      if (telemetry_count_ >= seen + 2 && !(latest_.status & bp::status::SERVO_MOVING) &&
          std::abs(latest_.servo_rad - angle) <= config_.tilt_tolerance_rad)
      {
        res.success = true;
        res.message = "reached";
        return true;
      }
    }
    ros::WallDuration(0.005).sleep();
  }
  res.message = "servo did not reach the angle within " + std::to_string(config_.tilt_timeout_s) + " s";
  return true;
}

bool C167BridgeNode::onEmergencyStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  bool connected;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    estop_ = true;
    drive_pending_ = false;
    executor_.fail("emergency stop");
    connected = connected_;
  }
  post(
      [this](bp::C167Device* dev) {
        if (dev)
          dev->request(bp::Abort{}, config_.command_timeout_s);
        drive_moving_ = false;
      },
      true);
  ROS_WARN("c167_bridge: EMERGENCY STOP; motion refused until clear_emergency_stop");
  res.success = true;
  res.message = connected ? "emergency stop engaged: ABORT sent, motion refused until clear_emergency_stop"
                          : "emergency stop engaged; the C167 link is down, its watchdog stops the rover";
  return true;
}

bool C167BridgeNode::onClearEmergencyStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  auto reply = std::make_shared<std::promise<std::string>>();
  std::future<std::string> outcome = reply->get_future();
  const double timeout = config_.command_timeout_s;
  post([reply, timeout](bp::C167Device* dev) {
    if (!dev)
    {
      reply->set_value("C167 link is down; the C167 faults cannot be cleared");
      return;
    }
    try
    {
      const auto nack = dev->request(bp::ClearFaults{}, timeout);
      reply->set_value(nack ? "C167 refused CLEAR_FAULTS: " + bp::nackReasonName(nack->reason) : "");
    }
    catch (const std::exception& e)
    {
      reply->set_value(e.what());
      throw;
    }
  });
  if (outcome.wait_for(std::chrono::duration<double>(timeout + 1.0)) != std::future_status::ready)
  {
    res.success = false;
    res.message = "the I/O thread did not send the command";
    return true;
  }
  const std::string error = outcome.get();
  res.success = error.empty();
  if (!res.success)
  {
    res.message = error + "; emergency stop stays engaged";
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  estop_ = false;
  res.message = "emergency stop cleared, C167 faults cleared";
  ROS_INFO("c167_bridge: emergency stop cleared");
  return true;
}

void C167BridgeNode::onGoal(const rover_turn_assist::ExecuteManeuverGoalConstPtr& goal)
{
  rover_turn_assist::ExecuteManeuverResult result;
  result.success = false;
  std::size_t segments;
  double total_m;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    result.message = executor_.start(ros_io::toSegmentSpecs(goal->maneuver),
                                     {estop_, connected_ && have_telemetry_, latest_.faults}, odometry_.state().pose);
    if (result.message.empty())
      drive_pending_ = false;
    segments = executor_.segmentCount();
    total_m = executor_.totalLength();
  }
  if (!result.message.empty())
  {
    ROS_WARN("c167_bridge: %s", result.message.c_str());
    action_server_->setAborted(result, result.message);
    return;
  }
  ROS_INFO("c167_bridge: executing maneuver %u (%s, %zu segments, %.2f m)", goal->maneuver.id,
           goal->maneuver.method.c_str(), segments, total_m);

  ros::WallRate rate(20.0);
  while (true)
  {
    if (!ros::ok() || !running_)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      executor_.fail("node shutting down");
    }
    // onPreempt() normally got there first; this covers a cancel that arrived before the run started.
    if (action_server_->isPreemptRequested())
      onPreempt();
    std::optional<bp::ManeuverOutcome> outcome;
    bp::ManeuverFeedback f;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bp::PlanarPose pose = odometry_.state().pose;
      // Once the I/O thread has stopped, no ABORT can go out any more.
      outcome = executor_.outcome(pose, connected_ && running_);
      if (!outcome)
        f = executor_.feedback(pose);
    }
    if (outcome)
    {
      result.message = outcome->message;
      result.final_position_error_m = outcome->final_position_error_m;
      result.final_heading_error_rad = outcome->final_heading_error_rad;
      if (outcome->kind == bp::ManeuverOutcome::Kind::SUCCEEDED)
      {
        result.success = true;
        ROS_INFO("c167_bridge: maneuver %u completed (odometry error %.3f m, %.3f rad)", goal->maneuver.id,
                 result.final_position_error_m, result.final_heading_error_rad);
        action_server_->setSucceeded(result, result.message);
      }
      else if (outcome->kind == bp::ManeuverOutcome::Kind::CANCELED)
      {
        action_server_->setPreempted(result, result.message);
      }
      else
      {
        ROS_ERROR("c167_bridge: maneuver %u failed: %s", goal->maneuver.id, result.message.c_str());
        action_server_->setAborted(result, result.message);
      }
      return;
    }
    rover_turn_assist::ExecuteManeuverFeedback feedback;
    feedback.segment_index = static_cast<std::uint32_t>(f.segment_index);
    feedback.progress = f.progress;
    feedback.position_error_m = f.position_error_m;
    feedback.heading_error_rad = f.heading_error_rad;
    action_server_->publishFeedback(feedback);
    rate.sleep();
  }
}

void C167BridgeNode::onPreempt()
{
  // Called on a spinner thread as soon as the cancel arrives, so the ABORT does not wait for the
  // 20 Hz loop of onGoal().
  std::lock_guard<std::mutex> lock(mutex_);
  executor_.cancel();
}

void C167BridgeNode::diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const bp::LinkStats total = link_stats_.total();
  const std::uint16_t faults = have_telemetry_ && connected_ ? latest_.faults : 0;
  if (!connected_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "C167 link down: " + last_error_);
  else if (estop_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "emergency stop engaged");
  else if (faults & (bp::fault::COLLISION | bp::fault::WATCHDOG))
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "C167 faults latched: " + bp::faultNames(faults));
  else if (faults & bp::fault::LOW_BATTERY)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "low battery");
  else
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "connected");
  stat.add("port", config_.port);
  stat.add("connected", connected_);
  stat.add("connects", link_stats_.connects());
  stat.add("link losses", link_stats_.losses());
  stat.add("last error", last_error_);
  stat.add("emergency stop", estop_);
  stat.add("fault flags", bp::faultNames(faults));
  stat.add("battery voltage [V]", latest_.battery_v);
  stat.add("frames ok", total.frames_ok);
  stat.add("telemetry frames", total.telemetry_frames);
  stat.add("CRC errors", total.crc_errors);
  stat.add("length errors", total.length_errors);
  stat.add("unknown ids", total.unknown_ids);
  stat.add("sequence gaps", total.sequence_gaps);
  stat.add("garbage bytes", total.garbage_bytes);
  stat.add("NACKs", total.nacks);
  stat.add("refused commands", refused_commands_);
  stat.add("SERVO without reply", unanswered_servo_);
  stat.add("odometry glitches", odometry_.glitches());
  stat.add("odometry outages bridged", odometry_.bridgedOutages());
  stat.add("odometry fresh references", odometry_.freshReferences());
  stat.add("odometry last reconnect", last_join_.empty() ? std::string("none") : last_join_);
  stat.add("maneuver running", executor_.active());
}
}  // namespace rover_turn_assist::nodes
