#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/scip/range_mapping.h"

namespace rover_turn_assist::scip
{
namespace
{
SensorParameters urg04lx()
{
  SensorParameters pp;
  pp.dmin_mm = 20;
  pp.dmax_mm = 5600;
  pp.ares = 1024;
  pp.amin = 44;
  pp.amax = 725;
  pp.afrt = 384;
  pp.scan_rpm = 600;
  return pp;
}
}  // namespace

TEST(RangeMapping, EveryErrorCodeHasItsRep117Value)
{
  const SensorParameters pp = urg04lx();
  const RangeMapping m;
  EXPECT_TRUE(std::isinf(toRep117Range(0, pp, m)) && toRep117Range(0, pp, m) > 0);
  for (std::uint32_t code = 1; code < 20; ++code)
  {
    EXPECT_TRUE(std::isnan(toRep117Range(code, pp, m))) << code;
    EXPECT_EQ(classifyRange(code, pp, m), RangeKind::Invalid) << code;
  }
  EXPECT_EQ(classifyRange(0, pp, m), RangeKind::NoReturn);
}

TEST(RangeMapping, Code6CanBeNoReturn)
{
  RangeMapping m;
  m.error6_as_inf = true;
  const float r = toRep117Range(6, urg04lx(), m);
  EXPECT_TRUE(std::isinf(r) && r > 0);
  EXPECT_TRUE(std::isnan(toRep117Range(7, urg04lx(), m)));
}

TEST(RangeMapping, DistancesAreCalibratedMetres)
{
  const SensorParameters pp = urg04lx();
  RangeMapping m;
  EXPECT_FLOAT_EQ(toRep117Range(20, pp, m), 0.020f);
  EXPECT_FLOAT_EQ(toRep117Range(5600, pp, m), 5.600f);
  EXPECT_TRUE(std::isinf(toRep117Range(5601, pp, m)));
  m.gain = 0.9867;
  m.offset_m = 0.002432;
  EXPECT_NEAR(toRep117Range(1000, pp, m), 0.9867 + 0.002432, 1e-6);
  EXPECT_EQ(classifyRange(1000, pp, m), RangeKind::Valid);
}

TEST(SensorParameters, DerivedGeometryOfTheUrg04lx)
{
  const SensorParameters pp = urg04lx();
  EXPECT_NEAR(pp.angleIncrementRad(), 0.0061359, 1e-7);
  EXPECT_NEAR(pp.stepAngleRad(44), -2.08621, 1e-5);
  EXPECT_NEAR(pp.stepAngleRad(725), 2.09235, 1e-5);
  EXPECT_NEAR(pp.stepTimeS(), 97.65625e-6, 1e-12);
  EXPECT_DOUBLE_EQ(pp.scanPeriodS(), 0.1);
  EXPECT_TRUE(pp.plausible());
  SensorParameters bad = pp;
  bad.afrt = 800;
  EXPECT_FALSE(bad.plausible());
}

TEST(ScanRequest, ValueCountAndPrefix)
{
  ScanRequest r;
  EXPECT_EQ(r.valueCount(), 682);
  EXPECT_EQ(r.streamPrefix(), "MD00440725010");
  r.cluster = 3;
  EXPECT_EQ(r.valueCount(), 228);  // the last group is partial
  r.two_char = true;
  r.interval = 2;
  EXPECT_EQ(r.streamPrefix(), "MS00440725032");
}
}  // namespace rover_turn_assist::scip
