#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rover_turn_assist/base_protocol/messages.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/c167_emulator.h"

namespace bp = rover_turn_assist::base_protocol;
using rover_turn_assist::common::VehicleGeometry;
using rover_turn_assist::sim::C167Emulator;
using rover_turn_assist::sim::C167Options;
using rover_turn_assist::sim::GroundContact;
using rover_turn_assist::sim::Pose2;
using rover_turn_assist::sim::Terrain;

namespace
{
VehicleGeometry geometry()
{
  return rover_turn_assist::common::vehicleGeometryFromUrdfFile(RTA_SOURCE_DIR "/urdf/outdoor_merlin.urdf");
}

// Flat ground at z = 0, tilted by a fixed pitch, with an optional wall x >= wall_x_m.
class FlatTerrain : public Terrain
{
public:
  FlatTerrain(const VehicleGeometry& g, double wall_x_m, double pitch_rad)
    : g_(g),
      wall_x_m_(wall_x_m),
      pitch_rad_(pitch_rad)
  {}
  bool footprintCollides(const Pose2& p) const override
  {
    for (double x : {g_.footprint_min_x_m, g_.footprint_max_x_m})
      for (double y : {-g_.footprint_half_width_m, g_.footprint_half_width_m})
        if (p.x_m + x * std::cos(p.yaw_rad) - y * std::sin(p.yaw_rad) >= wall_x_m_)
          return true;
    return false;
  }
  GroundContact groundContact(const Pose2&) const override
  {
    GroundContact c;
    c.pitch_rad = pitch_rad_;
    return c;
  }
  double castRay(const Eigen::Vector3d&, const Eigen::Vector3d&, double, double&) const override { return -1.0; }

private:
  VehicleGeometry g_;
  double wall_x_m_;
  double pitch_rad_;
};

struct Replies
{
  std::vector<bp::Ack> acks;
  std::vector<bp::Nack> nacks;
  std::vector<bp::HelloAck> hello_acks;
  std::vector<bp::Telemetry> telemetry;
};

void parseInto(bp::FrameParser& parser, const std::string& wire, Replies& out)
{
  parser.feed(wire);
  while (auto r = parser.next())
  {
    ASSERT_TRUE(r->valid);
    switch (static_cast<bp::MessageId>(r->frame.id))
    {
      case bp::MessageId::ACK: out.acks.push_back(bp::decodeAck(r->frame.payload)); break;
      case bp::MessageId::NACK: out.nacks.push_back(bp::decodeNack(r->frame.payload)); break;
      case bp::MessageId::HELLO_ACK: out.hello_acks.push_back(bp::decodeHelloAck(r->frame.payload)); break;
      case bp::MessageId::TELEMETRY: out.telemetry.push_back(bp::decodeTelemetry(r->frame.payload)); break;
      default: FAIL() << "unexpected id " << int(r->frame.id);
    }
  }
}

// Drives an emulator on a virtual clock, as rover_sim does on the real one.
class Bench
{
public:
  explicit Bench(double wall_x_m = 1e9, C167Options options = C167Options(), double pitch_rad = 0.0)
    : geometry_(geometry()),
      terrain_(geometry_, wall_x_m, pitch_rad),
      emu_(geometry_, &terrain_, options, Pose2{}, 0.0)
  {}

  template <class M>
  Replies send(const M& m)
  {
    return sendRaw(bp::encodeMessage(m, seq_++));
  }
  Replies sendRaw(const std::string& wire)
  {
    Replies r;
    parseInto(parser_, emu_.receive(wire, t_), r);
    return r;
  }
  void hello() { ASSERT_EQ(send(bp::Hello{}).hello_acks.size(), 1u); }
  /// Advance by duration_s in 10 ms steps; heartbeat every 0.1 s if asked. @return telemetry.
  std::vector<bp::Telemetry> run(double duration_s, bool heartbeat = true)
  {
    Replies r;
    const double end = t_ + duration_s;
    double next_hb = t_;
    while (t_ < end - 1e-9)
    {
      t_ += 0.01;
      if (heartbeat && t_ >= next_hb)
      {
        send(bp::Heartbeat{});
        next_hb += 0.1;
      }
      parseInto(parser_, emu_.advance(t_), r);
    }
    return r.telemetry;
  }
  /// The caller (rover_sim) is busy: time passes without advance().
  void pause(double dt_s) { t_ += dt_s; }
  C167Emulator& emu() { return emu_; }
  const VehicleGeometry& g() const { return geometry_; }
  double now() const { return t_; }

private:
  VehicleGeometry geometry_;
  FlatTerrain terrain_;
  C167Emulator emu_;
  bp::FrameParser parser_;
  double t_ = 0.0;
  std::uint8_t seq_ = 0;
};

bp::Segment segment(std::uint16_t id, double distance_m, double steering_rad, double speed_mps = 0.2)
{
  bp::Segment s;
  s.segment_id = id;
  s.distance_m = distance_m;
  s.steering_rad = steering_rad;
  s.speed_mps = speed_mps;
  return s;
}

std::uint8_t reason(bp::NackReason r) { return static_cast<std::uint8_t>(r); }
}  // namespace

TEST(C167Emulator, HandshakeThenTelemetryAtFiftyHertz)
{
  Bench b;
  EXPECT_TRUE(b.run(0.5).empty()) << "no telemetry before HELLO";
  const Replies r = b.send(bp::Hello{});
  ASSERT_EQ(r.hello_acks.size(), 1u);
  EXPECT_EQ(r.hello_acks[0].major, bp::PROTOCOL_MAJOR);
  EXPECT_NEAR(r.hello_acks[0].watchdog_s, 0.3, 1e-9);
  EXPECT_NEAR(r.hello_acks[0].encoder_ticks_per_m, 2000.0, 1e-9);
  EXPECT_EQ(r.hello_acks[0].telemetry_rate_hz, 50);
  const auto tm = b.run(1.0);
  EXPECT_GE(tm.size(), 50u);
  EXPECT_LE(tm.size(), 51u);
  EXPECT_EQ(tm.back().time_ms - tm.front().time_ms, 20u * (tm.size() - 1));
  EXPECT_NEAR(tm.back().battery_v, 12.6, 0.01);
}

TEST(C167Emulator, UnsupportedVersionIsRefused)
{
  Bench b;
  const Replies r = b.send(bp::Hello{2, 0});
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::VERSION));
  EXPECT_TRUE(b.run(0.2).empty());
}

TEST(C167Emulator, MotionBeforeHelloIsNotConnected)
{
  Bench b;
  const Replies r = b.send(bp::Drive{0.2, 0.0});
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::NOT_CONNECTED));
  b.run(0.5);
  EXPECT_EQ(b.emu().truth().pose.x_m, 0.0);
}

TEST(C167Emulator, MalformedFramesAreNackedWithTheirReason)
{
  Bench b;
  b.hello();
  std::string bad_crc = bp::encodeMessage(bp::Drive{0.1, 0.0}, 50);
  bad_crc.back() ^= 0x5A;
  Replies r = b.sendRaw(bad_crc);
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::BAD_CRC));
  EXPECT_EQ(r.nacks[0].rejected_id, 0x03);
  EXPECT_EQ(r.nacks[0].rejected_seq, 50);

  r = b.sendRaw(bp::encodeFrame(0x03, 51, "abc"));  // DRIVE needs 4 bytes
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::BAD_LENGTH));

  r = b.sendRaw(bp::encodeFrame(0x42, 52, ""));
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::UNKNOWN_ID));

  r = b.sendRaw(bp::encodeMessage(bp::Telemetry{}, 53));  // a C167 -> host id
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::UNKNOWN_ID));

  r = b.send(bp::Drive{0.6, 0.0});  // above the firmware's 0.5 m/s
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::OUT_OF_RANGE));
  r = b.send(bp::Drive{0.1, b.g().max_steering_rad + 0.01});
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::OUT_OF_RANGE));
  r = b.send(segment(0, 1.0, 0.0));
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::OUT_OF_RANGE));
  b.run(0.3);
  EXPECT_EQ(b.emu().truth().pose.x_m, 0.0) << "no rejected frame may move the rover";
}

TEST(C167Emulator, DriveKeepsGoingWithHeartbeatsAndTheWatchdogStopsItWithout)
{
  Bench b;
  b.hello();
  ASSERT_EQ(b.send(bp::Drive{0.3, 0.0}).acks.size(), 1u);
  b.run(1.0);
  EXPECT_NEAR(b.emu().truth().speed_mps, 0.3, 1e-9);
  const double x_before = b.emu().truth().pose.x_m;
  EXPECT_GT(x_before, 0.2);

  const double silent_from = b.now();
  const auto tm = b.run(1.0, false);
  const auto truth = b.emu().truth();
  EXPECT_EQ(truth.speed_mps, 0.0);
  EXPECT_TRUE(truth.stopped_by_watchdog);
  // Stopped within the watchdog time plus the braking time at 1 m/s^2.
  EXPECT_LE(truth.pose.x_m - x_before, 0.3 * 0.3 + 0.5 * 0.3 * 0.3 / 1.0 + 0.01);
  ASSERT_FALSE(tm.empty());
  EXPECT_LE(tm.back().time_ms / 1000.0, silent_from + 0.3 + 0.02) << "the session ends with the watchdog";
  EXPECT_FALSE(tm.back().faults & bp::fault::WATCHDOG);

  // A new session reports the latch, and motion is refused until CLEAR_FAULTS.
  b.hello();
  const auto after = b.run(0.05);
  ASSERT_FALSE(after.empty());
  EXPECT_TRUE(after.back().faults & bp::fault::WATCHDOG);
  Replies r = b.send(bp::Drive{0.1, 0.0});
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::FAULT_LATCHED));
  EXPECT_EQ(b.send(bp::ClearFaults{}).acks.size(), 1u);
  EXPECT_EQ(b.send(bp::Drive{0.1, 0.0}).acks.size(), 1u);
}

TEST(C167Emulator, ACallerPauseWithHostFramesWaitingDoesNotTripTheWatchdog)
{
  Bench b;
  b.hello();
  ASSERT_EQ(b.send(bp::Drive{0.2, 0.0}).acks.size(), 1u);
  b.run(0.5);
  b.pause(0.5);  // the heartbeats sent meanwhile are delivered together now
  b.send(bp::Heartbeat{});
  b.run(0.2);
  EXPECT_FALSE(b.emu().truth().stopped_by_watchdog);
  EXPECT_NEAR(b.emu().truth().speed_mps, 0.2, 1e-9);
  b.pause(0.5);  // no host frame during this pause: the host is gone
  b.run(0.2, false);
  EXPECT_TRUE(b.emu().truth().stopped_by_watchdog);
}

TEST(C167Emulator, StraightArcAndReverseSegmentsEndOnTheKinematicPose)
{
  Bench b;
  b.hello();
  const double L = b.g().wheelbase_m;
  const double steer = 0.3;
  const double arc = 0.8;
  EXPECT_EQ(b.send(segment(1, 0.5, 0.0)).acks.size(), 1u);
  EXPECT_EQ(b.send(segment(2, arc, steer)).acks.size(), 1u);
  EXPECT_EQ(b.send(segment(3, -0.3, 0.0, 0.1)).acks.size(), 1u);
  const auto tm = b.run(15.0);
  ASSERT_FALSE(tm.empty());
  EXPECT_EQ(tm.back().last_completed_segment_id, 3);
  EXPECT_EQ(tm.back().active_segment_id, 0);
  EXPECT_FALSE(tm.back().status & bp::status::MOVING);

  const double theta = arc * std::tan(steer) / L;
  const double R = L / std::tan(steer);
  double x = 0.5 + R * std::sin(theta);
  double y = R * (1.0 - std::cos(theta));
  x -= 0.3 * std::cos(theta);
  y -= 0.3 * std::sin(theta);
  const auto truth = b.emu().truth();
  EXPECT_NEAR(truth.pose.x_m, x, 2e-3);
  EXPECT_NEAR(truth.pose.y_m, y, 2e-3);
  EXPECT_NEAR(truth.pose.yaw_rad, theta, 1e-3);
  EXPECT_EQ(truth.collisions, 0u);

  // Encoders: the mean rear-wheel path is the driven length, their difference the heading change.
  const double ticks_per_m = 2000.0;
  const double left = tm.back().ticks_left / ticks_per_m;
  const double right = tm.back().ticks_right / ticks_per_m;
  EXPECT_NEAR(0.5 * (left + right), 0.5 + arc - 0.3, 2e-3);
  EXPECT_NEAR((right - left) / b.g().track_m, theta, 5e-3);
}

TEST(C167Emulator, SegmentProgressIsReportedAndTheQueueIsBounded)
{
  Bench b;
  b.hello();
  for (std::uint16_t id = 1; id <= 9; ++id)
    EXPECT_EQ(b.send(segment(id, 0.1, 0.0)).acks.size(), 1u) << id;  // 1 active + 8 waiting
  const Replies r = b.send(segment(10, 0.1, 0.0));
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::QUEUE_FULL));
  const auto tm = b.run(0.5);
  ASSERT_FALSE(tm.empty());
  EXPECT_EQ(tm.back().queue_length, 8u);
  EXPECT_EQ(tm.back().active_segment_id, 1u);
  EXPECT_TRUE(tm.back().status & bp::status::SEGMENT_ACTIVE);
  EXPECT_GT(tm.back().active_progress_m, 0.0);
  EXPECT_LT(tm.back().active_progress_m, 0.1);
}

TEST(C167Emulator, SteeringSlewsWithTheRoverStandingBeforeASegmentRolls)
{
  Bench b;
  b.hello();
  b.send(segment(1, 0.2, -0.4));
  b.run(0.1);
  auto truth = b.emu().truth();
  EXPECT_EQ(truth.speed_mps, 0.0);
  EXPECT_NEAR(truth.steering_rad, -0.15, 0.02);  // 1.5 rad/s
  b.run(0.4);
  truth = b.emu().truth();
  EXPECT_NEAR(truth.steering_rad, -0.4, 1e-9);
  EXPECT_GT(truth.speed_mps, 0.0);
}

TEST(C167Emulator, AbortStopsTheRoverAndDropsTheQueue)
{
  Bench b;
  b.hello();
  b.send(segment(1, 2.0, 0.0, 0.3));
  b.send(segment(2, 2.0, 0.0, 0.3));
  b.run(1.5);
  ASSERT_NEAR(b.emu().truth().speed_mps, 0.3, 1e-9);
  EXPECT_EQ(b.send(bp::Abort{}).acks.size(), 1u);
  const auto tm = b.run(0.3 / 1.0 + 0.05);
  EXPECT_EQ(b.emu().truth().speed_mps, 0.0);
  ASSERT_FALSE(tm.empty());
  EXPECT_TRUE(tm.back().faults & bp::fault::SEGMENT_ABORTED);
  EXPECT_EQ(tm.back().active_segment_id, 0);
  EXPECT_EQ(tm.back().queue_length, 0);
  EXPECT_EQ(tm.back().last_completed_segment_id, 0);
  // ABORT is not a latched fault: the next segment is accepted and clears SEGMENT_ABORTED.
  EXPECT_EQ(b.send(segment(3, 0.1, 0.0)).acks.size(), 1u);
  EXPECT_FALSE(b.run(0.1).back().faults & bp::fault::SEGMENT_ABORTED);
}

// The servo's own limits are tested in test/unit/sim/tilt_servo_test.cpp; here its command,
// telemetry and status.
TEST(C167Emulator, ServoSlewsAtItsRateThenSettles)
{
  Bench b;
  b.hello();
  Replies r = b.send(bp::Servo{b.g().tilt_min_rad - 0.01});
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::OUT_OF_RANGE));

  const double t0 = b.now();
  EXPECT_EQ(b.send(bp::Servo{-0.5}).acks.size(), 1u);
  auto tm = b.run(0.2);
  // 0.1 s at 10 rad/s^2 up to the slew rate of 1 rad/s, then cruising.
  EXPECT_NEAR(b.emu().tiltAt(t0 + 0.1), -0.05, 1e-9);
  EXPECT_NEAR(b.emu().truth().tilt_rad, -0.15, 1e-9);
  EXPECT_TRUE(tm.back().status & bp::status::SERVO_MOVING);
  // Reaches -0.5 after 0.6 s (braking in the last 0.1 s), then oscillates around it for settle_s = 0.05 s.
  b.run(0.41);
  EXPECT_NEAR(b.emu().truth().tilt_rad, -0.5, 0.005);
  tm = b.run(0.1);
  EXPECT_NEAR(b.emu().truth().tilt_rad, -0.5, 1e-12);
  EXPECT_FALSE(tm.back().status & bp::status::SERVO_MOVING);
  EXPECT_NEAR(tm.back().servo_rad, -0.5, 1e-9);
}

TEST(C167Emulator, CollisionStopsLatchesAndCounts)
{
  Bench b(0.8);  // the chassis front (0.51 m ahead of base_link) touches the wall at x = 0.29
  b.hello();
  b.send(segment(1, 1.0, 0.0, 0.2));
  auto tm = b.run(4.0);
  auto truth = b.emu().truth();
  EXPECT_EQ(truth.collisions, 1u);
  EXPECT_TRUE(truth.stopped_by_collision);
  EXPECT_EQ(truth.speed_mps, 0.0);
  EXPECT_NEAR(truth.pose.x_m, 0.8 - b.g().footprint_max_x_m, 0.005);
  ASSERT_FALSE(tm.empty());
  EXPECT_TRUE(tm.back().faults & bp::fault::COLLISION);
  EXPECT_TRUE(tm.back().faults & bp::fault::SEGMENT_ABORTED);
  Replies r = b.send(segment(2, -0.2, 0.0));
  ASSERT_EQ(r.nacks.size(), 1u);
  EXPECT_EQ(r.nacks[0].reason, reason(bp::NackReason::FAULT_LATCHED));
  EXPECT_EQ(b.send(bp::ClearFaults{}).acks.size(), 1u);
  EXPECT_EQ(b.send(segment(2, -0.2, 0.0)).acks.size(), 1u);
  tm = b.run(3.0);
  EXPECT_EQ(tm.back().last_completed_segment_id, 2);
  EXPECT_EQ(b.emu().truth().collisions, 1u);
}

TEST(C167Emulator, InclinometerReportsTheTerrain)
{
  Bench b(1e9, C167Options(), 0.1);
  b.hello();
  const auto tm = b.run(0.1);
  ASSERT_FALSE(tm.empty());
  EXPECT_NEAR(tm.back().pitch_rad, 0.1, 1e-9);
  EXPECT_NEAR(b.emu().truth().contact.pitch_rad, 0.1, 1e-12);
}

TEST(C167Emulator, LinkResetEndsTheSessionButTheWatchdogStillStopsTheRover)
{
  Bench b;
  b.hello();
  b.send(bp::Drive{0.2, 0.1});
  b.run(1.0);
  b.emu().linkReset();
  const auto tm = b.run(1.0, false);
  EXPECT_TRUE(tm.empty());
  EXPECT_EQ(b.emu().truth().speed_mps, 0.0);
  EXPECT_TRUE(b.emu().truth().stopped_by_watchdog);
  // Encoder counts survive the session: the new session's ticks continue from the old ones.
  b.hello();
  const auto after = b.run(0.1);
  ASSERT_FALSE(after.empty());
  EXPECT_GT(after.back().ticks_left, 0);
}

TEST(C167Emulator, PowerCycleStopsTheRoverAndRestartsClockAndCounters)
{
  Bench b;
  b.hello();
  b.send(segment(5, 1.0, 0.2));
  b.send(segment(6, 1.0, 0.0));
  const auto before = b.run(2.0);
  ASSERT_FALSE(before.empty());
  ASSERT_GT(before.back().ticks_left, 0);
  ASSERT_NE(b.emu().truth().speed_mps, 0.0);
  const Pose2 at_power_off = b.emu().truth().pose;
  b.emu().powerCycle(b.now());
  EXPECT_EQ(b.emu().truth().speed_mps, 0.0);
  EXPECT_TRUE(b.run(0.5, false).empty());                 // no session: silent
  EXPECT_EQ(b.emu().truth().pose.x_m, at_power_off.x_m);  // stopped at once, nothing queued
  b.emu().powerCycle(b.now());                            // power on (rover_sim calls it again at the replug)
  b.hello();
  const auto after = b.run(0.2);
  ASSERT_FALSE(after.empty());
  EXPECT_LE(after.front().time_ms, 20u);
  EXPECT_EQ(after.back().ticks_left, 0);
  EXPECT_EQ(after.back().ticks_right, 0);
  EXPECT_EQ(after.back().faults & ~bp::fault::LOW_BATTERY, 0u);  // no latch survives
  EXPECT_EQ(after.back().active_segment_id, 0u);
  EXPECT_EQ(after.back().last_completed_segment_id, 0u);
}

TEST(C167Emulator, InvalidOptionsAreAConfigError)
{
  C167Options o;
  o.watchdog_s = 0.0;
  const auto g = geometry();
  EXPECT_THROW(C167Emulator(g, nullptr, o, Pose2{}, 0.0), rover_turn_assist::ConfigError);
}
