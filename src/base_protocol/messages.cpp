#include "rover_turn_assist/base_protocol/messages.h"

#include <cmath>
#include <limits>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
namespace
{
// Little-endian writer/reader for the payload fields.
class Writer
{
public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v)
  {
    u8(static_cast<std::uint8_t>(v & 0xFF));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v)
  {
    u16(static_cast<std::uint16_t>(v & 0xFFFF));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  std::string take() { return std::move(out_); }

private:
  std::string out_;
};

class Reader
{
public:
  Reader(std::string_view in, MessageId id) : in_(in)
  {
    const auto size = payloadSize(static_cast<std::uint8_t>(id));
    if (!size || in.size() != *size)
      throw DataError("C167 " + messageName(static_cast<std::uint8_t>(id)) + ": payload has " +
                      std::to_string(in.size()) + " bytes, expected " + std::to_string(size.value_or(0)));
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(in_[pos_++]); }
  std::uint16_t u16()
  {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (static_cast<std::uint16_t>(u8()) << 8));
  }
  std::uint32_t u32()
  {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }

private:
  std::string_view in_;
  std::size_t pos_ = 0;
};

// Command fields must be representable exactly as asked (a clipped command would move the rover
// somewhere else); telemetry fields saturate like the firmware's fixed-point arithmetic.
template <class Int>
Int quantise(double value, double scale, const char* field, bool saturate)
{
  const double q = std::round(value * scale);
  constexpr double lo = static_cast<double>(std::numeric_limits<Int>::min());
  constexpr double hi = static_cast<double>(std::numeric_limits<Int>::max());
  if (!std::isfinite(q))
  {
    if (saturate && !std::isnan(q))
      return q > 0 ? std::numeric_limits<Int>::max() : std::numeric_limits<Int>::min();
    if (saturate)
      return 0;
    throw DataError(std::string("C167 field '") + field + "' is not finite");
  }
  if (q < lo || q > hi)
  {
    if (!saturate)
      throw DataError(std::string("C167 field '") + field + "' = " + std::to_string(value) +
                      " does not fit its wire range");
    return q < lo ? std::numeric_limits<Int>::min() : std::numeric_limits<Int>::max();
  }
  return static_cast<Int>(q);
}

constexpr double ANGLE_SCALE = 1.0 / ANGLE_LSB_RAD;
}  // namespace

std::optional<std::size_t> payloadSize(std::uint8_t id)
{
  switch (static_cast<MessageId>(id))
  {
    case MessageId::HELLO: return 2;
    case MessageId::HEARTBEAT: return 0;
    case MessageId::DRIVE: return 4;
    case MessageId::SEGMENT: return 10;
    case MessageId::ABORT: return 0;
    case MessageId::SERVO: return 2;
    case MessageId::CLEAR_FAULTS: return 0;
    case MessageId::ACK: return 2;
    case MessageId::HELLO_ACK: return 12;
    case MessageId::NACK: return 3;
    case MessageId::TELEMETRY: return 36;
  }
  return std::nullopt;
}

std::string messageName(std::uint8_t id)
{
  switch (static_cast<MessageId>(id))
  {
    case MessageId::HELLO: return "HELLO";
    case MessageId::HEARTBEAT: return "HEARTBEAT";
    case MessageId::DRIVE: return "DRIVE";
    case MessageId::SEGMENT: return "SEGMENT";
    case MessageId::ABORT: return "ABORT";
    case MessageId::SERVO: return "SERVO";
    case MessageId::CLEAR_FAULTS: return "CLEAR_FAULTS";
    case MessageId::ACK: return "ACK";
    case MessageId::HELLO_ACK: return "HELLO_ACK";
    case MessageId::NACK: return "NACK";
    case MessageId::TELEMETRY: return "TELEMETRY";
  }
  static const char* hex = "0123456789ABCDEF";
  return std::string("0x") + hex[id >> 4] + hex[id & 0xF];
}

std::string nackReasonName(std::uint8_t reason)
{
  switch (static_cast<NackReason>(reason))
  {
    case NackReason::BAD_CRC: return "BAD_CRC";
    case NackReason::BAD_LENGTH: return "BAD_LENGTH";
    case NackReason::UNKNOWN_ID: return "UNKNOWN_ID";
    case NackReason::OUT_OF_RANGE: return "OUT_OF_RANGE";
    case NackReason::QUEUE_FULL: return "QUEUE_FULL";
    case NackReason::FAULT_LATCHED: return "FAULT_LATCHED";
    case NackReason::NOT_CONNECTED: return "NOT_CONNECTED";
    case NackReason::VERSION: return "VERSION";
    case NackReason::BUSY: return "BUSY";
  }
  return "reason " + std::to_string(reason);
}

std::string faultNames(std::uint16_t faults)
{
  std::string out;
  const auto add = [&](std::uint16_t bit, const char* name) {
    if (faults & bit)
      out += (out.empty() ? "" : ",") + std::string(name);
  };
  add(fault::COLLISION, "COLLISION");
  add(fault::WATCHDOG, "WATCHDOG");
  add(fault::LOW_BATTERY, "LOW_BATTERY");
  add(fault::SEGMENT_ABORTED, "SEGMENT_ABORTED");
  return out;
}

std::string encodePayload(const Hello& m)
{
  Writer w;
  w.u8(m.major);
  w.u8(m.minor);
  return w.take();
}

std::string encodePayload(const Heartbeat&) { return {}; }
std::string encodePayload(const Abort&) { return {}; }
std::string encodePayload(const ClearFaults&) { return {}; }

std::string encodePayload(const Drive& m)
{
  Writer w;
  w.i16(quantise<std::int16_t>(m.speed_mps, 1000.0, "speed_mps", false));
  w.i16(quantise<std::int16_t>(m.steering_rad, ANGLE_SCALE, "steering_rad", false));
  return w.take();
}

std::string encodePayload(const Segment& m)
{
  Writer w;
  w.u16(m.segment_id);
  w.i32(quantise<std::int32_t>(m.distance_m, 1000.0, "distance_m", false));
  w.i16(quantise<std::int16_t>(m.steering_rad, ANGLE_SCALE, "steering_rad", false));
  w.u16(quantise<std::uint16_t>(m.speed_mps, 1000.0, "speed_mps", false));
  return w.take();
}

std::string encodePayload(const Servo& m)
{
  Writer w;
  w.i16(quantise<std::int16_t>(m.angle_rad, ANGLE_SCALE, "angle_rad", false));
  return w.take();
}

std::string encodePayload(const Ack& m)
{
  Writer w;
  w.u8(m.acked_id);
  w.u8(m.acked_seq);
  return w.take();
}

std::string encodePayload(const HelloAck& m)
{
  Writer w;
  w.u8(m.major);
  w.u8(m.minor);
  w.u16(quantise<std::uint16_t>(m.watchdog_s, 1000.0, "watchdog_s", false));
  w.u32(quantise<std::uint32_t>(m.encoder_ticks_per_m, 1000.0, "encoder_ticks_per_m", false));
  w.u8(m.telemetry_rate_hz);
  w.u8(m.queue_capacity);
  w.u16(m.firmware_build);
  return w.take();
}

std::string encodePayload(const Nack& m)
{
  Writer w;
  w.u8(m.rejected_id);
  w.u8(m.rejected_seq);
  w.u8(m.reason);
  return w.take();
}

std::string encodePayload(const Telemetry& m)
{
  Writer w;
  w.u32(m.time_ms);
  w.i32(m.ticks_left);
  w.i32(m.ticks_right);
  w.i16(quantise<std::int16_t>(m.steering_rad, ANGLE_SCALE, "steering_rad", true));
  w.i16(quantise<std::int16_t>(m.servo_rad, ANGLE_SCALE, "servo_rad", true));
  w.i16(quantise<std::int16_t>(m.gyro_z_rad_s, ANGLE_SCALE, "gyro_z_rad_s", true));
  w.i16(quantise<std::int16_t>(m.pitch_rad, ANGLE_SCALE, "pitch_rad", true));
  w.i16(quantise<std::int16_t>(m.roll_rad, ANGLE_SCALE, "roll_rad", true));
  w.u16(quantise<std::uint16_t>(m.battery_v, 1000.0, "battery_v", true));
  w.u16(m.faults);
  w.u8(m.status);
  w.u8(m.queue_length);
  w.u16(m.active_segment_id);
  w.u32(quantise<std::uint32_t>(m.active_progress_m, 1000.0, "active_progress_m", true));
  w.u16(m.last_completed_segment_id);
  return w.take();
}

Hello decodeHello(std::string_view payload)
{
  Reader r(payload, MessageId::HELLO);
  Hello m;
  m.major = r.u8();
  m.minor = r.u8();
  return m;
}

Drive decodeDrive(std::string_view payload)
{
  Reader r(payload, MessageId::DRIVE);
  Drive m;
  m.speed_mps = r.i16() / 1000.0;
  m.steering_rad = r.i16() * ANGLE_LSB_RAD;
  return m;
}

Segment decodeSegment(std::string_view payload)
{
  Reader r(payload, MessageId::SEGMENT);
  Segment m;
  m.segment_id = r.u16();
  m.distance_m = r.i32() / 1000.0;
  m.steering_rad = r.i16() * ANGLE_LSB_RAD;
  m.speed_mps = r.u16() / 1000.0;
  return m;
}

Servo decodeServo(std::string_view payload)
{
  Reader r(payload, MessageId::SERVO);
  Servo m;
  m.angle_rad = r.i16() * ANGLE_LSB_RAD;
  return m;
}

Ack decodeAck(std::string_view payload)
{
  Reader r(payload, MessageId::ACK);
  Ack m;
  m.acked_id = r.u8();
  m.acked_seq = r.u8();
  return m;
}

HelloAck decodeHelloAck(std::string_view payload)
{
  Reader r(payload, MessageId::HELLO_ACK);
  HelloAck m;
  m.major = r.u8();
  m.minor = r.u8();
  m.watchdog_s = r.u16() / 1000.0;
  m.encoder_ticks_per_m = r.u32() / 1000.0;
  m.telemetry_rate_hz = r.u8();
  m.queue_capacity = r.u8();
  m.firmware_build = r.u16();
  return m;
}

Nack decodeNack(std::string_view payload)
{
  Reader r(payload, MessageId::NACK);
  Nack m;
  m.rejected_id = r.u8();
  m.rejected_seq = r.u8();
  m.reason = r.u8();
  return m;
}

Telemetry decodeTelemetry(std::string_view payload)
{
  Reader r(payload, MessageId::TELEMETRY);
  Telemetry m;
  m.time_ms = r.u32();
  m.ticks_left = r.i32();
  m.ticks_right = r.i32();
  m.steering_rad = r.i16() * ANGLE_LSB_RAD;
  m.servo_rad = r.i16() * ANGLE_LSB_RAD;
  m.gyro_z_rad_s = r.i16() * ANGLE_LSB_RAD;
  m.pitch_rad = r.i16() * ANGLE_LSB_RAD;
  m.roll_rad = r.i16() * ANGLE_LSB_RAD;
  m.battery_v = r.u16() / 1000.0;
  m.faults = r.u16();
  m.status = r.u8();
  m.queue_length = r.u8();
  m.active_segment_id = r.u16();
  m.active_progress_m = r.u32() / 1000.0;
  m.last_completed_segment_id = r.u16();
  return m;
}
}  // namespace rover_turn_assist::base_protocol
