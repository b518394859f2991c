#pragma once
/// @file The ROS graph of an end-to-end benchmark: a master of its own started by roslaunch on a
/// free port (so a benchmark never joins another ROS graph), and goals sent as rviz sends them,
/// timed until the customiser answers.
#include <fcntl.h>
#include <geometry_msgs/PoseStamped.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/ros_io/geometry.h"

extern char** environ;

namespace rover_turn_assist::bench
{
/// A TCP port on the loopback that was free a moment ago; 0 if none.
inline int freePort()
{
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  const bool ok = s >= 0 && ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0;
  if (s >= 0)
    ::close(s);
  return ok ? ntohs(a.sin_port) : 0;
}

/// roslaunch of one launch file with its own master (ROS_MASTER_URI of this process set to it);
/// its output goes to log_path. The destructor stops it with SIGINT, as Ctrl-C would.
class OwnLaunch
{
public:
  OwnLaunch(const std::string& launch_file, const std::string& log_path,
            const std::vector<std::string>& launch_args = {})
  {
    const int port = freePort();
    if (port == 0)
    {
      std::cerr << "no free TCP port for a ROS master\n";
      return;
    }
    const std::string uri = "http://127.0.0.1:" + std::to_string(port);
    ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
    std::vector<std::string> words{"roslaunch", "--screen", "-p", std::to_string(port), launch_file};
    words.insert(words.end(), launch_args.begin(), launch_args.end());
    std::vector<char*> argv;
    for (std::string& w : words)
      argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t quiet;
    posix_spawn_file_actions_init(&quiet);
    posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&quiet, STDOUT_FILENO, STDERR_FILENO);
    if (posix_spawnp(&pid_, "roslaunch", &quiet, nullptr, argv.data(), environ) != 0)
    {
      std::cerr << "cannot start roslaunch\n";
      pid_ = 0;
    }
    posix_spawn_file_actions_destroy(&quiet);
  }
  ~OwnLaunch()
  {
    if (pid_ == 0)
      return;
    ::kill(pid_, SIGINT);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  OwnLaunch(const OwnLaunch&) = delete;
  OwnLaunch& operator=(const OwnLaunch&) = delete;
  bool started() const { return pid_ != 0; }

private:
  pid_t pid_ = 0;
};

/// A goal as rviz's 2D Nav Goal tool sends it.
inline geometry_msgs::PoseStamped goalMessage(const std::string& frame, double x_m, double y_m, double yaw_rad,
                                              const ros::Time& stamp)
{
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = frame;
  goal.header.stamp = stamp;
  goal.pose.position.x = x_m;
  goal.pose.position.y = y_m;
  goal.pose.orientation = ros_io::yawToQuaternionMsg(yaw_rad);
  return goal;
}

/// Publishes goals on /move_base_simple/goal and times each until the customiser's answer
/// (maneuver_preview or maneuver_refusal) arrives. Needs a spinner running.
class GoalTimer
{
public:
  struct Answer
  {
    bool preview = false;
    double latency_ms = 0.0;  ///< goal published -> answer received
    double own_ms = 0.0;      ///< the customiser's own time for it (planning_time_s)
    std::string what;         ///< the preview's method or the refusal's error_name
  };

  explicit GoalTimer(ros::NodeHandle& nh)
  {
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("/move_base_simple/goal", 1);
    preview_sub_ = nh.subscribe<rover_turn_assist::Maneuver>("maneuver_preview", 10, [this](const auto& m) {
      answered({true, 0.0, 1e3 * m->metrics.planning_time_s, m->method});
    });
    refusal_sub_ = nh.subscribe<rover_turn_assist::ManeuverRefusal>("maneuver_refusal", 10, [this](const auto& m) {
      answered({false, 0.0, 1e3 * m->planning_time_s, m->error_name});
    });
  }

  /// @return true once the customiser is connected both ways (within timeout_s).
  bool waitConnected(double timeout_s) const
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (!(goal_pub_.getNumSubscribers() > 0 && preview_sub_.getNumPublishers() > 0 &&
             refusal_sub_.getNumPublishers() > 0))
    {
      if (ros::WallTime::now() > deadline || !ros::ok())
        return false;
      ros::WallDuration(0.1).sleep();
    }
    return true;
  }

  /// @return the answer to this goal, or nothing if none came within timeout_s.
  std::optional<Answer> time(const geometry_msgs::PoseStamped& goal, double timeout_s)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const unsigned before = answers_;
    t0_ = Clock::now();
    goal_pub_.publish(goal);
    if (!cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return answers_ != before; }))
      return std::nullopt;
    return last_;
  }

  enum class Want
  {
    ANY,
    PREVIEW,
    REFUSAL
  };
  struct Times
  {
    std::vector<double> latency_ms, own_ms;    ///< of the answers wanted
    int previews = 0, refusals = 0, lost = 0;  ///< lost: no answer, or not the one wanted
    std::string what;                          ///< of the last answer wanted
  };
  /// Times repeats goals made by make_goal() one after the other.
  template <typename MakeGoal>
  Times timeRepeated(const MakeGoal& make_goal, int repeats, Want want, double timeout_s)
  {
    Times t;
    for (int r = 0; r < repeats; ++r)
    {
      const std::optional<Answer> a = time(make_goal(), timeout_s);
      if (a)
        ++(a->preview ? t.previews : t.refusals);
      if (!a || (want == Want::PREVIEW && !a->preview) || (want == Want::REFUSAL && a->preview))
      {
        ++t.lost;
        continue;
      }
      t.latency_ms.push_back(a->latency_ms);
      t.own_ms.push_back(a->own_ms);
      t.what = a->what;
    }
    return t;
  }

private:
  using Clock = std::chrono::steady_clock;
  void answered(Answer a)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    a.latency_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0_).count();
    last_ = a;
    ++answers_;
    cv_.notify_all();
  }

  ros::Publisher goal_pub_;
  ros::Subscriber preview_sub_, refusal_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  Clock::time_point t0_ = Clock::now();
  unsigned answers_ = 0;
  Answer last_;
};
}  // namespace rover_turn_assist::bench
