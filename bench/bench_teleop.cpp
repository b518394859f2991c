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
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "rover_turn_assist/planning/map_io.h"
#include "rover_turn_assist/ros_io/geometry.h"
#include "rover_turn_assist/ros_io/occupancy_grid.h"

#include "bench_ros.h"
#include "bench_stats.h"

namespace
{
constexpr int REPEATS = 10;  // per goal
constexpr double PREVIEW_TIMEOUT_S = 30.0;

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double x, double y,
                                          double yaw)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.rotation = rover_turn_assist::ros_io::yawToQuaternionMsg(yaw);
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

  namespace rb = rover_turn_assist::bench;
  const rb::OwnLaunch launch(std::string(RTA_SOURCE_DIR) + "/bench/bench_teleop.launch",
                             "/tmp/bench_teleop_roslaunch.log");
  if (!launch.started())
    return 1;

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
    grid_pub.publish(rover_turn_assist::ros_io::toMsg(grid, ros::Time::now()));
    tf2_ros::StaticTransformBroadcaster tf;
    // The rover where rover_sim starts it in corridor_turn, facing the closed end.
    tf.sendTransform({transform("map", "odom", 0.0, 0.0, 0.0), transform("odom", "base_link", 1.0, 0.0, 0.0)});

    rb::GoalTimer timer(nh);
    timer.waitConnected(60.0);
    deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    while (!ros::service::exists("plan_holonomic", false) && ros::WallTime::now() < deadline)
      ros::WallDuration(0.1).sleep();

    // Warm-up, not timed: the customiser must have the map (a goal before it is refused).
    const auto goal_msg = [](const Goal& g) {
      return rb::goalMessage("map", g.x_m, g.y_m, g.yaw_rad, ros::Time::now());
    };
    deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    for (std::optional<rb::GoalTimer::Answer> a; !(a && a->preview) && ros::WallTime::now() < deadline;)
      a = timer.time(goal_msg({"warm-up", 1.5, 0.0, 0.0}), 1.0);

    const std::vector<Goal> goals{{"turn around 1 m ahead", 2.0, 0.0, M_PI},
                                  {"straight 1.2 m", 2.2, 0.0, 0.0},
                                  {"0.3 m to the left, 0.8 m ahead", 1.8, 0.3, 0.0}};
    // The corridor is 1.3 m wide about y = 0: these goals put the rover into its wall.
    const std::vector<Goal> refused{{"goal in the corridor wall", 2.0, 0.75, 0.0}};
    nlohmann::json results = nlohmann::json::array();
    using Want = rb::GoalTimer::Want;
    for (const Goal& g : goals)
    {
      const auto t = timer.timeRepeated([&] { return goal_msg(g); }, REPEATS, Want::PREVIEW, PREVIEW_TIMEOUT_S);
      results.push_back(rb::entry("goal -> preview: " + g.name, "ms", t.latency_ms,
                                  "customiser's own planning time of the same previews (metrics.planning_time_s)",
                                  rb::stats(t.own_ms).median, "",
                                  "corridor_turn map (0.05 m cells), method auto (" + t.what + "), " +
                                      std::to_string(t.latency_ms.size()) + " previews, " + std::to_string(t.lost) +
                                      " lost; includes the plan_holonomic call and both messages"));
      if (t.latency_ms.empty())
        rc = 1;
    }
    for (const Goal& g : refused)
    {
      const auto t = timer.timeRepeated([&] { return goal_msg(g); }, REPEATS, Want::REFUSAL, PREVIEW_TIMEOUT_S);
      results.push_back(rb::entry("goal -> refusal: " + g.name, "ms", t.latency_ms,
                                  "the refusal's own planning_time_s (goal arrival to answer in the customiser)",
                                  rb::stats(t.own_ms).median, "",
                                  "corridor_turn map, method auto, " + t.what + ", " +
                                      std::to_string(t.latency_ms.size()) + " refusals, " + std::to_string(t.lost) +
                                      " lost; includes the plan_holonomic call, the markers and both messages"));
      if (t.latency_ms.empty())
        rc = 1;
    }
    if (!rb::writeResults("teleop", results, cli->output))
      rc = 1;
    spinner.stop();
    ros::shutdown();
  }
  return rc;
}
