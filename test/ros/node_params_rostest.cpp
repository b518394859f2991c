// The parameter helpers every node uses: typed reads refuse a wrong type, unknown private
// parameters are refused by name, robot_description becomes the vehicle.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "rover_turn_assist/nodes/params.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::nodes;

TEST(NodeParams, TypedReadsAcceptIntForDoubleAndRefuseOtherTypes)
{
  ros::NodeHandle pnh("~");
  EXPECT_DOUBLE_EQ(param(pnh, "speed_mps", 0.5), 2.0);
  EXPECT_DOUBLE_EQ(param(pnh, "unset_s", 0.5), 0.5);
  EXPECT_EQ(param<std::string>(pnh, "frame", "map"), "odom");
  EXPECT_TRUE(param(pnh, "tilt/enabled", false));
  EXPECT_EQ(param<std::vector<std::string>>(pnh, "methods", {}), (std::vector<std::string>{"auto", "turn"}));
  double d = 0.0;
  try
  {
    readParam(pnh, "frame", d);
    FAIL() << "a string read as a double";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/node_params/frame"), std::string::npos) << e.what();
  }
  EXPECT_THROW(param(pnh, "methods", 1), ConfigError);
}

TEST(NodeParams, UnknownPrivateParametersAreRefusedByName)
{
  ros::NodeHandle pnh("~");
  EXPECT_NO_THROW(rejectUnknownParams(pnh, {"speed_mps", "frame", "tilt/enabled", "methods"}));
  try
  {
    rejectUnknownParams(pnh, {"speed_mps", "frame", "methods"});
    FAIL() << "tilt/enabled is not known";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("tilt/enabled"), std::string::npos) << e.what();
  }
}

TEST(NodeParams, VehicleComesFromRobotDescription)
{
  EXPECT_GT(vehicleFromParamServer(ros::NodeHandle()).wheelbase_m, 0.0);
  EXPECT_THROW(vehicleFromParamServer(ros::NodeHandle("~")), ConfigError);  // none in the private namespace
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "node_params");
  return RUN_ALL_TESTS();
}
