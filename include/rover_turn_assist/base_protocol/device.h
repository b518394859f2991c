#pragma once
/// @file Host side of the C167 link: handshake, commands with ACK/NACK, telemetry decoding.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rover_turn_assist/base_protocol/frame.h"
#include "rover_turn_assist/base_protocol/messages.h"
#include "rover_turn_assist/common/byte_stream.h"

namespace rover_turn_assist::base_protocol
{
/// Link error counters (since the device was opened).
struct LinkStats
{
  std::uint64_t frames_ok = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t length_errors = 0;  ///< LEN too large or wrong for the id, undecodable payload
  std::uint64_t unknown_ids = 0;    ///< valid CRC, id the host does not expect from the C167
  std::uint64_t sequence_gaps = 0;  ///< C167 SEQ not the previous + 1
  std::uint64_t garbage_bytes = 0;  ///< bytes outside any frame
  std::uint64_t nacks = 0;          ///< NACKs received
  std::uint64_t telemetry_frames = 0;
};

/// What poll() collected: telemetry in arrival order and NACKs no request() was waiting for.
struct PollResult
{
  std::vector<Telemetry> telemetry;
  std::vector<Nack> nacks;
};

/// The C167 seen from the host. Owns its stream. Not thread-safe: use it from one thread.
class C167Device
{
public:
  /// Open a session: flush, send HELLO (repeated every 0.25 s) until HELLO_ACK.
  /// @param stream transport (SerialPort, or an in-memory fake in tests); must not be null.
  /// @param timeout_s how long to wait for HELLO_ACK [s].
  /// @throw TimeoutError if no HELLO_ACK arrives, ProtocolError on NACK VERSION or a different major
  /// version, IoError from the stream.
  explicit C167Device(std::unique_ptr<common::ByteStream> stream, double timeout_s = 1.0);
  C167Device(const C167Device&) = delete;
  C167Device& operator=(const C167Device&) = delete;

  /// The firmware's constants from HELLO_ACK.
  const HelloAck& info() const { return info_; }

  /// Send a message without waiting for its reply (HEARTBEAT; commands whose NACK poll() reports).
  /// @return the sequence number used. @throw DataError if a value does not fit, IoError.
  template <class M>
  std::uint8_t send(const M& m)
  {
    return sendFrame(static_cast<std::uint8_t>(M::ID), encodePayload(m));
  }

  /// Send a command and wait for its ACK or NACK; telemetry arriving meanwhile is kept for poll().
  /// @return std::nullopt if ACKed, else the NACK.
  /// @throw TimeoutError if neither arrives within timeout_s [s], DataError, IoError.
  template <class M>
  std::optional<Nack> request(const M& m, double timeout_s)
  {
    const std::uint8_t id = static_cast<std::uint8_t>(M::ID);
    return awaitReply(id, sendFrame(id, encodePayload(m)), timeout_s);
  }

  /// Wait up to timeout_s [s] for input and decode everything that arrived (plus what request()
  /// kept). @throw IoError on hang-up (unplugged).
  PollResult poll(double timeout_s);

  const LinkStats& stats() const { return stats_; }
  /// The transport's name (device path).
  std::string name() const { return stream_->name(); }

private:
  std::uint8_t sendFrame(std::uint8_t id, const std::string& payload);
  std::optional<Nack> awaitReply(std::uint8_t id, std::uint8_t seq, double timeout_s);
  /// Read once (up to timeout_s) and decode into pending_; acks go to acks_.
  void readOnce(double timeout_s);
  void handleFrame(const Frame& frame);

  std::unique_ptr<common::ByteStream> stream_;
  FrameParser parser_;
  HelloAck info_;
  bool have_hello_ack_ = false;
  bool have_rx_seq_ = false;
  std::uint8_t rx_seq_ = 0;
  std::uint8_t tx_seq_ = 0;
  PollResult pending_;
  std::vector<Ack> acks_;
  LinkStats stats_;
};
}  // namespace rover_turn_assist::base_protocol
