#pragma once
// Test helper: bounded wait on a condition over data that subscriber callbacks fill under a mutex.
#include <ros/ros.h>

#include <mutex>

namespace rover_turn_assist::test
{
/// @return true if pred() (called with mutex held) became true within timeout_s of wall time.
template <typename Pred>
bool waitFor(std::mutex& mutex, double timeout_s, Pred pred)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::WallTime::now() < end && ros::ok())
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (pred())
        return true;
    }
    ros::WallDuration(0.02).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  return pred();
}
}  // namespace rover_turn_assist::test
