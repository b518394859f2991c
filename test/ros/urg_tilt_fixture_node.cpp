// Test fixture for urg_tilt_sweep.test: stands in for c167_bridge_node's tilt servo. Serves
// set_tilt_angle and publishes joint_states at 50 Hz, the tilt_joint slewing at 1 rad/s.
#include <ros/ros.h>
#include <rover_turn_assist/SetTilt.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <mutex>

namespace
{
std::mutex mutex;
double target = 0.0;
double position = 0.0;

bool setTilt(rover_turn_assist::SetTilt::Request& req, rover_turn_assist::SetTilt::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex);
  target = req.angle_rad;
  res.success = true;
  res.reached_angle_rad = position;
  return true;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "urg_tilt_fixture");
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  ros::ServiceServer srv = nh.advertiseService("set_tilt_angle", setTilt);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::Rate rate(50.0);
  while (ros::ok())
  {
    sensor_msgs::JointState js;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const double step = 1.0 / 50.0;
      position += std::clamp(target - position, -step, step);
      js.position.push_back(position);
    }
    js.header.stamp = ros::Time::now();
    js.name.push_back("tilt_joint");
    pub.publish(js);
    rate.sleep();
  }
  return 0;
}
