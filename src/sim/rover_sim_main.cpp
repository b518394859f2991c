// rover_sim: the simulated Outdoor Merlin (see docs/sim.md). All logic lives in rover_turn_assist_rover_sim.
#include "rover_turn_assist/sim/rover_sim.h"

int main(int argc, char** argv) { return rover_turn_assist::sim::roverSimMain(argc, argv); }
