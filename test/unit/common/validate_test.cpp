#include "rover_turn_assist/common/validate.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "rover_turn_assist/common/errors.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::common;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Inf = std::numeric_limits<double>::infinity();

/// The message of the ConfigError f throws ("" if it throws none).
template <class F>
std::string refusal(F f)
{
  try
  {
    f();
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Validate, FiniteRefusesNaNAndInfinityOnly)
{
  EXPECT_NO_THROW(requireFinite(-1e300, "x"));
  EXPECT_NO_THROW(requireFinite(0.0, "x"));
  EXPECT_EQ(refusal([] { requireFinite(NaN, "laser model: range_gain"); }),
            "laser model: range_gain = nan must be finite");
  EXPECT_EQ(refusal([] { requireFinite(-Inf, "x"); }), "x = -inf must be finite");
}

TEST(Validate, PositiveRefusesZeroNegativeAndNonFinite)
{
  EXPECT_NO_THROW(requirePositive(1e-12, "x"));
  EXPECT_EQ(refusal([] { requirePositive(0.0, "elevation grid: resolution_m"); }),
            "elevation grid: resolution_m = 0 must be positive");
  EXPECT_FALSE(refusal([] { requirePositive(-1.0, "x"); }).empty());
  EXPECT_FALSE(refusal([] { requirePositive(NaN, "x"); }).empty());
  EXPECT_FALSE(refusal([] { requirePositive(Inf, "x"); }).empty());
}

TEST(Validate, NonNegativeAcceptsZero)
{
  EXPECT_NO_THROW(requireNonNegative(0.0, "x"));
  EXPECT_EQ(refusal([] { requireNonNegative(-0.5, "parameter ~delay_s"); }), "parameter ~delay_s = -0.5 must be >= 0");
  EXPECT_FALSE(refusal([] { requireNonNegative(NaN, "x"); }).empty());
  EXPECT_FALSE(refusal([] { requireNonNegative(Inf, "x"); }).empty());
}

TEST(Validate, RangeIsClosedAndNamesItsBoundsAndUnit)
{
  EXPECT_NO_THROW(requireRange(0.0, 0.0, 10.0, "x"));
  EXPECT_NO_THROW(requireRange(10.0, 0.0, 10.0, "x"));
  EXPECT_EQ(refusal([] { requireRange(10.5, 0.0, 10.0, "parameter ~tf_tolerance_s", "s"); }),
            "parameter ~tf_tolerance_s = 10.5 must lie in [0, 10] s");
  EXPECT_EQ(refusal([] { requireRange(-1e-5, 0.0, 1.0, "x"); }), "x = -1e-05 must lie in [0, 1]");
  EXPECT_FALSE(refusal([] { requireRange(NaN, -Inf, Inf, "x"); }).empty());
}
