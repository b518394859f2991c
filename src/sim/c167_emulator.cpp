#include "rover_turn_assist/sim/c167_emulator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "rover_turn_assist/base_protocol/frame.h"
#include "rover_turn_assist/base_protocol/messages.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/sim/tilt_servo.h"

namespace rover_turn_assist::sim
{
namespace bp = base_protocol;

namespace
{
constexpr double MAX_STEP_S = 0.002;
// The firmware never crawls slower than this near a segment end, so the trapezoid's tail is finite.
constexpr double MIN_CREEP_MPS = 0.005;
// Commands are quantised to 1e-4 rad; accept a limit that was rounded up by half an LSB.
constexpr double ANGLE_TOLERANCE_RAD = 0.5 * bp::ANGLE_LSB_RAD + 1e-12;

double approach(double value, double target, double max_change)
{
  if (target > value)
    return std::min(target, value + max_change);
  return std::max(target, value - max_change);
}

enum class Mode
{
  IDLE,
  DRIVE,
  SEGMENT
};
}  // namespace

struct C167Emulator::Impl
{
  common::VehicleGeometry geometry;
  const Terrain* terrain = nullptr;
  C167Options options;
  std::mt19937 rng;
  std::normal_distribution<double> gyro_noise{0.0, 1.0};

  bp::FrameParser parser;
  std::string outbox;  // telemetry due, handed out by advance()
  std::uint8_t tx_seq = 0;

  double t0_s = 0.0;      // start of the battery's discharge
  double clock0_s = 0.0;  // the C167 clock's zero: its last power-on
  double t_s = 0.0;
  bool session_open = false;
  double last_valid_frame_s = 0.0;
  double next_telemetry_s = 0.0;

  // Rover state.
  Pose2 pose;
  double speed_mps = 0.0;
  double steering_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
  double left_m = 0.0;  // rear wheel path lengths, the encoders' source
  double right_m = 0.0;
  std::uint32_t collisions = 0;
  bool stopped_by_collision = false;
  bool stopped_by_watchdog = false;

  // Commands.
  Mode mode = Mode::IDLE;
  double drive_speed_mps = 0.0;
  double drive_steering_rad = 0.0;
  std::deque<bp::Segment> queue;
  std::optional<bp::Segment> active;
  double active_progress_m = 0.0;
  bool active_rolling = false;  // steering reached, now driving
  std::uint16_t last_completed_id = 0;
  std::uint16_t latched_faults = 0;

  TiltServo servo;

  Impl(const common::VehicleGeometry& g, const Terrain* terr, const C167Options& o, const Pose2& p, double now)
    : geometry(g),
      terrain(terr),
      options(o),
      rng(o.seed),
      t0_s(now),
      clock0_s(now),
      t_s(now),
      last_valid_frame_s(now),
      pose(p),
      servo({o.servo_rate_rad_s, o.servo_accel_rad_s2, o.servo_settle_s}, 0.0, now)
  {}

  double servoAngle(double t) const { return servo.angleAt(t); }

  double batteryV() const
  {
    return options.battery_full_v - options.battery_drain_v_per_s * (t_s - t0_s) -
           options.battery_sag_v * std::abs(speed_mps) / options.max_speed_mps;
  }

  template <class M>
  std::string frame(const M& message)
  {
    return bp::encodeMessage(message, tx_seq++);
  }

  std::string nack(std::uint8_t id, std::uint8_t seq, bp::NackReason reason)
  {
    bp::Nack n;
    n.rejected_id = id;
    n.rejected_seq = seq;
    n.reason = static_cast<std::uint8_t>(reason);
    return frame(n);
  }

  std::string ack(const bp::Frame& f)
  {
    bp::Ack a;
    a.acked_id = f.id;
    a.acked_seq = f.seq;
    return frame(a);
  }

  bool motionActive() const { return mode != Mode::IDLE || speed_mps != 0.0; }

  /// ABORT semantics: drop the queue, stop driving (deceleration happens in integrate()).
  void stopMotion()
  {
    if (active || !queue.empty())
      latched_faults |= bp::fault::SEGMENT_ABORTED;
    active.reset();
    queue.clear();
    active_rolling = false;
    mode = Mode::IDLE;
    drive_speed_mps = 0.0;
  }

  void startNextSegment()
  {
    active.reset();
    active_progress_m = 0.0;
    active_rolling = false;
    if (queue.empty())
    {
      mode = Mode::IDLE;
      return;
    }
    active = queue.front();
    queue.pop_front();
    mode = Mode::SEGMENT;
  }

  /// Integrate the motion over dt at time t (end of the step).
  void integrate(double dt)
  {
    double steer_target = steering_rad;
    double v_target = 0.0;
    double remaining_m = 0.0;
    if (mode == Mode::DRIVE)
    {
      steer_target = drive_steering_rad;
      v_target = drive_speed_mps;
    }
    else if (mode == Mode::SEGMENT && active)
    {
      steer_target = active->steering_rad;
      if (!active_rolling && speed_mps == 0.0 && steering_rad == steer_target)
        active_rolling = true;
      if (active_rolling)
      {
        remaining_m = std::abs(active->distance_m) - active_progress_m;
        const double profile = std::max(std::sqrt(2.0 * options.max_accel_mps2 * remaining_m), MIN_CREEP_MPS);
        v_target = std::copysign(std::min(active->speed_mps, profile), active->distance_m);
      }
    }
    steering_rad = approach(steering_rad, steer_target, options.steering_rate_rad_s * dt);
    speed_mps = approach(speed_mps, v_target, options.max_accel_mps2 * dt);

    double ds = speed_mps * dt;
    bool segment_done = false;
    if (mode == Mode::SEGMENT && active_rolling && std::abs(ds) >= remaining_m)
    {
      ds = std::copysign(remaining_m, active->distance_m);
      segment_done = true;
    }
    const double curvature = std::tan(steering_rad) / geometry.wheelbase_m;
    yaw_rate_rad_s = speed_mps * curvature;
    if (ds != 0.0)
    {
      const double dyaw = ds * curvature;
      Pose2 next = pose;
      next.x_m += ds * std::cos(pose.yaw_rad + 0.5 * dyaw);
      next.y_m += ds * std::sin(pose.yaw_rad + 0.5 * dyaw);
      next.yaw_rad = std::remainder(pose.yaw_rad + dyaw, 2.0 * M_PI);
      if (terrain && terrain->footprintCollides(next))
      {
        // The chassis would touch an obstacle: the bumper stops the rover where it is.
        ++collisions;
        latched_faults |= bp::fault::COLLISION;
        stopMotion();
        speed_mps = 0.0;
        yaw_rate_rad_s = 0.0;
        stopped_by_collision = true;
        return;
      }
      pose = next;
      left_m += ds * (1.0 - 0.5 * geometry.track_m * curvature);
      right_m += ds * (1.0 + 0.5 * geometry.track_m * curvature);
      if (mode == Mode::SEGMENT && active_rolling)
        active_progress_m += std::abs(ds);
    }
    if (segment_done)
    {
      speed_mps = 0.0;
      yaw_rate_rad_s = 0.0;
      last_completed_id = active->segment_id;
      startNextSegment();
    }
  }

  bp::Telemetry telemetry()
  {
    bp::Telemetry m;
    m.time_ms = static_cast<std::uint32_t>(std::llround((t_s - clock0_s) * 1000.0));
    const auto ticks = [&](double d) {
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(std::llround(d * options.encoder_ticks_per_m)));
    };
    m.ticks_left = ticks(left_m);
    m.ticks_right = ticks(right_m);
    m.steering_rad = steering_rad;
    m.servo_rad = servoAngle(t_s);
    m.gyro_z_rad_s =
        yaw_rate_rad_s + (options.gyro_noise_rad_s > 0.0 ? options.gyro_noise_rad_s * gyro_noise(rng) : 0.0);
    const GroundContact c = contact();
    m.pitch_rad = c.pitch_rad;
    m.roll_rad = c.roll_rad;
    m.battery_v = batteryV();
    m.faults = latched_faults | (m.battery_v < options.low_battery_v ? bp::fault::LOW_BATTERY : 0);
    m.status = static_cast<std::uint8_t>(
        (speed_mps != 0.0 ? bp::status::MOVING : 0) | (active ? bp::status::SEGMENT_ACTIVE : 0) |
        (servo.moving(t_s) ? bp::status::SERVO_MOVING : 0) | (mode == Mode::DRIVE ? bp::status::DRIVE_MODE : 0));
    m.queue_length = static_cast<std::uint8_t>(queue.size());
    m.active_segment_id = active ? active->segment_id : 0;
    m.active_progress_m = active ? active_progress_m : 0.0;
    m.last_completed_segment_id = last_completed_id;
    return m;
  }

  GroundContact contact() const { return terrain ? terrain->groundContact(pose) : GroundContact{}; }

  void tripWatchdog()
  {
    stopMotion();
    latched_faults |= bp::fault::WATCHDOG;
    session_open = false;
    stopped_by_watchdog = true;
  }

  /// Advance the state to now, queueing telemetry in outbox.
  void step(double now)
  {
    while (t_s < now)
    {
      double t_next = std::min(now, t_s + MAX_STEP_S);
      const bool armed = session_open || motionActive();
      const double watchdog_at = last_valid_frame_s + options.watchdog_s;
      if (armed && watchdog_at > t_s)
        t_next = std::min(t_next, watchdog_at);
      if (session_open)
        t_next = std::min(t_next, std::max(next_telemetry_s, t_s));
      const double dt = t_next - t_s;
      if (dt > 0.0)
        integrate(dt);
      t_s = t_next;
      if (armed && t_s >= watchdog_at)
        tripWatchdog();
      if (session_open && t_s >= next_telemetry_s)
      {
        outbox += frame(telemetry());
        const double period = 1.0 / options.telemetry_rate_hz;
        next_telemetry_s += period;
        // After a long pause of the caller, do not burst the missed samples.
        if (next_telemetry_s < t_s)
          next_telemetry_s = t_s + period;
      }
    }
  }

  bool faultBlocksMotion() const { return latched_faults & (bp::fault::COLLISION | bp::fault::WATCHDOG); }

  std::string handle(const bp::Frame& f, double now)
  {
    using bp::MessageId;
    using bp::NackReason;
    const auto size = bp::payloadSize(f.id);
    if (!size || f.id >= 0x80)
      return nack(f.id, f.seq, NackReason::UNKNOWN_ID);
    if (f.payload.size() != *size)
      return nack(f.id, f.seq, NackReason::BAD_LENGTH);
    last_valid_frame_s = now;
    const auto id = static_cast<MessageId>(f.id);
    if (id == MessageId::HEARTBEAT)
      return {};
    if (id == MessageId::HELLO)
    {
      const bp::Hello h = bp::decodeHello(f.payload);
      if (h.major != bp::PROTOCOL_MAJOR)
        return nack(f.id, f.seq, NackReason::VERSION);
      // A new host must not inherit the old host's motion.
      stopMotion();
      session_open = true;
      last_completed_id = 0;
      next_telemetry_s = now;
      bp::HelloAck a;
      a.watchdog_s = options.watchdog_s;
      a.encoder_ticks_per_m = options.encoder_ticks_per_m;
      a.telemetry_rate_hz = static_cast<std::uint8_t>(std::lround(options.telemetry_rate_hz));
      a.queue_capacity = options.queue_capacity;
      a.firmware_build = 1;
      return frame(a);
    }
    if (id == MessageId::ABORT)
    {
      stopMotion();
      return ack(f);
    }
    if (!session_open)
      return nack(f.id, f.seq, NackReason::NOT_CONNECTED);
    const double max_steer = geometry.max_steering_rad + ANGLE_TOLERANCE_RAD;
    switch (id)
    {
      case MessageId::CLEAR_FAULTS: latched_faults = 0; return ack(f);
      case MessageId::SERVO: {
        const bp::Servo s = bp::decodeServo(f.payload);
        if (s.angle_rad < geometry.tilt_min_rad - ANGLE_TOLERANCE_RAD ||
            s.angle_rad > geometry.tilt_max_rad + ANGLE_TOLERANCE_RAD)
          return nack(f.id, f.seq, NackReason::OUT_OF_RANGE);
        servo.command(s.angle_rad, now);
        return ack(f);
      }
      case MessageId::DRIVE: {
        const bp::Drive d = bp::decodeDrive(f.payload);
        if (std::abs(d.speed_mps) > options.max_speed_mps || std::abs(d.steering_rad) > max_steer)
          return nack(f.id, f.seq, NackReason::OUT_OF_RANGE);
        if (d.speed_mps == 0.0)
        {
          stopMotion();
          drive_steering_rad = d.steering_rad;
          return ack(f);
        }
        if (faultBlocksMotion())
          return nack(f.id, f.seq, NackReason::FAULT_LATCHED);
        if (mode == Mode::SEGMENT)
          return nack(f.id, f.seq, NackReason::BUSY);
        mode = Mode::DRIVE;
        drive_speed_mps = d.speed_mps;
        drive_steering_rad = d.steering_rad;
        stopped_by_collision = stopped_by_watchdog = false;
        return ack(f);
      }
      case MessageId::SEGMENT: {
        const bp::Segment s = bp::decodeSegment(f.payload);
        if (s.segment_id == 0 || s.distance_m == 0.0 || !(s.speed_mps > 0.0) || s.speed_mps > options.max_speed_mps ||
            std::abs(s.steering_rad) > max_steer)
          return nack(f.id, f.seq, NackReason::OUT_OF_RANGE);
        if (faultBlocksMotion())
          return nack(f.id, f.seq, NackReason::FAULT_LATCHED);
        if (mode == Mode::DRIVE && (drive_speed_mps != 0.0 || speed_mps != 0.0))
          return nack(f.id, f.seq, NackReason::BUSY);
        if (queue.size() >= options.queue_capacity)
          return nack(f.id, f.seq, NackReason::QUEUE_FULL);
        queue.push_back(s);
        latched_faults &= static_cast<std::uint16_t>(~bp::fault::SEGMENT_ABORTED);
        stopped_by_collision = stopped_by_watchdog = false;
        if (!active)
          startNextSegment();
        return ack(f);
      }
      default: return nack(f.id, f.seq, NackReason::UNKNOWN_ID);
    }
  }
};

C167Emulator::C167Emulator(const common::VehicleGeometry& geometry, const Terrain* terrain, const C167Options& options,
                           const Pose2& initial_pose, double now_s)
{
  if (!(geometry.wheelbase_m > 0.0) || !(geometry.max_steering_rad > 0.0))
    throw ConfigError("C167 emulator: the vehicle geometry needs a positive wheelbase and steering limit");
  if (!(options.watchdog_s > 0.0) || !(options.telemetry_rate_hz > 0.0) || options.telemetry_rate_hz > 255.0 ||
      !(options.max_speed_mps > 0.0) || !(options.max_accel_mps2 > 0.0) || !(options.steering_rate_rad_s > 0.0) ||
      !(options.servo_rate_rad_s > 0.0) || !(options.servo_accel_rad_s2 > 0.0) || !(options.servo_settle_s >= 0.0) ||
      !(options.encoder_ticks_per_m > 0.0) || !(options.gyro_noise_rad_s >= 0.0) || options.queue_capacity == 0 ||
      !(options.low_battery_v >= 0.0))
    throw ConfigError(
        "C167 emulator: options must be positive (watchdog, rates, limits, encoder resolution, "
        "queue capacity)");
  impl_ = std::make_unique<Impl>(geometry, terrain, options, initial_pose, now_s);
}

C167Emulator::~C167Emulator() = default;

std::string C167Emulator::receive(std::string_view bytes, double now_s)
{
  Impl& s = *impl_;
  s.parser.feed(bytes);
  std::vector<base_protocol::ParseResult> frames;
  while (auto r = s.parser.next())
    frames.push_back(std::move(*r));
  // The real C167 sees each frame when it arrives; here the frames may have waited in the pty
  // while the caller was busy. A well-formed host frame proves the host was alive meanwhile, so the
  // catch-up below must not trip the watchdog for the caller's own pause.
  for (const auto& r : frames)
    if (r.valid && r.frame.id < 0x80 && base_protocol::payloadSize(r.frame.id) == r.frame.payload.size())
      s.last_valid_frame_s = std::max(s.last_valid_frame_s, now_s);
  s.step(now_s);
  std::string replies;
  for (const auto& r : frames)
  {
    if (!r.valid)
    {
      replies += s.nack(r.frame.id, r.frame.seq,
                        r.fault == base_protocol::FrameFault::BAD_CRC ? base_protocol::NackReason::BAD_CRC
                                                                      : base_protocol::NackReason::BAD_LENGTH);
      continue;
    }
    replies += s.handle(r.frame, now_s);
  }
  return replies;
}

std::string C167Emulator::advance(double now_s)
{
  impl_->step(now_s);
  std::string out;
  std::swap(out, impl_->outbox);
  return out;
}

void C167Emulator::linkReset()
{
  // The host is gone: its session ends, but a moving rover keeps moving until the watchdog.
  impl_->parser.reset();
  impl_->session_open = false;
  impl_->outbox.clear();
}

void C167Emulator::powerCycle(double now_s)
{
  Impl& s = *impl_;
  s.step(now_s);
  // Without power the motors stop at once; the RAM (session, queue, latches, ids, counters) is
  // gone. The servo and the steering stay where they are, the battery keeps its charge.
  s.speed_mps = 0.0;
  s.yaw_rate_rad_s = 0.0;
  s.mode = Mode::IDLE;
  s.drive_speed_mps = 0.0;
  s.queue.clear();
  s.active.reset();
  s.active_progress_m = 0.0;
  s.active_rolling = false;
  s.last_completed_id = 0;
  s.latched_faults = 0;
  s.stopped_by_collision = s.stopped_by_watchdog = false;
  s.left_m = s.right_m = 0.0;
  s.clock0_s = now_s;
  s.tx_seq = 0;
  s.last_valid_frame_s = now_s;
  linkReset();
}

RoverTruth C167Emulator::truth() const
{
  const Impl& s = *impl_;
  RoverTruth t;
  t.t_s = s.t_s;
  t.pose = s.pose;
  t.contact = s.contact();
  t.speed_mps = s.speed_mps;
  t.steering_rad = s.steering_rad;
  t.tilt_rad = s.servoAngle(s.t_s);
  t.collisions = s.collisions;
  t.stopped_by_collision = s.stopped_by_collision;
  t.stopped_by_watchdog = s.stopped_by_watchdog;
  return t;
}

double C167Emulator::tiltAt(double t_s) const { return impl_->servoAngle(t_s); }
}  // namespace rover_turn_assist::sim
