#include <iostream>

#include "rover_turn_assist/maneuvers/plan_tool.h"

int main(int argc, char** argv)
{
  return rover_turn_assist::maneuvers::runPlanTool({argv + 1, argv + argc}, std::cout, std::cerr);
}
