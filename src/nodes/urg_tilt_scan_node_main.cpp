#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/urg_tilt_scan_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "urg_tilt_scan_node");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::UrgTiltScanNode node(nh, pnh);
    node.run();
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("urg_tilt_scan_node: %s", e.what());
    return 1;
  }
  return 0;
}
