#include <cstdio>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/operator_script.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "operator_script", ros::init_options::AnonymousName);
  try
  {
    const auto options = rover_turn_assist::teleop::parseMissionArgs(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help)
      return std::printf("%s", rover_turn_assist::teleop::missionUsage().c_str()) < 0;
    ros::AsyncSpinner spinner(2);
    spinner.start();
    rover_turn_assist::nodes::OperatorScript script(ros::NodeHandle(), options);
    return script.run().success ? 0 : 1;
  }
  catch (const rover_turn_assist::ConfigError& e)
  {
    std::fprintf(stderr, "operator_script: %s\n", e.what());
    return 2;
  }
}
