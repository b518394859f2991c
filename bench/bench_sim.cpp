// bench_sim --output FILE.json: the sweep of issue 16 end to end in rover_sim's flat_floor
// (bench/bench_sim.launch: rover_sim, the drivers, the cloud assembler, the mapper, the planner, the
// customiser, on a master of its own). One sweep per mode and spacing through the sweep action:
// * sweep time (goal sent -> result) against the sensor's physical limit, scans x 0.1 s at 10 Hz;
// * sweep request -> traversability grid of that sweep, against the sweep's own time;
// * known fraction of the traversability cells 0.5-1, 1-2 and 2-3 m from the laser within +-60 deg
//   of the heading, against stop-and-scan at 1 deg (the sweep before issue 16) of the same run;
// * goal -> preview (or refusal) on that sweep's map, against the customiser's own planning time.
#include <actionlib/client/simple_action_client.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2/utils.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include "rover_turn_assist/SweepAction.h"

#include "bench_ros.h"
#include "bench_stats.h"

namespace
{
namespace rb = rover_turn_assist::bench;
using Client = actionlib::SimpleActionClient<rover_turn_assist::SweepAction>;
constexpr double DEG = M_PI / 180.0;
constexpr double SCAN_PERIOD_S = 0.1;  // URG-04LX at 600 rpm
constexpr int GOAL_REPEATS = 5;
constexpr double BAND_LO_M[3] = {0.5, 1.0, 2.0}, BAND_HI_M[3] = {1.0, 2.0, 3.0};
constexpr double BAND_HALF_ANGLE_RAD = 60 * DEG;

struct Mode
{
  std::string label, mode;
  double spacing_rad;
  std::string time_target, coverage_target;
};

struct Run
{
  double sweep_s = 0.0, to_map_s = 0.0;
  unsigned scans = 0;
  double known[3] = {0, 0, 0};
  rb::GoalTimer::Times goals;
};

/// Known (not -1) fraction of the cells per distance band from the laser, within the half angle
/// of the heading.
void knownFractions(const nav_msgs::OccupancyGrid& g, double laser_x, double laser_y, double heading, double out[3])
{
  int known[3] = {0, 0, 0}, total[3] = {0, 0, 0};
  const double res = g.info.resolution, yaw = tf2::getYaw(g.info.origin.orientation);
  for (unsigned cy = 0; cy < g.info.height; ++cy)
    for (unsigned cx = 0; cx < g.info.width; ++cx)
    {
      const double u = (cx + 0.5) * res, v = (cy + 0.5) * res;
      const double dx = g.info.origin.position.x + std::cos(yaw) * u - std::sin(yaw) * v - laser_x;
      const double dy = g.info.origin.position.y + std::sin(yaw) * u + std::cos(yaw) * v - laser_y;
      if (std::fabs(std::remainder(std::atan2(dy, dx) - heading, 2 * M_PI)) > BAND_HALF_ANGLE_RAD)
        continue;
      const double d = std::hypot(dx, dy);
      for (int b = 0; b < 3; ++b)
        if (d >= BAND_LO_M[b] && d < BAND_HI_M[b])
        {
          ++total[b];
          known[b] += g.data[cy * g.info.width + cx] != -1;
        }
    }
  for (int b = 0; b < 3; ++b)
    out[b] = total[b] > 0 ? 100.0 * known[b] / total[b] : 0.0;
}

int run(const std::string& output)
{
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (!ros::master::check() && ros::WallTime::now() < deadline)
    ros::WallDuration(0.1).sleep();

  std::mutex mutex;
  std::condition_variable cv;
  nav_msgs::OccupancyGrid grid;
  ros::WallTime grid_received;
  auto grid_sub = nh.subscribe<nav_msgs::OccupancyGrid>("traversability", 2, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(mutex);
    grid = *m;
    grid_received = ros::WallTime::now();
    cv.notify_all();
  });
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  Client client(nh, "sweep", true);
  rb::GoalTimer timer(nh);
  if (!client.waitForServer(ros::Duration(120.0)) || !timer.waitConnected(120.0))
  {
    std::cerr << "bench_sim: the sweep action or the customiser did not come up (/tmp/bench_sim_roslaunch.log)\n";
    return 1;
  }

  // Issue 16's targets: continuous within 1.2 x the sensor's limit; the default sweep knows 90 %
  // of every band (the 1 deg quick look does not reach 2-3 m: its lines lie 16-40 cm apart there).
  const std::vector<Mode> modes{{"stop_and_scan 1 deg", "stop_and_scan", 1 * DEG, "", ""},
                                {"continuous 1 deg (quick look)", "continuous", 1 * DEG, "<= 1.2 x the limit", ""},
                                {"continuous 0.25 deg (default)", "continuous", 0.25 * DEG, "<= 1.2 x the limit",
                                 ">= 90 % (measured or interpolated)"}};
  std::vector<Run> runs(modes.size());
  int rc = 0;
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    rover_turn_assist::SweepGoal goal;
    goal.mode = modes[i].mode;
    goal.spacing_rad = modes[i].spacing_rad;
    const ros::WallTime t0 = ros::WallTime::now();
    client.sendGoal(goal);
    if (!client.waitForResult(ros::Duration(300.0)) || !client.getResult()->success)
    {
      std::cerr << "bench_sim: " << modes[i].label << " sweep failed: " << client.getState().getText() << "\n";
      rc = 1;
      continue;
    }
    const auto info = client.getResult()->info;
    runs[i].sweep_s = (ros::WallTime::now() - t0).toSec();
    runs[i].scans = info.scan_count;
    nav_msgs::OccupancyGrid g;
    {
      std::unique_lock<std::mutex> lock(mutex);
      if (!cv.wait_for(lock, std::chrono::seconds(60), [&] { return grid.header.stamp >= info.start_stamp; }))
      {
        std::cerr << "bench_sim: no traversability grid of the " << modes[i].label << " sweep\n";
        rc = 1;
        continue;
      }
      runs[i].to_map_s = (grid_received - t0).toSec();
      g = grid;
    }
    try
    {
      const auto laser = tf.lookupTransform(g.header.frame_id, "laser", ros::Time(0), ros::Duration(5.0));
      const auto base = tf.lookupTransform(g.header.frame_id, "base_link", ros::Time(0), ros::Duration(5.0));
      knownFractions(g, laser.transform.translation.x, laser.transform.translation.y,
                     tf2::getYaw(base.transform.rotation), runs[i].known);
      // A goal 2 m ahead and 0.4 m to the left, as the operator would click it on this map.
      const double x = base.transform.translation.x, y = base.transform.translation.y;
      const double yaw = tf2::getYaw(base.transform.rotation);
      const auto make_goal = [&] {
        return rb::goalMessage(g.header.frame_id, x + 2.0 * std::cos(yaw) - 0.4 * std::sin(yaw),
                               y + 2.0 * std::sin(yaw) + 0.4 * std::cos(yaw), yaw, ros::Time::now());
      };
      runs[i].goals = timer.timeRepeated(make_goal, GOAL_REPEATS, rb::GoalTimer::Want::ANY, 30.0);
    }
    catch (const tf2::TransformException& e)
    {
      std::cerr << "bench_sim: " << e.what() << "\n";
      rc = 1;
    }
  }

  nlohmann::json results = nlohmann::json::array();
  const char* band_name[3] = {"0.5-1 m", "1-2 m", "2-3 m"};
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const Run& r = runs[i];
    const std::string& m = modes[i].label;
    if (r.scans == 0)
      continue;
    results.push_back(rb::entry("sweep time: " + m, "s", std::vector<double>{r.sweep_s},
                                "the sensor's physical limit: scans x 0.1 s at 10 Hz", r.scans * SCAN_PERIOD_S,
                                modes[i].time_target,
                                std::to_string(r.scans) + " scans; goal sent -> result, including the move to the "
                                                          "start angle and settling"));
    results.push_back(rb::entry("sweep request -> traversability: " + m, "s", std::vector<double>{r.to_map_s},
                                "the sweep itself (goal sent -> result)", r.sweep_s, "",
                                "the ratio's excess over 1 is the cloud assembler, the mapper and the messages"));
    for (int b = 0; b < 3; ++b)
      results.push_back(rb::entry(
          "known cells " + std::string(band_name[b]) + " from the laser: " + m, "%", std::vector<double>{r.known[b]},
          "stop_and_scan 1 deg (the sweep before issue 16), same run", runs[0].known[b], modes[i].coverage_target,
          "flat_floor, traversability cells within +-60 deg of the heading"));
    const auto& t = r.goals;
    if (t.latency_ms.empty())
      rc = 1;
    results.push_back(rb::entry("goal 2 m ahead, 0.4 m left -> answer: " + m, "ms", t.latency_ms,
                                "the customiser's own planning time (planning_time_s)", rb::stats(t.own_ms).median, "",
                                "on this sweep's map: " + std::to_string(t.previews) + " previews, " +
                                    std::to_string(t.refusals) + " refusals (" + t.what + "), " +
                                    std::to_string(t.lost) + " lost"));
  }
  if (!rb::writeResults("sim", results, output))
    rc = 1;
  spinner.stop();
  return rc;
}
}  // namespace

int main(int argc, char** argv)
{
  const auto cli = rover_turn_assist::bench::parseArgs(argc, argv, "sim");
  if (!cli)
    return 2;
  const rb::OwnLaunch launch(std::string(RTA_SOURCE_DIR) + "/bench/bench_sim.launch", "/tmp/bench_sim_roslaunch.log");
  if (!launch.started())
    return 1;
  ros::init(argc, argv, "bench_sim", ros::init_options::NoSigintHandler);
  const int rc = run(cli->output);
  ros::shutdown();
  return rc;
}
