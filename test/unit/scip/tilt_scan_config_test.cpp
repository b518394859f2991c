// urg_tilt_scan_node's parameters and sweep plans, checked without a master.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../common/config_refusal.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/tilt_scan_config.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::scip;
using namespace rover_turn_assist::test;
using Bad = BadValue<UrgTiltScanConfig>;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

UrgTiltScanConfig tilting()
{
  UrgTiltScanConfig c;
  c.tilt_enabled = true;
  c.tilt_min_angle = -0.5;
  c.tilt_max_angle = 0.5;
  c.tilt_limit_min = -0.6;
  c.tilt_limit_max = 0.6;
  return c;
}

const SweepPlanNames GOAL{"sweep goal: ", "tilt_min_rad..tilt_max_rad", "spacing_rad", "rate"};

SweepPlan continuous(double step_rad, double rate_rad_s)
{
  return {TiltMode::CONTINUOUS, -0.5, 0.5, step_rad, rate_rad_s};
}

std::string planRefusal(const SweepPlan& plan)
{
  try
  {
    validateSweepPlan(plan, -0.6, 0.6, URG_NOMINAL_SCAN_PERIOD_S, GOAL);
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(UrgTiltScanConfig, DefaultsAndATiltingConfigPass)
{
  EXPECT_EQ(refusal(UrgTiltScanConfig{}), "");
  EXPECT_EQ(refusal(tilting()), "");
}

TEST(UrgTiltScanConfig, EachBadLaserValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~port", [](auto& c) { c.port = ""; }},
      {"~baud", [](auto& c) { c.baud = 9600; }},
      {"~frame_id", [](auto& c) { c.frame_id = ""; }},
      {"~angle_min", [](auto& c) { c.angle_min = NaN; }},
      {"~angle_max",
       [](auto& c) {
         c.angle_min = 1.0;
         c.angle_max = 0.5;
       }},
      {"~angle_max", [](auto& c) { c.angle_max = 4.0; }},
      {"~cluster", [](auto& c) { c.cluster = 0; }},
      {"~range_gain", [](auto& c) { c.range.gain = 2.0; }},
      {"~range_offset", [](auto& c) { c.range.offset_m = -1.0; }},
      {"~time_offset_s", [](auto& c) { c.time_offset_s = std::numeric_limits<double>::infinity(); }},
      {"~interval", [](auto& c) { c.interval = 10; }},
      {"~reply_timeout_s", [](auto& c) { c.reply_timeout_s = 0.0; }},
      {"~clock_sync_rounds", [](auto& c) { c.clock_sync_rounds = 0; }},
      {"~error_limit", [](auto& c) { c.error_limit = -1; }},
      {"~reconnect_interval_s", [](auto& c) { c.reconnect_interval_s = 11.0; }},
  };
  expectEachRefused(UrgTiltScanConfig{}, bad);
}

TEST(UrgTiltScanConfig, TiltValuesAreCheckedOnlyWhenTiltIsEnabled)
{
  UrgTiltScanConfig c;
  c.tilt_joint = "";
  c.tilt_step = 0.0;
  EXPECT_EQ(refusal(c), "");
  c.tilt_enabled = true;
  EXPECT_TRUE(refusedNaming(c, "~tilt/joint"));
}

TEST(UrgTiltScanConfig, EachBadTiltValueIsNamed)
{
  const std::vector<Bad> bad{
      {"~tilt/min_angle", [](auto& c) { c.tilt_min_angle = NaN; }},
      {"~tilt/min_angle..~tilt/max_angle", [](auto& c) { c.tilt_max_angle = 0.7; }},  // beyond the URDF limit
      {"~tilt/step", [](auto& c) { c.tilt_step = -0.01; }},
      {"~tilt/rate_rad_s", [](auto& c) { c.tilt_rate_set = true; }},  // given as 0
      // 0.5 rad/s puts scan lines 0.05 rad apart.
      {"~tilt/step",
       [](auto& c) {
         c.tilt_mode = TiltMode::CONTINUOUS;
         c.tilt_rate_rad_s = 0.5;
         c.tilt_rate_set = true;
         c.tilt_step = 0.01;
       }},
      {"~tilt/settle_time", [](auto& c) { c.tilt_settle_time = -0.1; }},
      {"~tilt/tolerance_rad", [](auto& c) { c.tilt_tolerance_rad = 0.0; }},
      {"~tilt/timeout_s", [](auto& c) { c.tilt_timeout_s = 61.0; }},
  };
  expectEachRefused(tilting(), bad);
}

TEST(ValidateSweepPlan, RefusesARangeOutsideTheLimitsOrReversed)
{
  SweepPlan p{TiltMode::STOP_AND_SCAN, -0.7, 0.5, 0.01, 0.0};
  EXPECT_EQ(planRefusal(p).rfind("sweep goal: tilt_min_rad..tilt_max_rad", 0), 0u) << planRefusal(p);
  p = {TiltMode::STOP_AND_SCAN, -0.5, 0.61, 0.01, 0.0};
  EXPECT_NE(planRefusal(p).find("exceeds the URDF's tilt_joint limits"), std::string::npos) << planRefusal(p);
  p = {TiltMode::STOP_AND_SCAN, 0.3, 0.2, 0.01, 0.0};
  EXPECT_NE(planRefusal(p).find("exceeds the maximum"), std::string::npos) << planRefusal(p);
  p = {TiltMode::STOP_AND_SCAN, NaN, 0.2, 0.01, 0.0};
  EXPECT_NE(planRefusal(p).find("tilt_min_rad..tilt_max_rad must be finite"), std::string::npos) << planRefusal(p);
  p = {TiltMode::STOP_AND_SCAN, -0.6, 0.6, 0.01, 0.0};  // the limits themselves
  EXPECT_EQ(planRefusal(p), "");
}

TEST(ValidateSweepPlan, RefusesAZeroOrNegativeStepAndANegativeRate)
{
  for (double step : {0.0, -0.01, 1e-5, NaN})
  {
    const SweepPlan p{TiltMode::STOP_AND_SCAN, -0.5, 0.5, step, 0.0};
    EXPECT_EQ(planRefusal(p).rfind("sweep goal: spacing_rad must be > 1e-4 rad", 0), 0u) << step;
  }
  EXPECT_EQ(planRefusal(continuous(0.05, -0.1)).rfind("sweep goal: rate must be > 0 rad/s", 0), 0u);
  EXPECT_NE(planRefusal(continuous(0.05, NaN)), "");
  // Stop-and-scan does not move at a rate.
  EXPECT_EQ(planRefusal({TiltMode::STOP_AND_SCAN, -0.5, 0.5, 0.05, -0.1}), "");
}

TEST(ValidateSweepPlan, ContinuousRateIsDerivedFromTheSpacingWhenZero)
{
  const SweepPlan p = validateSweepPlan(continuous(0.02, 0.0), -0.6, 0.6, 0.1, GOAL);
  EXPECT_DOUBLE_EQ(p.rate_rad_s, 0.2);
  EXPECT_DOUBLE_EQ(p.step_rad, 0.02);
}

TEST(ValidateSweepPlan, RefusesASpacingFinerThanTheSensorDelivers)
{
  // 0.5 rad/s at one scan per 0.1 s: scan lines 0.05 rad apart.
  const std::string why = planRefusal(continuous(0.04, 0.5));
  EXPECT_EQ(why.rfind("sweep goal: spacing_rad 0.040000 rad is finer than the sensor delivers at rate", 0), 0u) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos);
  EXPECT_EQ(planRefusal(continuous(0.05, 0.5)), "");
  EXPECT_EQ(planRefusal(continuous(0.0496, 0.5)), "");  // within the 1 % of a nominal motor speed
  // A slower sensor (PP's motor speed) spaces the lines further apart.
  EXPECT_THROW(validateSweepPlan(continuous(0.05, 0.5), -0.6, 0.6, 0.12, GOAL), ConfigError);
}

TEST(TiltModeFromName, KnowsTheTwoModes)
{
  EXPECT_EQ(tiltModeFromName("stop_and_scan"), TiltMode::STOP_AND_SCAN);
  EXPECT_EQ(tiltModeFromName("continuous"), TiltMode::CONTINUOUS);
  EXPECT_THROW(tiltModeFromName("Continuous"), ConfigError);
}

TEST(SweepAngles, EndsExactlyAtTheMaximumAndReversesWhenDescending)
{
  const std::vector<double> up = sweepAngles(0.0, 0.25, 0.1, false);
  ASSERT_EQ(up.size(), 4u);
  EXPECT_DOUBLE_EQ(up[1], 0.1);
  EXPECT_DOUBLE_EQ(up[2], 0.2);
  EXPECT_DOUBLE_EQ(up[3], 0.25);
  const std::vector<double> down = sweepAngles(0.0, 0.25, 0.1, true);
  EXPECT_EQ(down, std::vector<double>(up.rbegin(), up.rend()));
  EXPECT_EQ(sweepAngles(0.0, 0.3, 0.1, false).size(), 4u);  // no extra step for rounding
  EXPECT_EQ(sweepAngles(0.2, 0.2, 0.1, false), std::vector<double>{0.2});
}
