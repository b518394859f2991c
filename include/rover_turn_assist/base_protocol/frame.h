#pragma once
/// @file C167 frame layer (docs/c167_protocol.md section 2): CRC, frame encoding, streaming parser.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rover_turn_assist::base_protocol
{
constexpr std::uint8_t SYNC0 = 0xAA;
constexpr std::uint8_t SYNC1 = 0x55;
constexpr std::size_t MAX_PAYLOAD = 64;
constexpr std::size_t FRAME_OVERHEAD = 7;  ///< sync (2) + LEN + ID + SEQ + CRC (2)

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final XOR); "123456789" -> 0x29B1.
std::uint16_t crc16CcittFalse(std::string_view bytes);

/// One decoded frame: id, the sender's sequence number and the raw payload bytes.
struct Frame
{
  std::uint8_t id = 0;
  std::uint8_t seq = 0;
  std::string payload;
};

/// Serialise a frame (sync, LEN, ID, SEQ, payload, CRC big-endian).
/// @throw DataError if the payload is longer than MAX_PAYLOAD.
std::string encodeFrame(std::uint8_t id, std::uint8_t seq, std::string_view payload);

/// Why the parser rejected a frame (values equal the NACK reason codes of the protocol).
enum class FrameFault : std::uint8_t
{
  BAD_CRC = 1,
  BAD_LENGTH = 2,
};

/// Result of FrameParser::next(): a frame, or a rejected frame with the id/seq bytes it carried.
struct ParseResult
{
  bool valid = false;
  Frame frame;                             ///< valid: the frame; invalid: id and seq as received
  FrameFault fault = FrameFault::BAD_CRC;  ///< only when !valid
};

/// Incremental frame parser with resynchronisation (protocol section 2, "Receiver").
/// Not thread-safe. Bytes that do not start a frame are counted as garbage.
class FrameParser
{
public:
  /// Append received bytes to the internal buffer.
  void feed(std::string_view bytes);
  /// Extract the next complete frame or rejected frame; std::nullopt if more bytes are needed.
  std::optional<ParseResult> next();
  /// Drop all buffered bytes (link reset).
  void reset();
  /// Bytes skipped while searching for a sync sequence, since construction.
  std::uint64_t garbageBytes() const { return garbage_bytes_; }
  /// Bytes currently buffered (bounded by one maximal frame plus what was fed since).
  std::size_t buffered() const { return buffer_.size(); }

private:
  std::string buffer_;
  std::uint64_t garbage_bytes_ = 0;
};
}  // namespace rover_turn_assist::base_protocol
