#include "rover_turn_assist/scip/line_framer.h"

#include <algorithm>

namespace rover_turn_assist::scip
{
LineFramer::LineFramer(std::size_t max_line_bytes) : max_line_bytes_(std::max<std::size_t>(max_line_bytes, 1)), ring_(8)
{}

void LineFramer::complete()
{
  if (count_ == ring_.size())
  {
    // Grow, keeping order: rotate so the oldest line is first.
    std::rotate(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(head_), ring_.end());
    head_ = 0;
    ring_.resize(ring_.size() * 2);
  }
  std::string& slot = ring_[(head_ + count_) % ring_.size()];
  slot.swap(partial_);
  partial_.clear();
  ++count_;
}

void LineFramer::feed(std::string_view bytes)
{
  std::size_t pos = 0;
  while (pos < bytes.size())
  {
    const char c = bytes[pos];
    if (c == '\n' || c == '\r')
    {
      const bool crlf = c == '\n' && last_was_cr_;
      last_was_cr_ = c == '\r';
      ++pos;
      if (crlf)
        continue;
      if (discarding_)
        discarding_ = false;
      else
        complete();
      partial_.clear();
      continue;
    }
    last_was_cr_ = false;
    // Copy the run of ordinary bytes up to the next terminator in one go.
    std::size_t end = pos;
    while (end < bytes.size() && bytes[end] != '\n' && bytes[end] != '\r')
      ++end;
    if (!discarding_)
    {
      if (partial_.size() + (end - pos) > max_line_bytes_)
      {
        // Drop the whole over-long line: its tail would otherwise look like a short valid line.
        partial_.clear();
        discarding_ = true;
        ++overflows_;
      }
      else
        partial_.append(bytes.data() + pos, end - pos);
    }
    pos = end;
  }
}

bool LineFramer::pop(std::string& line)
{
  if (count_ == 0)
    return false;
  line.swap(ring_[head_]);
  ring_[head_].clear();
  head_ = (head_ + 1) % ring_.size();
  --count_;
  return true;
}

void LineFramer::pushFront(std::string line)
{
  if (count_ == ring_.size())
  {
    std::rotate(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(head_), ring_.end());
    head_ = 0;
    ring_.resize(ring_.size() * 2);
  }
  head_ = (head_ + ring_.size() - 1) % ring_.size();
  ring_[head_] = std::move(line);
  ++count_;
}

void LineFramer::clear()
{
  for (auto& s : ring_)
    s.clear();
  head_ = 0;
  count_ = 0;
  partial_.clear();
  last_was_cr_ = false;
  discarding_ = false;
}
}  // namespace rover_turn_assist::scip
