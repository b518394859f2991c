#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/c167_bridge_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "c167_bridge");
  try
  {
    rover_turn_assist::nodes::C167BridgeNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    node.spin();
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("c167_bridge: %s", e.what());
    return 1;
  }
}
