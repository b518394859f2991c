#include "rover_turn_assist/base_protocol/link_statistics.h"

namespace rover_turn_assist::base_protocol
{
LinkStats operator+(const LinkStats& a, const LinkStats& b)
{
  LinkStats s;
  s.frames_ok = a.frames_ok + b.frames_ok;
  s.crc_errors = a.crc_errors + b.crc_errors;
  s.length_errors = a.length_errors + b.length_errors;
  s.unknown_ids = a.unknown_ids + b.unknown_ids;
  s.sequence_gaps = a.sequence_gaps + b.sequence_gaps;
  s.garbage_bytes = a.garbage_bytes + b.garbage_bytes;
  s.nacks = a.nacks + b.nacks;
  s.telemetry_frames = a.telemetry_frames + b.telemetry_frames;
  return s;
}

void LinkStatistics::lost(const LinkStats& session)
{
  closed_ = closed_ + session;
  session_ = LinkStats{};
  ++losses_;
}
}  // namespace rover_turn_assist::base_protocol
