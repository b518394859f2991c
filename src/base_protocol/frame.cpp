#include "rover_turn_assist/base_protocol/frame.h"

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
std::uint16_t crc16CcittFalse(std::string_view bytes)
{
  std::uint16_t crc = 0xFFFF;
  for (const char c : bytes)
  {
    crc ^= static_cast<std::uint16_t>(static_cast<std::uint8_t>(c)) << 8;
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021) : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

std::string encodeFrame(std::uint8_t id, std::uint8_t seq, std::string_view payload)
{
  if (payload.size() > MAX_PAYLOAD)
    throw DataError("C167 frame: payload of " + std::to_string(payload.size()) + " bytes exceeds " +
                    std::to_string(MAX_PAYLOAD));
  std::string out;
  out.reserve(FRAME_OVERHEAD + payload.size());
  out.push_back(static_cast<char>(SYNC0));
  out.push_back(static_cast<char>(SYNC1));
  out.push_back(static_cast<char>(payload.size()));
  out.push_back(static_cast<char>(id));
  out.push_back(static_cast<char>(seq));
  out.append(payload);
  const std::uint16_t crc = crc16CcittFalse(std::string_view(out).substr(2));
  out.push_back(static_cast<char>(crc >> 8));
  out.push_back(static_cast<char>(crc & 0xFF));
  return out;
}

void FrameParser::feed(std::string_view bytes) { buffer_.append(bytes); }

void FrameParser::reset() { buffer_.clear(); }

std::optional<ParseResult> FrameParser::next()
{
  // Erasing from the front is fine: the buffer never holds much more than one frame.
  while (true)
  {
    std::size_t start = 0;
    while (start < buffer_.size() && static_cast<std::uint8_t>(buffer_[start]) != SYNC0)
      ++start;
    if (start + 1 < buffer_.size() && static_cast<std::uint8_t>(buffer_[start + 1]) != SYNC1)
    {
      // A lone SYNC0 is garbage too; the byte after it may begin the real sync.
      garbage_bytes_ += start + 1;
      buffer_.erase(0, start + 1);
      continue;
    }
    garbage_bytes_ += start;
    buffer_.erase(0, start);
    if (buffer_.size() < 3)
      return std::nullopt;
    const std::size_t len = static_cast<std::uint8_t>(buffer_[2]);
    if (len > MAX_PAYLOAD)
    {
      ParseResult bad;
      bad.fault = FrameFault::BAD_LENGTH;
      if (buffer_.size() >= 5)
      {
        bad.frame.id = static_cast<std::uint8_t>(buffer_[3]);
        bad.frame.seq = static_cast<std::uint8_t>(buffer_[4]);
      }
      buffer_.erase(0, 1);
      return bad;
    }
    if (buffer_.size() < FRAME_OVERHEAD + len)
      return std::nullopt;
    const std::string_view body = std::string_view(buffer_).substr(2, 3 + len);
    const std::uint16_t crc = static_cast<std::uint16_t>((static_cast<std::uint8_t>(buffer_[5 + len]) << 8) |
                                                         static_cast<std::uint8_t>(buffer_[6 + len]));
    ParseResult result;
    result.frame.id = static_cast<std::uint8_t>(buffer_[3]);
    result.frame.seq = static_cast<std::uint8_t>(buffer_[4]);
    if (crc16CcittFalse(body) != crc)
    {
      // Resynchronise one byte later: a real frame may start inside the rejected bytes.
      result.fault = FrameFault::BAD_CRC;
      buffer_.erase(0, 1);
      return result;
    }
    result.valid = true;
    result.frame.payload = buffer_.substr(5, len);
    buffer_.erase(0, FRAME_OVERHEAD + len);
    return result;
  }
}
}  // namespace rover_turn_assist::base_protocol
