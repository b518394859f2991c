#pragma once
/// @file Helpers shared by the c167_bridge rostests: rover_sim's ground-truth file, maneuvers,
/// bounded waits.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <ros/ros.h>
#include <unistd.h>

#include <climits>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "rover_turn_assist/ExecuteManeuverAction.h"
#include "rover_turn_assist/base_protocol/maneuver_plan.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace c167_test
{
namespace bp = rover_turn_assist::base_protocol;

/// One line of rover_sim --truth-file.
struct Truth
{
  double t_s = 0.0;
  bp::PlanarPose pose;
  double tilt_rad = 0.0;
  double speed_mps = 0.0;
  double collisions = 0.0;
};

inline std::vector<Truth> readTruth(const std::string& path)
{
  std::vector<Truth> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream s(line);
    Truth t;
    double z, pitch, roll, steering;
    if (s >> t.t_s >> t.pose.x_m >> t.pose.y_m >> t.pose.yaw_rad >> z >> pitch >> roll >> t.tilt_rad >> t.speed_mps >>
        steering >> t.collisions)
      out.push_back(t);
  }
  return out;
}

inline Truth lastTruth(const std::string& path)
{
  const auto all = readTruth(path);
  return all.empty() ? Truth{} : all.back();
}

/// Spin-free bounded wait (callbacks run on an AsyncSpinner).
inline bool waitFor(const std::function<bool()>& done, double timeout_s)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline)
  {
    if (done())
      return true;
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

inline rover_turn_assist::common::VehicleGeometry geometry()
{
  return rover_turn_assist::common::vehicleGeometryFromUrdfFile(RTA_SOURCE_DIR "/urdf/outdoor_merlin.urdf");
}

/// A maneuver from (direction, steering_rad, length_m) triples; steering 0 makes a STRAIGHT.
inline rover_turn_assist::Maneuver maneuver(const std::vector<std::array<double, 3>>& segments, std::uint32_t id)
{
  const double wheelbase = geometry().wheelbase_m;
  rover_turn_assist::Maneuver m;
  m.header.frame_id = "odom";
  m.id = id;
  m.method = "seven_atomic";
  for (const auto& [direction, steering, length] : segments)
  {
    rover_turn_assist::ManeuverSegment s;
    s.type = steering == 0.0 ? s.STRAIGHT : s.ARC;
    s.direction = static_cast<std::int8_t>(direction);
    s.steering_rad = steering;
    s.curvature_1pm = std::tan(steering) / wheelbase;
    s.length_m = length;
    m.segments.push_back(s);
  }
  return m;
}

/// The maneuver's end pose relative to its start, from the same kinematics the C167 uses.
inline bp::PlanarPose plannedEnd(const rover_turn_assist::Maneuver& m)
{
  bp::ManeuverLimits limits;
  limits.wheelbase_m = geometry().wheelbase_m;
  limits.max_steering_rad = geometry().max_steering_rad;
  std::vector<bp::ManeuverSegmentSpec> specs;
  for (const auto& s : m.segments)
    specs.push_back({s.type, s.direction, s.steering_rad, s.curvature_1pm, s.length_m});
  const auto plan = bp::planManeuver(specs, limits);
  return bp::plannedPoseAt(plan, bp::planLength(plan));
}

using ManeuverClient = actionlib::SimpleActionClient<rover_turn_assist::ExecuteManeuverAction>;

/// Execute a maneuver and wait up to timeout_s for its end. @return the goal's final state.
inline actionlib::SimpleClientGoalState runManeuver(ManeuverClient& client, const rover_turn_assist::Maneuver& m,
                                                    double timeout_s,
                                                    rover_turn_assist::ExecuteManeuverResult* result = nullptr)
{
  rover_turn_assist::ExecuteManeuverGoal goal;
  goal.maneuver = m;
  client.sendGoal(goal);
  EXPECT_TRUE(client.waitForResult(ros::Duration(timeout_s))) << "maneuver did not finish";
  if (result && client.getResult())
    *result = *client.getResult();
  return client.getState();
}

/// Start c167_bridge_node (next to this test executable in the devel space) as a child process
/// named `name`, with command-line arguments such as "_port:=/tmp/x". @return its pid.
inline pid_t startBridge(const std::string& name, const std::vector<std::string>& args)
{
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    char self[PATH_MAX] = {0};
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
    const std::string dir = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string();
    const std::string exe = dir.substr(0, dir.rfind('/')) + "/c167_bridge_node";
    std::vector<std::string> all{exe, "__name:=" + name};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Send one line to rover_sim's control FIFO. @return false if it could not be written.
inline bool control(const std::string& fifo, const std::string& line)
{
  const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  if (fd < 0)
    return false;
  const std::string text = line + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  return ok;
}
}  // namespace c167_test
