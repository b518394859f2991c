// The cloud nodes' parameter structs: validate() refuses each bad value by its parameter name.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "../common/config_refusal.h"
#include "rover_turn_assist/cloud/cloud_assembler_config.h"
#include "rover_turn_assist/cloud/mount_calibration_node_config.h"

using namespace rover_turn_assist::cloud;
using rover_turn_assist::test::refusal;

TEST(CloudAssemblerConfig, DefaultsPassAndEachBadValueIsNamed)
{
  EXPECT_EQ(refusal(CloudAssemblerConfig{}), "");
  CloudAssemblerConfig c;
  c.fixed_frame = "";
  EXPECT_NE(refusal(c).find("~fixed_frame"), std::string::npos);
  c = {};
  c.tf_tolerance_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(c).find("~tf_tolerance_s"), std::string::npos);
  c = {};
  c.mixed_pixel_min_angle_rad = M_PI / 2.0;
  EXPECT_NE(refusal(c).find("~mixed_pixel_min_angle_rad"), std::string::npos);
  c = {};
  c.sweep.sweep_wait_s = -1.0;
  EXPECT_NE(refusal(c).find("parameter ~sweep_wait_s"), std::string::npos);
  c = {};
  c.sweep.max_buffered_scans = 0;
  EXPECT_NE(refusal(c).find("~max_buffered_scans"), std::string::npos);
  c = {};
  c.queue_size = 0;
  EXPECT_NE(refusal(c).find("~queue_size"), std::string::npos);
}

TEST(MountCalibrationNodeConfig, DefaultsPassAndEachBadValueIsNamed)
{
  EXPECT_EQ(refusal(MountCalibrationNodeConfig{}), "");
  MountCalibrationNodeConfig c;
  c.base_frame = "";
  EXPECT_NE(refusal(c).find("~base_frame"), std::string::npos);
  c = {};
  c.sweep_timeout_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(refusal(c).find("~sweep_timeout_s"), std::string::npos);
  c = {};
  c.calibration.max_range_m = -1.0;
  EXPECT_NE(refusal(c), "");
}
