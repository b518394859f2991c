#pragma once
/// @file C167 messages (docs/c167_protocol.md sections 3-4). Structs carry SI units; the payload
/// codecs quantise to the wire units (mm, mm/s, 1e-4 rad, mV).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rover_turn_assist/base_protocol/frame.h"

namespace rover_turn_assist::base_protocol
{
constexpr std::uint8_t PROTOCOL_MAJOR = 1;
constexpr std::uint8_t PROTOCOL_MINOR = 0;

/// Message ids; host -> C167 below 0x80, C167 -> host from 0x80.
enum class MessageId : std::uint8_t
{
  HELLO = 0x01,
  HEARTBEAT = 0x02,
  DRIVE = 0x03,
  SEGMENT = 0x04,
  ABORT = 0x05,
  SERVO = 0x06,
  CLEAR_FAULTS = 0x07,
  ACK = 0x80,
  HELLO_ACK = 0x81,
  NACK = 0x8F,
  TELEMETRY = 0x90,
};

/// NACK reason codes (protocol section 4).
enum class NackReason : std::uint8_t
{
  BAD_CRC = 1,
  BAD_LENGTH = 2,
  UNKNOWN_ID = 3,
  OUT_OF_RANGE = 4,
  QUEUE_FULL = 5,
  FAULT_LATCHED = 6,
  NOT_CONNECTED = 7,
  VERSION = 8,
  BUSY = 9,
};

/// Telemetry fault flag bits.
namespace fault
{
constexpr std::uint16_t COLLISION = 1u << 0;        ///< latched until CLEAR_FAULTS
constexpr std::uint16_t WATCHDOG = 1u << 1;         ///< latched until CLEAR_FAULTS
constexpr std::uint16_t LOW_BATTERY = 1u << 2;      ///< live
constexpr std::uint16_t SEGMENT_ABORTED = 1u << 3;  ///< latched until the next accepted SEGMENT
}  // namespace fault

/// Telemetry status flag bits.
namespace status
{
constexpr std::uint8_t MOVING = 1u << 0;
constexpr std::uint8_t SEGMENT_ACTIVE = 1u << 1;
constexpr std::uint8_t SERVO_MOVING = 1u << 2;
constexpr std::uint8_t DRIVE_MODE = 1u << 3;
}  // namespace status

/// Wire resolution of angles [rad per count] and angular rates [rad/s per count].
constexpr double ANGLE_LSB_RAD = 1e-4;

/// Payload size of a message id, or std::nullopt for an unknown id.
std::optional<std::size_t> payloadSize(std::uint8_t id);
/// Text name of a message id ("DRIVE"), "0x..." for unknown ids.
std::string messageName(std::uint8_t id);
/// Text name of a NACK reason ("OUT_OF_RANGE"), "reason N" for unknown codes.
std::string nackReasonName(std::uint8_t reason);
/// Comma-separated names of the set fault bits ("COLLISION,WATCHDOG"); empty if none.
std::string faultNames(std::uint16_t faults);

/// Open a session. Reply: HelloAck or NACK VERSION.
struct Hello
{
  static constexpr MessageId ID = MessageId::HELLO;
  std::uint8_t major = PROTOCOL_MAJOR;
  std::uint8_t minor = PROTOCOL_MINOR;
};

/// Feeds the watchdog; no reply.
struct Heartbeat
{
  static constexpr MessageId ID = MessageId::HEARTBEAT;
};

/// Direct drive command.
struct Drive
{
  static constexpr MessageId ID = MessageId::DRIVE;
  double speed_mps = 0.0;     ///< signed rear-axle speed [m/s] (wire: mm/s)
  double steering_rad = 0.0;  ///< virtual centre-wheel angle [rad], positive left (wire: 1e-4 rad)
};

/// One queued constant-curvature segment.
struct Segment
{
  static constexpr MessageId ID = MessageId::SEGMENT;
  std::uint16_t segment_id = 1;  ///< 1..65535, chosen by the host
  double distance_m = 0.0;       ///< signed path length of the rear-axle midpoint [m]; < 0 = reverse
  double steering_rad = 0.0;     ///< virtual centre-wheel angle [rad]
  double speed_mps = 0.0;        ///< cruise speed magnitude [m/s], > 0
};

/// Abort segments and drive, stop.
struct Abort
{
  static constexpr MessageId ID = MessageId::ABORT;
};

/// Tilt servo target.
struct Servo
{
  static constexpr MessageId ID = MessageId::SERVO;
  double angle_rad = 0.0;  ///< tilt_joint angle [rad], positive = laser pitched up
};

/// Clear the latched fault flags.
struct ClearFaults
{
  static constexpr MessageId ID = MessageId::CLEAR_FAULTS;
};

/// Positive acknowledgement of a host frame.
struct Ack
{
  static constexpr MessageId ID = MessageId::ACK;
  std::uint8_t acked_id = 0;
  std::uint8_t acked_seq = 0;
};

/// Answer to HELLO: the firmware's constants.
struct HelloAck
{
  static constexpr MessageId ID = MessageId::HELLO_ACK;
  std::uint8_t major = PROTOCOL_MAJOR;
  std::uint8_t minor = PROTOCOL_MINOR;
  double watchdog_s = 0.3;              ///< wire: ms
  double encoder_ticks_per_m = 2000.0;  ///< wire: ticks per km
  std::uint8_t telemetry_rate_hz = 50;
  std::uint8_t queue_capacity = 8;
  std::uint16_t firmware_build = 0;
};

/// Negative acknowledgement: the rejected frame's id/seq and the reason (raw code, see NackReason).
struct Nack
{
  static constexpr MessageId ID = MessageId::NACK;
  std::uint8_t rejected_id = 0;
  std::uint8_t rejected_seq = 0;
  std::uint8_t reason = 0;
};

/// Periodic state report (50 Hz).
struct Telemetry
{
  static constexpr MessageId ID = MessageId::TELEMETRY;
  std::uint32_t time_ms = 0;                    ///< C167 clock
  std::int32_t ticks_left = 0;                  ///< rear-left encoder, cumulative, forward positive
  std::int32_t ticks_right = 0;                 ///< rear-right encoder
  double steering_rad = 0.0;                    ///< steering feedback, virtual centre wheel
  double servo_rad = 0.0;                       ///< tilt servo angle, positive = laser up
  double gyro_z_rad_s = 0.0;                    ///< body yaw rate, counter-clockwise positive
  double pitch_rad = 0.0;                       ///< inclinometer, positive = nose down
  double roll_rad = 0.0;                        ///< inclinometer, positive = left side up
  double battery_v = 0.0;                       ///< wire: mV
  std::uint16_t faults = 0;                     ///< fault:: bits
  std::uint8_t status = 0;                      ///< status:: bits
  std::uint8_t queue_length = 0;                ///< segments waiting (not counting the active one)
  std::uint16_t active_segment_id = 0;          ///< 0 = none
  double active_progress_m = 0.0;               ///< distance driven in the active segment (magnitude; wire: mm)
  std::uint16_t last_completed_segment_id = 0;  ///< 0 = none since HELLO
};

/// @name Payload codecs. encodePayload quantises to the wire units.
/// @throw DataError if a command value is not finite or does not fit its wire field (telemetry
/// values saturate instead, as the firmware does).
///@{
std::string encodePayload(const Hello& m);
std::string encodePayload(const Heartbeat& m);
std::string encodePayload(const Drive& m);
std::string encodePayload(const Segment& m);
std::string encodePayload(const Abort& m);
std::string encodePayload(const Servo& m);
std::string encodePayload(const ClearFaults& m);
std::string encodePayload(const Ack& m);
std::string encodePayload(const HelloAck& m);
std::string encodePayload(const Nack& m);
std::string encodePayload(const Telemetry& m);
///@}

/// @name Payload decoders. @throw DataError if the payload size is not the message's size.
///@{
Hello decodeHello(std::string_view payload);
Drive decodeDrive(std::string_view payload);
Segment decodeSegment(std::string_view payload);
Servo decodeServo(std::string_view payload);
Ack decodeAck(std::string_view payload);
HelloAck decodeHelloAck(std::string_view payload);
Nack decodeNack(std::string_view payload);
Telemetry decodeTelemetry(std::string_view payload);
///@}

/// A whole frame for message m with sequence number seq. @throw DataError as encodePayload.
template <class M>
std::string encodeMessage(const M& m, std::uint8_t seq)
{
  return encodeFrame(static_cast<std::uint8_t>(M::ID), seq, encodePayload(m));
}
}  // namespace rover_turn_assist::base_protocol
