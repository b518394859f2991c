#include "rover_turn_assist/nodes/mount_calibration_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "mount_calibration_node");
  try
  {
    rover_turn_assist::nodes::MountCalibrationNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("mount_calibration_node: %s", e.what());
    return 1;
  }
  return 0;
}
