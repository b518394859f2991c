#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/delay_relay_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "delay_relay");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::DelayRelayNode node(nh, pnh);
    ros::spin();
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("delay_relay: %s", e.what());
    return 1;
  }
}
