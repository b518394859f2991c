#include <ros/ros.h>

#include "rover_turn_assist/nodes/ackermann_path_customiser_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "ackermann_path_customiser");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::AckermannPathCustomiserNode node(nh, pnh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("ackermann_path_customiser: %s", e.what());
    return 1;
  }
}
