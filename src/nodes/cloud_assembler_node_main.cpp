#include "rover_turn_assist/nodes/cloud_assembler_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "cloud_assembler_node");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::CloudAssemblerNode node(nh, pnh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("cloud_assembler_node: %s", e.what());
    return 1;
  }
  return 0;
}
