#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/operator_console_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "operator_console");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::OperatorConsoleNode node(nh, pnh);
    ros::AsyncSpinner spinner(3);  // a replan blocks on its service while feedback keeps flowing
    spinner.start();
    ros::waitForShutdown();
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("operator_console: %s", e.what());
    return 1;
  }
}
