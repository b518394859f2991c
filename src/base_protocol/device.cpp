#include "rover_turn_assist/base_protocol/device.h"

#include <algorithm>
#include <chrono>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsUntil(Clock::time_point deadline)
{
  return std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count());
}

constexpr double HELLO_REPEAT_S = 0.25;
}  // namespace

C167Device::C167Device(std::unique_ptr<common::ByteStream> stream, double timeout_s) : stream_(std::move(stream))
{
  if (!stream_)
    throw DeviceError("C167: no transport given");
  // Bytes of a previous session (stale telemetry) would otherwise be parsed as the reply.
  stream_->flush();
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (!have_hello_ack_)
  {
    if (Clock::now() >= deadline)
      throw TimeoutError("C167 on '" + stream_->name() + "': no HELLO_ACK within " + std::to_string(timeout_s) + " s");
    const std::uint8_t seq = send(Hello{});
    const auto repeat =
        std::min(deadline, Clock::now() + std::chrono::milliseconds(static_cast<int>(HELLO_REPEAT_S * 1000)));
    while (!have_hello_ack_ && Clock::now() < repeat)
    {
      readOnce(secondsUntil(repeat));
      for (const Nack& n : pending_.nacks)
        if (n.rejected_seq == seq && n.reason == static_cast<std::uint8_t>(NackReason::VERSION))
          throw ProtocolError("C167 on '" + stream_->name() + "' refuses protocol version " +
                              std::to_string(PROTOCOL_MAJOR) + "." + std::to_string(PROTOCOL_MINOR));
      pending_.nacks.clear();
    }
  }
  if (info_.major != PROTOCOL_MAJOR)
    throw ProtocolError("C167 on '" + stream_->name() + "' speaks protocol version " + std::to_string(info_.major) +
                        ", this host " + std::to_string(PROTOCOL_MAJOR));
  // Telemetry sent before HELLO_ACK belongs to no session of ours.
  pending_ = PollResult{};
  acks_.clear();
}

std::uint8_t C167Device::sendFrame(std::uint8_t id, const std::string& payload)
{
  const std::uint8_t seq = tx_seq_++;
  stream_->write(encodeFrame(id, seq, payload));
  return seq;
}

std::optional<Nack> C167Device::awaitReply(std::uint8_t id, std::uint8_t seq, double timeout_s)
{
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (true)
  {
    for (auto it = acks_.begin(); it != acks_.end(); ++it)
      if (it->acked_id == id && it->acked_seq == seq)
      {
        acks_.erase(it);
        return std::nullopt;
      }
    for (auto it = pending_.nacks.begin(); it != pending_.nacks.end(); ++it)
      if (it->rejected_seq == seq)
      {
        const Nack n = *it;
        pending_.nacks.erase(it);
        return n;
      }
    // Older acks are of frames nobody waits for any more.
    acks_.clear();
    if (Clock::now() >= deadline)
      throw TimeoutError("C167 on '" + stream_->name() + "': no reply to " + messageName(id) + " (seq " +
                         std::to_string(seq) + ") within " + std::to_string(timeout_s) + " s");
    readOnce(secondsUntil(deadline));
  }
}

PollResult C167Device::poll(double timeout_s)
{
  if (pending_.telemetry.empty() && pending_.nacks.empty())
    readOnce(timeout_s);
  else
    readOnce(0.0);
  acks_.clear();
  PollResult out;
  std::swap(out, pending_);
  return out;
}

void C167Device::readOnce(double timeout_s)
{
  char buf[512];
  const std::size_t n = stream_->read(buf, sizeof buf, timeout_s);
  parser_.feed(std::string_view(buf, n));
  while (auto r = parser_.next())
  {
    if (!r->valid)
    {
      (r->fault == FrameFault::BAD_CRC ? stats_.crc_errors : stats_.length_errors)++;
      continue;
    }
    handleFrame(r->frame);
  }
  stats_.garbage_bytes = parser_.garbageBytes();
}

void C167Device::handleFrame(const Frame& frame)
{
  try
  {
    switch (static_cast<MessageId>(frame.id))
    {
      case MessageId::TELEMETRY:
        if (have_hello_ack_)
          pending_.telemetry.push_back(decodeTelemetry(frame.payload));
        ++stats_.telemetry_frames;
        break;
      case MessageId::ACK: acks_.push_back(decodeAck(frame.payload)); break;
      case MessageId::NACK:
        pending_.nacks.push_back(decodeNack(frame.payload));
        ++stats_.nacks;
        break;
      case MessageId::HELLO_ACK:
        info_ = decodeHelloAck(frame.payload);
        have_hello_ack_ = true;
        // The C167's sequence numbering is ours to follow from the handshake on.
        have_rx_seq_ = false;
        break;
      default: ++stats_.unknown_ids; return;
    }
  }
  catch (const DataError&)
  {
    ++stats_.length_errors;
    return;
  }
  ++stats_.frames_ok;
  if (have_rx_seq_ && frame.seq != static_cast<std::uint8_t>(rx_seq_ + 1))
    ++stats_.sequence_gaps;
  have_rx_seq_ = true;
  rx_seq_ = frame.seq;
}
}  // namespace rover_turn_assist::base_protocol
