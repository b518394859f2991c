#include "rover_turn_assist/cloud/range_calibration.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rc = rover_turn_assist::cloud;
using rover_turn_assist::DataError;

TEST(RangeCalibration, ReproducesTheThesisFit)
{
  // Thesis 3.3.2: targets from 0.2 m to 3.8 m every 20 mm; the fit gave b = 0.9867, a = 2.432 mm.
  // Measurements generated from that model (with zero-mean noise on each sample) must give it back.
  const double b = 0.9867, a = 0.002432;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<rc::RangeSample> samples;
  for (int i = 0; i <= 180; ++i)
  {
    const double y = 0.2 + 0.02 * i;
    for (int k = 0; k < 100; ++k)
      samples.push_back({y, (y - a) / b + noise(rng)});
  }
  const auto c = rc::fitRangeCalibration(samples);
  EXPECT_NEAR(c.gain, b, 2e-4);
  EXPECT_NEAR(c.offset_m, a, 5e-4);
  EXPECT_EQ(c.positions, 181u);
  EXPECT_EQ(c.samples, 18100u);
  EXPECT_LT(c.residual_rms_m, 0.002);  // mean of 100 samples: 1 mm noise
  EXPECT_GT(c.residual_rms_m, 0.0005);
}

TEST(RangeCalibration, ExactDataGivesAnExactFit)
{
  std::vector<rc::RangeSample> s{{1.0, 1.0 / 1.02 - 0.01}, {2.0, 2.0 / 1.02 - 0.01}, {3.0, 3.0 / 1.02 - 0.01}};
  const auto c = rc::fitRangeCalibration(s);
  EXPECT_NEAR(c.gain, 1.02, 1e-12);
  EXPECT_NEAR(c.offset_m, 0.0102, 1e-12);
  EXPECT_NEAR(c.residual_rms_m, 0.0, 1e-12);
  EXPECT_NEAR(c.correct(s[1].measured_m), 2.0, 1e-12);
}

TEST(RangeCalibration, RejectsDegenerateData)
{
  EXPECT_THROW(rc::fitRangeCalibration({}), DataError);
  EXPECT_THROW(rc::fitRangeCalibration({{1.0, 1.0}, {1.0, 1.1}}), DataError);  // one position
  EXPECT_THROW(rc::fitRangeCalibration({{1.0, 1.0}, {2.0, 1.0}}), DataError);  // means equal
  EXPECT_THROW(rc::fitRangeCalibration({{1.0, 1.0}, {2.0, std::nan("")}}), DataError);
}

TEST(RangeCalibration, ReadsTheCsvFormat)
{
  std::istringstream in("true_m,measured_m\n# a comment\n\n1.0,0.99\r\n1.0, 1.01\n2.5,2.49\n");
  const auto s = rc::readRangeSamplesCsv(in, "samples.csv");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[1].measured_m, 1.01);
  EXPECT_DOUBLE_EQ(s[2].true_m, 2.5);
}

TEST(RangeCalibration, CsvErrorsNameTheLine)
{
  for (const char* bad : {"1.0,0.99\n1.0;2.0\n", "1.0,0.99\n1.0,2.0,3.0\n", "1.0,0.99\nabc,1\n", "1.0,0.99\n1.0\n"})
  {
    std::istringstream in(bad);
    try
    {
      rc::readRangeSamplesCsv(in, "x.csv");
      ADD_FAILURE() << "accepted " << bad;
    }
    catch (const DataError& e)
    {
      EXPECT_NE(std::string(e.what()).find("x.csv:2"), std::string::npos) << e.what();
    }
  }
}

TEST(RangeCalibration, YamlSnippetHasTheDriverKeys)
{
  rc::RangeCalibration c;
  c.gain = 0.9867;
  c.offset_m = 0.002432;
  const std::string y = rc::rangeCalibrationYaml(c);
  EXPECT_NE(y.find("urg_tilt_scan:\n  range_gain: 0.9867\n  range_offset: 0.002432"), std::string::npos) << y;
}
