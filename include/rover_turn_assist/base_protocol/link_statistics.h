#pragma once
/// @file Counters of the C167 link over a bridge's lifetime (its diagnostics): every session's
/// frame counters added up, connects and link losses.
#include <cstdint>

#include "rover_turn_assist/base_protocol/device.h"

namespace rover_turn_assist::base_protocol
{
/// a + b, counter by counter.
LinkStats operator+(const LinkStats& a, const LinkStats& b);

class LinkStatistics
{
public:
  /// A session started (handshake done).
  void connected() { ++connects_; }
  /// The current session's counters so far (C167Device::stats()).
  void update(const LinkStats& session) { session_ = session; }
  /// The session ended with these counters (its device is gone).
  void lost(const LinkStats& session);

  /// Closed sessions plus the current one.
  LinkStats total() const { return closed_ + session_; }
  std::uint64_t connects() const { return connects_; }
  std::uint64_t losses() const { return losses_; }

private:
  LinkStats closed_;
  LinkStats session_;
  std::uint64_t connects_ = 0;
  std::uint64_t losses_ = 0;
};
}  // namespace rover_turn_assist::base_protocol
