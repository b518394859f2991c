#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/clock_offset.h"

namespace rover_turn_assist::scip
{
namespace
{
constexpr double WRAP_S = 16777.216;

// A simulated sensor clock: sensor_s = (host_s - zero_s) * (1 + drift) + initial_s, 24-bit ms.
struct SensorClock
{
  double zero_s = 0.0;
  double initial_s = 0.0;
  double drift = 0.0;
  double sensorS(double host_s) const { return (host_s - zero_s) * (1.0 + drift) + initial_s; }
  std::uint32_t raw(double host_s) const
  {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::floor(sensorS(host_s) * 1000.0)) & 0xFFFFFF);
  }
  // Host time at which the unwrapped sensor clock reads sensor_s.
  double hostOf(double sensor_s) const { return (sensor_s - initial_s) / (1.0 + drift) + zero_s; }
};

void sync(ClockOffsetEstimator& est, const SensorClock& clock, double host_s)
{
  // Round trips of 8, 2 and 5 ms; the sensor answers at varying points inside them.
  const double rtts[] = {0.008, 0.002, 0.005};
  const double where[] = {0.9, 0.3, 0.1};
  for (int i = 0; i < 3; ++i)
  {
    const double sent = host_s + i * 0.02;
    est.addSyncSample(clock.raw(sent + where[i] * rtts[i]), sent, sent + rtts[i]);
  }
  est.finishSync();
}
}  // namespace

TEST(ClockOffset, SyncUsesTheShortestRoundTripAndBoundsTheError)
{
  SensorClock clock;
  clock.zero_s = 500.0;
  clock.initial_s = 12.3456;
  ClockOffsetEstimator est;
  EXPECT_FALSE(est.synchronized());
  EXPECT_THROW(est.finishSync(), DataError);
  sync(est, clock, 510.0);
  ASSERT_TRUE(est.synchronized());
  EXPECT_NEAR(est.syncErrorBoundS(), 0.002, 1e-9);
  const double true_offset = clock.zero_s - clock.initial_s;
  EXPECT_LE(std::fabs(est.offsetS() - true_offset), est.syncErrorBoundS());
  bool reset = true;
  const double step0 = est.observeScan(clock.raw(520.0), 520.08, reset);
  EXPECT_FALSE(reset);
  EXPECT_LE(std::fabs(step0 - 520.0), est.syncErrorBoundS());
}

TEST(ClockOffset, MappingIsContinuousAcrossThe24BitWrap)
{
  SensorClock clock;
  clock.zero_s = 0.0;
  clock.initial_s = WRAP_S - 3.0;  // wraps 3 s after sync
  ClockOffsetEstimator est;
  sync(est, clock, 0.0);
  for (double t = 0.1; t < 8.0; t += 0.1)
  {
    bool reset = true;
    const double mapped = est.observeScan(clock.raw(t), t + 0.075, reset);
    EXPECT_FALSE(reset) << t;
    EXPECT_NEAR(mapped, t, 0.0021) << t;
  }
  EXPECT_EQ(est.wraps(), 1);
}

TEST(ClockOffset, DetectsAClockReset)
{
  SensorClock clock;
  clock.initial_s = 3600.0;
  ClockOffsetEstimator est;
  sync(est, clock, 0.0);
  bool reset = false;
  est.observeScan(clock.raw(1.0), 1.075, reset);
  EXPECT_FALSE(reset);
  SensorClock after_rs;  // RS restarts the timer at 0
  after_rs.zero_s = 2.0;
  est.observeScan(after_rs.raw(2.5), 2.575, reset);
  EXPECT_TRUE(reset);
  est.reset();
  EXPECT_FALSE(est.synchronized());
  EXPECT_THROW(est.observeScan(0, 3.0, reset), DataError);
}

TEST(ClockOffset, TracksDriftFromScanLatencies)
{
  SensorClock clock;
  clock.initial_s = 100.0;
  clock.drift = 300e-6;  // a sensor clock running 300 ppm fast
  ClockOffsetEstimator est;
  sync(est, clock, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.0, 0.004);
  double last_error = 0.0;
  double uncorrected_error = 0.0;
  for (int k = 1; k <= 1200; ++k)  // two minutes at 10 Hz
  {
    const double step0_host = k * 0.1;
    const double receipt = step0_host + 0.075 + jitter(rng);
    bool reset = true;
    const double mapped = est.observeScan(clock.raw(step0_host), receipt, reset);
    ASSERT_FALSE(reset);
    last_error = mapped - step0_host;
    uncorrected_error = clock.sensorS(step0_host) + est.offsetS() - step0_host;
  }
  EXPECT_GT(std::fabs(uncorrected_error), 0.03);  // 300 ppm over 120 s = 36 ms without tracking
  EXPECT_LT(std::fabs(last_error), 0.004);
  EXPECT_NEAR(est.driftRate(), -300e-6, 60e-6);
}
}  // namespace rover_turn_assist::scip
