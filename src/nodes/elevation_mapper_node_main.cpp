#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/elevation_mapper_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "elevation_mapper");
  rover_turn_assist::elevation::keepFreedMemory();
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::ElevationMapperNode node(nh, pnh);
    ros::spin();
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    ROS_FATAL("elevation_mapper: %s", e.what());
    return 1;
  }
}
