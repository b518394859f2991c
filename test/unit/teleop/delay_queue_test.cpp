#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/teleop/delay_queue.h"

using rover_turn_assist::ConfigError;
using rover_turn_assist::teleop::DelayQueue;

TEST(DelayQueue, ReleasesNothingBeforeTheDelay)
{
  DelayQueue<int> queue(2.0, 100);
  queue.push(10.0, 1);
  EXPECT_TRUE(queue.popDue(11.999).empty());
  EXPECT_EQ(queue.size(), 1u);
  ASSERT_TRUE(queue.nextReleaseS().has_value());
  EXPECT_DOUBLE_EQ(*queue.nextReleaseS(), 12.0);
}

TEST(DelayQueue, ReleasesInArrivalOrder)
{
  DelayQueue<std::string> queue(1.5, 100);
  queue.push(0.0, "a");
  queue.push(0.5, "b");
  queue.push(1.0, "c");
  const auto first = queue.popDue(2.0);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0], "a");
  EXPECT_EQ(first[1], "b");
  const auto second = queue.popDue(10.0);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0], "c");
  EXPECT_FALSE(queue.nextReleaseS().has_value());
}

TEST(DelayQueue, ZeroDelayReleasesAtOnce)
{
  DelayQueue<int> queue(0.0, 10);
  queue.push(3.0, 7);
  const auto due = queue.popDue(3.0);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0], 7);
}

TEST(DelayQueue, FullQueueDropsTheOldestAndCountsIt)
{
  DelayQueue<int> queue(5.0, 2);
  queue.push(0.0, 1);
  queue.push(0.1, 2);
  queue.push(0.2, 3);
  EXPECT_EQ(queue.dropped(), 1u);
  const auto due = queue.popDue(100.0);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_EQ(due[0], 2);
  EXPECT_EQ(due[1], 3);
}

TEST(DelayQueue, RejectsBadConfiguration)
{
  EXPECT_THROW(DelayQueue<int>(-0.1, 10), ConfigError);
  EXPECT_THROW(DelayQueue<int>(std::numeric_limits<double>::quiet_NaN(), 10), ConfigError);
  EXPECT_THROW(DelayQueue<int>(std::numeric_limits<double>::infinity(), 10), ConfigError);
  EXPECT_THROW(DelayQueue<int>(1.0, 0), ConfigError);
}
