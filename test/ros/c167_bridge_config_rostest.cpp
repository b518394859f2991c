// readConfig() and the c167_bridge_node executable on valid and invalid parameters.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>

#include "c167_test_helpers.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/c167_bridge_node.h"

using rover_turn_assist::ConfigError;
using rover_turn_assist::nodes::readConfig;

namespace
{
int counter = 0;

// A fresh private namespace per case, so the cases do not see each other's parameters.
ros::NodeHandle freshNamespace() { return ros::NodeHandle("/c167_config_case_" + std::to_string(++counter)); }

int runBridge(const std::vector<std::string>& args)
{
  char self[PATH_MAX] = {0};
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string exe(self, n > 0 ? static_cast<std::size_t>(n) : 0);
  exe = exe.substr(0, exe.rfind('/')) + "/c167_bridge_node";
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(C167BridgeConfig, DefaultsAreValidAndTakeTheSteeringLimitFromTheUrdf)
{
  const auto g = c167_test::geometry();
  const auto c = readConfig(freshNamespace(), g);
  EXPECT_EQ(c.max_steering_rad, g.max_steering_rad);
  EXPECT_EQ(c.baud, 115200);
  EXPECT_EQ(c.odom_frame, "odom");
}

TEST(C167BridgeConfig, ValuesAreRead)
{
  ros::NodeHandle pnh = freshNamespace();
  pnh.setParam("port", std::string("/dev/ttyS7"));
  pnh.setParam("max_steering_rad", 0.3);
  pnh.setParam("maneuver_speed_mps", 0.1);
  const auto c = readConfig(pnh, c167_test::geometry());
  EXPECT_EQ(c.port, "/dev/ttyS7");
  EXPECT_DOUBLE_EQ(c.max_steering_rad, 0.3);
  EXPECT_DOUBLE_EQ(c.maneuver_speed_mps, 0.1);
}

TEST(C167BridgeConfig, InvalidValuesAreConfigErrorsNamingTheParameter)
{
  const auto g = c167_test::geometry();
  const auto expectRefused = [&](const std::string& name, const auto& value) {
    ros::NodeHandle pnh = freshNamespace();
    pnh.setParam(name, value);
    try
    {
      readConfig(pnh, g);
      ADD_FAILURE() << name << " accepted";
    }
    catch (const ConfigError& e)
    {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expectRefused("baud", 12345);
  expectRefused("port", std::string());
  expectRefused("max_speed_mps", -0.1);
  expectRefused("max_speed_mps", std::string("fast"));
  expectRefused("max_reverse_speed_mps", 0.0);
  expectRefused("max_steering_rad", g.max_steering_rad + 0.1);  // beyond the URDF
  expectRefused("maneuver_speed_mps", 0.45);                    // above max_speed_mps
  expectRefused("heartbeat_period_s", 0.3);                     // as long as the C167 watchdog
  expectRefused("telemetry_timeout_s", 0.0);
  expectRefused("cmd_timeout_s", std::nan(""));
}

TEST(C167BridgeNode, ExitsNonZeroOnABadParameterOrMissingUrdf)
{
  EXPECT_EQ(runBridge({"__name:=c167_bad_param", "_max_speed_mps:=-1.0", "_port:=/tmp/no_such_c167"}), 1);
  EXPECT_EQ(runBridge({"__name:=c167_no_urdf", "robot_description:=/no_such_param", "_port:=/tmp/no_such_c167"}), 1);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "c167_bridge_config_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
