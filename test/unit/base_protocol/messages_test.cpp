#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rover_turn_assist/base_protocol/messages.h"
#include "rover_turn_assist/common/errors.h"

using namespace rover_turn_assist::base_protocol;
using rover_turn_assist::DataError;

namespace
{
std::string bytes(std::initializer_list<int> values)
{
  std::string s;
  for (int v : values)
    s.push_back(static_cast<char>(v));
  return s;
}

// Every payload must come back byte for byte after decode + encode.
template <class M, class Decode>
void expectBytesRoundTrip(const M& m, Decode decode)
{
  const std::string payload = encodePayload(m);
  EXPECT_EQ(payload.size(), payloadSize(static_cast<std::uint8_t>(M::ID)).value());
  EXPECT_EQ(encodePayload(decode(payload)), payload) << messageName(static_cast<std::uint8_t>(M::ID));
}
}  // namespace

TEST(Messages, DriveWireLayoutIsLittleEndianMillimetresAndTenthMilliradians)
{
  Drive d;
  d.speed_mps = -0.25;
  d.steering_rad = 0.45;
  EXPECT_EQ(encodePayload(d), bytes({0x06, 0xFF, 0x94, 0x11}));  // -250 mm/s, 4500
  const Drive back = decodeDrive(encodePayload(d));
  EXPECT_DOUBLE_EQ(back.speed_mps, -0.25);
  EXPECT_NEAR(back.steering_rad, 0.45, 1e-12);
}

TEST(Messages, SegmentRoundTripsWithinOneLsb)
{
  Segment s;
  s.segment_id = 65535;
  s.distance_m = -1.2345;
  s.steering_rad = -0.3333;
  s.speed_mps = 0.15;
  const Segment back = decodeSegment(encodePayload(s));
  EXPECT_EQ(back.segment_id, 65535);
  EXPECT_NEAR(back.distance_m, -1.2345, 0.5e-3 + 1e-12);
  EXPECT_NEAR(back.steering_rad, -0.3333, 0.5e-4 + 1e-12);
  EXPECT_NEAR(back.speed_mps, 0.15, 1e-12);
  expectBytesRoundTrip(s, decodeSegment);
}

TEST(Messages, EveryMessageRoundTrips)
{
  expectBytesRoundTrip(Hello{3, 4}, decodeHello);
  Drive d{0.4, -0.1};
  expectBytesRoundTrip(d, decodeDrive);
  Servo sv;
  sv.angle_rad = -0.6981;
  expectBytesRoundTrip(sv, decodeServo);
  EXPECT_NEAR(decodeServo(encodePayload(sv)).angle_rad, -0.6981, 1e-12);
  expectBytesRoundTrip(Ack{0x04, 200}, decodeAck);
  Nack n;
  n.rejected_id = 0x33;
  n.rejected_seq = 17;
  n.reason = static_cast<std::uint8_t>(NackReason::QUEUE_FULL);
  expectBytesRoundTrip(n, decodeNack);
  EXPECT_EQ(decodeNack(encodePayload(n)).reason, 5);

  HelloAck h;
  h.watchdog_s = 0.3;
  h.encoder_ticks_per_m = 2048.5;
  h.telemetry_rate_hz = 50;
  h.queue_capacity = 8;
  h.firmware_build = 513;
  expectBytesRoundTrip(h, decodeHelloAck);
  const HelloAck hb = decodeHelloAck(encodePayload(h));
  EXPECT_NEAR(hb.watchdog_s, 0.3, 1e-12);
  EXPECT_NEAR(hb.encoder_ticks_per_m, 2048.5, 1e-9);
  EXPECT_EQ(hb.firmware_build, 513);

  Telemetry t;
  t.time_ms = 0xFEDCBA98u;
  t.ticks_left = -123456;
  t.ticks_right = std::numeric_limits<std::int32_t>::max();
  t.steering_rad = -0.45;
  t.servo_rad = 0.1745;
  t.gyro_z_rad_s = 0.6;
  t.pitch_rad = -0.05;
  t.roll_rad = 0.02;
  t.battery_v = 12.345;
  t.faults = fault::COLLISION | fault::LOW_BATTERY;
  t.status = status::MOVING | status::SEGMENT_ACTIVE;
  t.queue_length = 3;
  t.active_segment_id = 42;
  t.active_progress_m = 0.512;
  t.last_completed_segment_id = 41;
  expectBytesRoundTrip(t, decodeTelemetry);
  const Telemetry tb = decodeTelemetry(encodePayload(t));
  EXPECT_EQ(tb.time_ms, t.time_ms);
  EXPECT_EQ(tb.ticks_left, t.ticks_left);
  EXPECT_EQ(tb.ticks_right, t.ticks_right);
  EXPECT_NEAR(tb.steering_rad, -0.45, 1e-12);
  EXPECT_NEAR(tb.servo_rad, 0.1745, 1e-12);
  EXPECT_NEAR(tb.gyro_z_rad_s, 0.6, 1e-12);
  EXPECT_NEAR(tb.pitch_rad, -0.05, 1e-12);
  EXPECT_NEAR(tb.roll_rad, 0.02, 1e-12);
  EXPECT_NEAR(tb.battery_v, 12.345, 1e-12);
  EXPECT_EQ(tb.faults, t.faults);
  EXPECT_EQ(tb.status, t.status);
  EXPECT_EQ(tb.queue_length, 3);
  EXPECT_EQ(tb.active_segment_id, 42);
  EXPECT_NEAR(tb.active_progress_m, 0.512, 1e-12);
  EXPECT_EQ(tb.last_completed_segment_id, 41);

  EXPECT_TRUE(encodePayload(Heartbeat{}).empty());
  EXPECT_TRUE(encodePayload(Abort{}).empty());
  EXPECT_TRUE(encodePayload(ClearFaults{}).empty());
}

TEST(Messages, NonFiniteOrUnrepresentableCommandsAreRefused)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(encodePayload(Drive{nan, 0.0}), DataError);
  EXPECT_THROW(encodePayload(Drive{0.0, std::numeric_limits<double>::infinity()}), DataError);
  EXPECT_THROW(encodePayload(Drive{40.0, 0.0}), DataError);  // 40000 mm/s does not fit int16
  Segment s;
  s.speed_mps = -0.1;  // a magnitude field
  EXPECT_THROW(encodePayload(s), DataError);
  Servo sv;
  sv.angle_rad = nan;
  EXPECT_THROW(encodePayload(sv), DataError);
}

TEST(Messages, TelemetrySaturatesLikeTheFirmware)
{
  Telemetry t;
  t.gyro_z_rad_s = 10.0;  // beyond int16 at 1e-4 rad/s
  t.pitch_rad = std::numeric_limits<double>::quiet_NaN();
  const Telemetry back = decodeTelemetry(encodePayload(t));
  EXPECT_NEAR(back.gyro_z_rad_s, 32767 * ANGLE_LSB_RAD, 1e-12);
  EXPECT_EQ(back.pitch_rad, 0.0);
}

TEST(Messages, WrongPayloadSizeIsADataError)
{
  EXPECT_THROW(decodeDrive("abc"), DataError);
  EXPECT_THROW(decodeTelemetry(std::string(35, '\0')), DataError);
  EXPECT_THROW(decodeHelloAck(""), DataError);
}

TEST(Messages, NamesForLogs)
{
  EXPECT_EQ(messageName(0x04), "SEGMENT");
  EXPECT_EQ(messageName(0x42), "0x42");
  EXPECT_FALSE(payloadSize(0x42).has_value());
  EXPECT_EQ(nackReasonName(9), "BUSY");
  EXPECT_EQ(nackReasonName(77), "reason 77");
  EXPECT_EQ(faultNames(fault::COLLISION | fault::WATCHDOG), "COLLISION,WATCHDOG");
  EXPECT_EQ(faultNames(0), "");
}
