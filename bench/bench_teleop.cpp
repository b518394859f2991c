// bench_teleop --output FILE.json: end-to-end goal -> preview latency. Starts its own ROS master
// with the planner and the customiser (bench/bench_teleop.launch), publishes rover_sim's
// corridor_turn as the traversability grid and the rover's pose, sends goals on
// /move_base_simple/goal as rviz does and times each until its maneuver_preview arrives. Anchor:
// the customiser's own planning time for that preview (metrics.planning_time_s), so the ratio is
// what the holonomic service call, the messages and the scheduling add. Goals the customiser
// refuses are timed the same way until their maneuver_refusal, against the refusal's own
// planning_time_s (goal arrival to answer inside the customiser).
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <netinet/in.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <unistd.h>

#include <fcntl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/nodes/elevation_mapper_node.h"
#include "rover_turn_assist/planning/map_io.h"

#include "bench_stats.h"

extern char** environ;

namespace
{
using Clock = std::chrono::steady_clock;
constexpr int REPEATS = 10;  // per goal
constexpr double PREVIEW_TIMEOUT_S = 30.0;

int freePort()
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

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double x, double y,
                                          double yaw)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

struct Goal
{
  std::string name;
  double x_m, y_m, yaw_rad;
};
}  // namespace

int main(int argc, char** argv)
{
  const auto cli = rover_turn_assist::bench::parseArgs(argc, argv, "teleop");
  if (!cli)
    return 2;

  // A master of our own, so the benchmark never joins another ROS graph.
  const int port = freePort();
  if (port == 0)
  {
    std::cerr << "bench_teleop: no free TCP port for a ROS master\n";
    return 1;
  }
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
  const std::string launch = std::string(RTA_SOURCE_DIR) + "/bench/bench_teleop.launch";
  const std::string port_s = std::to_string(port);
  std::vector<char*> args{const_cast<char*>("roslaunch"), const_cast<char*>("--screen"), const_cast<char*>("-p"),
                          const_cast<char*>(port_s.c_str()), const_cast<char*>(launch.c_str()), nullptr};
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/tmp/bench_teleop_roslaunch.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&quiet, STDOUT_FILENO, STDERR_FILENO);
  pid_t launch_pid = 0;
  if (posix_spawnp(&launch_pid, "roslaunch", &quiet, nullptr, args.data(), environ) != 0)
  {
    std::cerr << "bench_teleop: cannot start roslaunch\n";
    return 1;
  }
  posix_spawn_file_actions_destroy(&quiet);
  const auto stop_launch = [launch_pid] {
    ::kill(launch_pid, SIGINT);
    int status = 0;
    ::waitpid(launch_pid, &status, 0);
  };

  int rc = 0;
  {
    ros::init(argc, argv, "bench_teleop", ros::init_options::NoSigintHandler);
    ros::NodeHandle nh;
    ros::AsyncSpinner spinner(1);
    spinner.start();
    ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    while (!ros::master::check() && ros::WallTime::now() < deadline)
      ros::WallDuration(0.1).sleep();

    const auto grid = rover_turn_assist::planning::loadMapServerMap(std::string(RTA_SOURCE_DIR) +
                                                                    "/test/data/maneuvers/corridor_turn.yaml");
    auto grid_pub = nh.advertise<nav_msgs::OccupancyGrid>("traversability", 1, true);
    grid_pub.publish(rover_turn_assist::nodes::toMessage(grid, ros::Time::now()));
    tf2_ros::StaticTransformBroadcaster tf;
    // The rover where rover_sim starts it in corridor_turn, facing the closed end.
    tf.sendTransform({transform("map", "odom", 0.0, 0.0, 0.0), transform("odom", "base_link", 1.0, 0.0, 0.0)});

    std::mutex mutex;
    rover_turn_assist::Maneuver last;
    std::atomic<unsigned> previews{0};
    auto preview_sub = nh.subscribe<rover_turn_assist::Maneuver>(
        "maneuver_preview", 10, [&](const rover_turn_assist::ManeuverConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          last = *m;
          ++previews;
        });
    rover_turn_assist::ManeuverRefusal last_refusal;
    std::atomic<unsigned> refusals{0};
    auto refusal_sub = nh.subscribe<rover_turn_assist::ManeuverRefusal>(
        "maneuver_refusal", 10, [&](const rover_turn_assist::ManeuverRefusalConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          last_refusal = *m;
          ++refusals;
        });
    auto goal_pub = nh.advertise<geometry_msgs::PoseStamped>("/move_base_simple/goal", 1);
    deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    while ((goal_pub.getNumSubscribers() == 0 || preview_sub.getNumPublishers() == 0 ||
            !ros::service::exists("plan_holonomic", false)) &&
           ros::WallTime::now() < deadline)
      ros::WallDuration(0.1).sleep();

    // Warm-up, not timed: the customiser must have the map (a goal before it is refused).
    const auto goal_msg = [](const Goal& g) {
      geometry_msgs::PoseStamped goal;
      goal.header.frame_id = "map";
      goal.header.stamp = ros::Time::now();
      goal.pose.position.x = g.x_m;
      goal.pose.position.y = g.y_m;
      goal.pose.orientation = transform("map", "goal", g.x_m, g.y_m, g.yaw_rad).transform.rotation;
      return goal;
    };
    deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    while (previews == 0 && ros::WallTime::now() < deadline)
    {
      goal_pub.publish(goal_msg({"warm-up", 1.5, 0.0, 0.0}));
      ros::WallDuration(1.0).sleep();
    }

    const std::vector<Goal> goals{{"turn around 1 m ahead", 2.0, 0.0, M_PI},
                                  {"straight 1.2 m", 2.2, 0.0, 0.0},
                                  {"0.3 m to the left, 0.8 m ahead", 1.8, 0.3, 0.0}};
    // The corridor is 1.3 m wide about y = 0: these goals put the rover into its wall.
    const std::vector<Goal> refused{{"goal in the corridor wall", 2.0, 0.75, 0.0}};
    namespace rb = rover_turn_assist::bench;
    nlohmann::json results = nlohmann::json::array();
    // Times REPEATS goals until counter moves; the anchor is what answer_time_ms reads then.
    const auto timeAnswers = [&](const Goal& g, const std::atomic<unsigned>& counter, const auto& answer_time_ms,
                                 std::vector<double>& latency_ms, std::vector<double>& own_ms) {
      int lost = 0;
      for (int r = 0; r < REPEATS; ++r)
      {
        const geometry_msgs::PoseStamped goal = goal_msg(g);
        const unsigned before = counter;
        const auto t0 = Clock::now();
        goal_pub.publish(goal);
        while (counter == before && std::chrono::duration<double>(Clock::now() - t0).count() < PREVIEW_TIMEOUT_S)
          std::this_thread::sleep_for(std::chrono::microseconds(200));
        if (counter == before)
        {
          ++lost;
          continue;
        }
        latency_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        std::lock_guard<std::mutex> lock(mutex);
        own_ms.push_back(answer_time_ms());
      }
      return lost;
    };
    for (const Goal& g : goals)
    {
      std::vector<double> latency_ms, planning_ms;
      const int lost = timeAnswers(g, previews, [&] { return 1e3 * last.metrics.planning_time_s; }, latency_ms,
                                   planning_ms);
      std::string method;
      {
        std::lock_guard<std::mutex> lock(mutex);
        method = last.method;
      }
      results.push_back(rb::entry("goal -> preview: " + g.name, "ms", latency_ms,
                                  "customiser's own planning time of the same previews (metrics.planning_time_s)",
                                  rb::stats(planning_ms).median, "",
                                  "corridor_turn map (0.05 m cells), method auto (" + method + "), " +
                                      std::to_string(latency_ms.size()) + " previews, " + std::to_string(lost) +
                                      " lost; includes the plan_holonomic call and both messages"));
      if (latency_ms.empty())
        rc = 1;
    }
    for (const Goal& g : refused)
    {
      std::vector<double> latency_ms, answer_ms;
      const int lost =
          timeAnswers(g, refusals, [&] { return 1e3 * last_refusal.planning_time_s; }, latency_ms, answer_ms);
      std::string code;
      {
        std::lock_guard<std::mutex> lock(mutex);
        code = last_refusal.error_name;
      }
      results.push_back(rb::entry("goal -> refusal: " + g.name, "ms", latency_ms,
                                  "the refusal's own planning_time_s (goal arrival to answer in the customiser)",
                                  rb::stats(answer_ms).median, "",
                                  "corridor_turn map, method auto, " + code + ", " + std::to_string(latency_ms.size()) +
                                      " refusals, " + std::to_string(lost) +
                                      " lost; includes the plan_holonomic call, the markers and both messages"));
      if (latency_ms.empty())
        rc = 1;
    }
    if (!rb::writeResults("teleop", results, cli->output))
      rc = 1;
    spinner.stop();
    ros::shutdown();
  }
  stop_launch();
  return rc;
}
