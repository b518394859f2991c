#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/sim/rover_sim_options.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::sim;

namespace
{
const std::vector<std::string> REQUIRED = {"--scene", "flat_floor", "--urg-link", "/tmp/u", "--c167-link", "/tmp/c"};

std::vector<std::string> with(std::vector<std::string> extra)
{
  std::vector<std::string> a = REQUIRED;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::string errorOf(const std::vector<std::string>& args)
{
  try
  {
    parseRoverSimArgs(args);
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RoverSimOptions, Defaults)
{
  const auto o = parseRoverSimArgs(REQUIRED);
  EXPECT_EQ(o.scene, "flat_floor");
  EXPECT_EQ(o.urg_link, "/tmp/u");
  EXPECT_EQ(o.c167_link, "/tmp/c");
  EXPECT_EQ(o.urg_profile, UrgProfile::Ug01);
  EXPECT_FALSE(o.has_start_pose);
  EXPECT_DOUBLE_EQ(o.laser.range_noise_m, 0.005);
  EXPECT_TRUE(o.laser.mixed_pixels);
  EXPECT_DOUBLE_EQ(o.laser.range_gain, 1.0);
  EXPECT_TRUE(o.truth_file.empty());
  EXPECT_FALSE(o.urg_faults.stuck_tm_mode);
}

TEST(RoverSimOptions, EveryFlag)
{
  const auto o = parseRoverSimArgs(with({"--urg-profile",
                                         "classic",
                                         "--truth-file",
                                         "/tmp/t",
                                         "--scan-truth-file",
                                         "/tmp/s",
                                         "--control-fifo",
                                         "/tmp/f",
                                         "--start-pose",
                                         "1.5,-2,90",
                                         "--seed",
                                         "42",
                                         "--range-noise-m",
                                         "0",
                                         "--no-mixed-pixels",
                                         "--range-gain-error",
                                         "1.01",
                                         "--range-offset-error-m",
                                         "-0.02",
                                         "--max-incidence-deg",
                                         "80",
                                         "--mount-roll-deg",
                                         "2",
                                         "--mount-yaw-deg",
                                         "-3",
                                         "--clock-drift-ppm",
                                         "150",
                                         "--initial-clock-ms",
                                         "16777000",
                                         "--checksum-corruption-rate",
                                         "0.1",
                                         "--truncation-rate",
                                         "0.2",
                                         "--garbage-rate",
                                         "0.3",
                                         "--stuck-tm",
                                         "--stuck-streaming",
                                         "--vv-quirk"}));
  EXPECT_EQ(o.urg_profile, UrgProfile::Classic);
  EXPECT_EQ(o.truth_file, "/tmp/t");
  EXPECT_EQ(o.scan_truth_file, "/tmp/s");
  EXPECT_EQ(o.control_fifo, "/tmp/f");
  ASSERT_TRUE(o.has_start_pose);
  EXPECT_DOUBLE_EQ(o.start_pose.x_m, 1.5);
  EXPECT_DOUBLE_EQ(o.start_pose.y_m, -2.0);
  EXPECT_NEAR(o.start_pose.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(o.seed, 42u);
  EXPECT_EQ(o.laser.seed, 42u);
  EXPECT_EQ(o.urg_faults.seed, 42u);
  EXPECT_EQ(o.c167.seed, 42u);
  EXPECT_DOUBLE_EQ(o.laser.range_noise_m, 0.0);
  EXPECT_FALSE(o.laser.mixed_pixels);
  EXPECT_DOUBLE_EQ(o.laser.range_gain, 1.01);
  EXPECT_DOUBLE_EQ(o.laser.range_offset_m, -0.02);
  EXPECT_NEAR(o.laser.max_incidence_rad, 80 * M_PI / 180, 1e-12);
  EXPECT_NEAR(o.laser.mount_roll_rad, 2 * M_PI / 180, 1e-12);
  EXPECT_NEAR(o.laser.mount_yaw_rad, -3 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(o.urg_faults.clock_drift_ppm, 150.0);
  EXPECT_DOUBLE_EQ(o.urg_faults.initial_clock_ms, 16777000.0);
  EXPECT_DOUBLE_EQ(o.urg_faults.checksum_corruption_rate, 0.1);
  EXPECT_DOUBLE_EQ(o.urg_faults.truncation_rate, 0.2);
  EXPECT_DOUBLE_EQ(o.urg_faults.garbage_rate, 0.3);
  EXPECT_TRUE(o.urg_faults.stuck_tm_mode);
  EXPECT_TRUE(o.urg_faults.stuck_streaming);
  EXPECT_TRUE(o.urg_faults.vv_quirk);
}

TEST(RoverSimOptions, BadFlagsAreOneLineErrorsNamingTheFlag)
{
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {with({"--frobnicate"}), "--frobnicate"},
      {with({"--seed"}), "--seed"},
      {with({"--seed", "-1"}), "--seed"},
      {with({"--seed", "1.5"}), "--seed"},
      {with({"--range-noise-m", "abc"}), "--range-noise-m"},
      {with({"--range-noise-m", "-0.1"}), "--range-noise-m"},
      {with({"--max-incidence-deg", "91"}), "--max-incidence-deg"},
      {with({"--garbage-rate", "1.5"}), "--garbage-rate"},
      {with({"--urg-profile", "utm"}), "--urg-profile"},
      {with({"--start-pose", "1,2"}), "--start-pose"},
      {with({"--start-pose", "1,x,3"}), "--start-pose"},
      {{"--urg-link", "/tmp/u", "--c167-link", "/tmp/c"}, "--scene"},
      {{"--scene", "s", "--c167-link", "/tmp/c"}, "--urg-link"},
      {{"--scene", "s", "--urg-link", "/tmp/u"}, "--c167-link"},
      {{"--scene", "s", "--urg-link", "/tmp/u", "--c167-link", "/tmp/u"}, "--c167-link"},
  };
  for (const auto& [args, flag] : cases)
  {
    const std::string msg = errorOf(args);
    SCOPED_TRACE(flag);
    EXPECT_NE(msg.find(flag), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(RoverSimOptions, HelpNeedsNothingElse)
{
  EXPECT_TRUE(parseRoverSimArgs({"--help"}).help);
  EXPECT_NE(roverSimUsage().find("--control-fifo"), std::string::npos);
}
