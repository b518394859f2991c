#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/c167_bridge_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "c167_bridge");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::C167BridgeNode node(nh, pnh);
    node.spin();
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("c167_bridge: %s", e.what());
    return 1;
  }
}
