#include "rover_turn_assist/nodes/cell_decomposition_planner_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "cell_decomposition_planner_node");
  // Outside the try: destroying the last handle shuts rosconsole down and would swallow ROS_FATAL.
  ros::NodeHandle nh, pnh("~");
  try
  {
    rover_turn_assist::nodes::CellDecompositionPlannerNode node(nh, pnh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("cell_decomposition_planner_node: %s", e.what());
    return 1;
  }
}
