#pragma once
/// @file A first-in first-out queue that releases each item a fixed time after it arrived.
/// ROS-free: time is supplied by the caller as seconds on any monotonic clock.
#include <cmath>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::teleop
{
/// Holds items for a constant one-way delay. Because the delay is the same for every item,
/// arrival order is release order and a deque suffices (no priority queue).
template <typename T>
class DelayQueue
{
public:
  /// @param delay_s one-way delay [s], finite and >= 0.
  /// @param max_items capacity (>= 1); when full the oldest item is dropped and counted, so a
  ///        long delay with a busy topic cannot exhaust memory.
  /// @throw ConfigError if delay_s is negative or not finite, or max_items is 0.
  DelayQueue(double delay_s, std::size_t max_items) : delay_s_(delay_s), max_items_(max_items)
  {
    if (!std::isfinite(delay_s) || delay_s < 0.0)
      throw ConfigError("delay_s must be finite and >= 0, got " + std::to_string(delay_s));
    if (max_items == 0)
      throw ConfigError("max_items must be >= 1");
  }

  /// Store an item that arrived at now_s [s].
  void push(double now_s, T item)
  {
    if (items_.size() >= max_items_)
    {
      items_.pop_front();
      ++dropped_;
    }
    items_.emplace_back(now_s + delay_s_, std::move(item));
  }

  /// @return every item whose release time (arrival + delay) is <= now_s, oldest first.
  std::vector<T> popDue(double now_s)
  {
    std::vector<T> due;
    while (!items_.empty() && items_.front().first <= now_s)
    {
      due.push_back(std::move(items_.front().second));
      items_.pop_front();
    }
    return due;
  }

  /// @return the release time [s] of the oldest item, if any.
  std::optional<double> nextReleaseS() const
  {
    if (items_.empty())
      return std::nullopt;
    return items_.front().first;
  }

  std::size_t size() const { return items_.size(); }
  /// Items discarded because the queue was full.
  std::size_t dropped() const { return dropped_; }
  double delayS() const { return delay_s_; }

private:
  double delay_s_;
  std::size_t max_items_;
  std::size_t dropped_ = 0;
  std::deque<std::pair<double, T>> items_;
};
}  // namespace rover_turn_assist::teleop
