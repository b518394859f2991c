#include "rover_turn_assist/nodes/mount_calibration_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "mount_calibration_node");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::MountCalibrationNode node(nh, pnh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("mount_calibration_node: %s", e.what());
    return 1;
  }
  return 0;
}
