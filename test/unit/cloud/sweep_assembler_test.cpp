#include "rover_turn_assist/cloud/sweep_assembler.h"

#include <gtest/gtest.h>

#include "rover_turn_assist/common/errors.h"

namespace rc = rover_turn_assist::cloud;

namespace
{
constexpr std::uint64_t MS = 1000000;

std::vector<rc::SweepPoint> points(int n, float marker)
{
  std::vector<rc::SweepPoint> v(n);
  for (int i = 0; i < n; ++i)
  {
    v[i].x = marker;
    v[i].time_offset_s = 0.001f * i;
  }
  return v;
}

rc::SweepSpec spec(std::uint32_t id, std::uint64_t start, std::uint64_t end, std::uint32_t count)
{
  rc::SweepSpec s;
  s.sweep_id = id;
  s.start_ns = start;
  s.end_ns = end;
  s.scan_count = count;
  return s;
}
}  // namespace

TEST(SweepAssembler, EmitsASweepOnceAllItsScansArrived)
{
  rc::SweepAssembler a(rc::SweepAssembler::Config{});
  a.addScan(900 * MS, points(2, -1));  // before the sweep: discarded
  a.addScan(1000 * MS, points(4, 0));
  a.addScan(1100 * MS, points(4, 1));
  a.addScan(1300 * MS, points(4, 3));
  a.addSweep(spec(7, 1000 * MS, 1500 * MS, 4), 1500 * MS);
  EXPECT_TRUE(a.poll(1500 * MS).empty());  // the last scan is still waiting for its transform
  a.addScan(1200 * MS, points(4, 9));      // arrives out of order
  a.addScan(1600 * MS, points(4, 5));      // next sweep
  auto out = a.poll(1510 * MS);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].spec.sweep_id, 7u);
  EXPECT_EQ(out[0].scans_used, 4u);
  ASSERT_EQ(out[0].points.size(), 16u);
  EXPECT_FLOAT_EQ(out[0].points[0].x, 0.0f);
  EXPECT_FLOAT_EQ(out[0].points[4].x, 1.0f);
  EXPECT_FLOAT_EQ(out[0].points[8].x, 9.0f);  // the 1200 ms scan, sorted in
  EXPECT_FLOAT_EQ(out[0].points[12].x, 3.0f);
  // time offsets are relative to the sweep start
  EXPECT_NEAR(out[0].points[13].time_offset_s, 0.301, 1e-6);
  EXPECT_EQ(a.counters().sweeps_complete, 1u);
  EXPECT_EQ(a.counters().scans_discarded, 1u);
  EXPECT_EQ(a.bufferedScans(), 1u);
}

TEST(SweepAssembler, AnIncompleteSweepIsEmittedAfterTheWaitWithoutGuessing)
{
  rc::SweepAssembler::Config c;
  c.sweep_wait_s = 0.5;
  rc::SweepAssembler a(c);
  a.addScan(1000 * MS, points(3, 1));
  a.addSweep(spec(1, 1000 * MS, 1300 * MS, 2), 1300 * MS);
  EXPECT_TRUE(a.poll(1799 * MS).empty());
  auto out = a.poll(1800 * MS);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].scans_used, 1u);
  EXPECT_EQ(out[0].points.size(), 3u);
  EXPECT_EQ(a.counters().sweeps_incomplete, 1u);
  // The missing scan arrives after all: it is counted as late, not added to a later sweep.
  a.addScan(1100 * MS, points(3, 2));
  EXPECT_EQ(a.counters().scans_late, 1u);
  EXPECT_EQ(a.bufferedScans(), 0u);
}

TEST(SweepAssembler, BoundsItsBuffer)
{
  rc::SweepAssembler::Config c;
  c.max_buffered_scans = 2;
  rc::SweepAssembler a(c);
  for (int k = 0; k < 5; ++k)
    a.addScan(k * MS, points(1, k));
  EXPECT_EQ(a.bufferedScans(), 2u);
  EXPECT_EQ(a.counters().scans_discarded, 3u);
}

TEST(SweepAssembler, RejectsBadInput)
{
  rc::SweepAssembler::Config c;
  c.sweep_wait_s = -1.0;
  EXPECT_THROW(rc::SweepAssembler{c}, rover_turn_assist::ConfigError);
  c = rc::SweepAssembler::Config{};
  c.max_buffered_scans = 0;
  EXPECT_THROW(rc::SweepAssembler{c}, rover_turn_assist::ConfigError);
  rc::SweepAssembler a(rc::SweepAssembler::Config{});
  EXPECT_THROW(a.addSweep(spec(1, 10, 5, 1), 10), rover_turn_assist::DataError);
}
