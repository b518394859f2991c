#pragma once
/// @file Transport interface shared by the URG-04LX driver and the C167 bridge.
#include <cstddef>
#include <string>
#include <string_view>

namespace rover_turn_assist::common
{
/// A bidirectional byte stream (serial port, pseudo-terminal, in-memory fake).
class ByteStream
{
public:
  virtual ~ByteStream() = default;
  /// Write all bytes. @throw IoError if the stream is closed or the OS refuses.
  virtual void write(std::string_view bytes) = 0;
  /// Read up to max bytes, waiting at most timeout_s for the first one.
  /// @return the number of bytes read; 0 on timeout. @throw IoError on hang-up (unplugged) or error.
  virtual std::size_t read(char* dst, std::size_t max, double timeout_s) = 0;
  /// Discard everything buffered in both directions.
  virtual void flush() = 0;
  /// A human-readable name for messages (the device path).
  virtual std::string name() const = 0;
};
}  // namespace rover_turn_assist::common
