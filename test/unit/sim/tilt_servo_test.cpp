// The emulated tilt servo (sim/tilt_servo.h): slew rate, acceleration and settling limits, and
// what they mean for the continuous sweep's rays (the tilt between two 50 Hz telemetry samples
// against tf's linear interpolation, at the ramp's ends too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/sim/tilt_servo.h"

using rover_turn_assist::ConfigError;
using rover_turn_assist::sim::TiltServo;
using rover_turn_assist::sim::TiltServoLimits;

namespace
{
constexpr double DT = 1e-4;  // sampling of the trajectories [s]

struct Trajectory
{
  std::vector<double> t, p, v;
};

// Appends the servo's angle and velocity at the times i * DT in [t0, t1) (valid back to the last
// command but one).
void sample(const TiltServo& s, double t0, double t1, Trajectory& out)
{
  for (auto i = static_cast<long>(std::ceil(t0 / DT - 1e-9)); i * DT < t1 - 1e-12; ++i)
  {
    const double t = i * DT;
    out.t.push_back(t);
    out.p.push_back(s.angleAt(t));
    out.v.push_back(s.velocityAt(t));
  }
}

struct Extremes
{
  double max_speed = 0.0, max_accel = 0.0;
};

// Largest speed and acceleration (finite differences of the velocity); the velocity must be the
// angle's rate throughout.
Extremes extremes(const Trajectory& tr)
{
  Extremes e;
  for (std::size_t i = 1; i < tr.t.size(); ++i)
  {
    e.max_speed = std::max(e.max_speed, std::fabs(tr.v[i]));
    e.max_accel = std::max(e.max_accel, std::fabs(tr.v[i] - tr.v[i - 1]) / DT);
    EXPECT_NEAR((tr.p[i] - tr.p[i - 1]) / DT, 0.5 * (tr.v[i] + tr.v[i - 1]), 1e-3)
        << "velocity is not the angle's rate at t = " << tr.t[i];
  }
  return e;
}

Extremes extremes(const TiltServo& s, double t0, double t1)
{
  Trajectory tr;
  sample(s, t0, t1, tr);
  return extremes(tr);
}
}  // namespace

TEST(TiltServo, LongMoveAcceleratesCruisesAtTheSlewRateAndBrakes)
{
  TiltServo s({1.0, 10.0, 0.05}, 0.0, 0.0);
  s.command(-0.5, 0.0);
  // 0.1 s at 10 rad/s^2 up to 1 rad/s (0.05 rad), 0.4 s cruising, 0.1 s braking: there at 0.6 s.
  EXPECT_NEAR(s.angleAt(0.05), -0.5 * 10 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(s.angleAt(0.1), -0.05, 1e-12);
  EXPECT_NEAR(s.angleAt(0.2), -0.15, 1e-12);
  EXPECT_NEAR(s.velocityAt(0.3), -1.0, 1e-12);
  EXPECT_NEAR(s.angleAt(0.6), -0.5, 1e-9);
  EXPECT_NEAR(s.velocityAt(0.6), 0.0, 1e-9);
  EXPECT_TRUE(s.moving(0.6));
  // Settling: a small overshoot, gone after settle_s.
  double worst = 0.0;
  for (double t = 0.6; t < 0.65; t += DT)
    worst = std::max(worst, std::fabs(s.angleAt(t) + 0.5));
  EXPECT_GT(worst, 0.0);
  EXPECT_LT(worst, 0.005);
  EXPECT_EQ(s.angleAt(0.66), -0.5);
  EXPECT_FALSE(s.moving(0.66));
  const Extremes e = extremes(s, 0.0, 0.7);
  EXPECT_LE(e.max_speed, 1.0 + 1e-9);
  EXPECT_LE(e.max_accel, 10.0 * 1.001) << "the settling oscillation must keep within the acceleration limit too";
}

TEST(TiltServo, ShortMoveNeverReachesTheSlewRate)
{
  TiltServo s({1.0, 10.0, 0.0}, 0.1, 2.0);
  s.command(0.11, 2.0);
  // Triangle: half way after sqrt(d / a) = 31.6 ms at a peak of 0.316 rad/s.
  const double half = std::sqrt(0.01 / 10.0);
  EXPECT_NEAR(s.angleAt(2.0 + half), 0.105, 1e-12);
  EXPECT_NEAR(s.velocityAt(2.0 + half), 10.0 * half, 1e-12);
  EXPECT_NEAR(s.angleAt(2.0 + 2 * half), 0.11, 1e-12);
  EXPECT_FALSE(s.moving(2.0 + 2 * half + 1e-9));
}

TEST(TiltServo, ANewSetPointStartsFromTheCurrentAngleAndVelocity)
{
  TiltServo s({1.0, 10.0, 0.05}, 0.0, 0.0);
  s.command(0.5, 0.0);
  const double p = s.angleAt(0.2), v = s.velocityAt(0.2);
  ASSERT_NEAR(v, 1.0, 1e-12);
  s.command(0.0, 0.2);  // back while cruising away: brake, then return
  EXPECT_NEAR(s.angleAt(0.2), p, 1e-12);
  EXPECT_NEAR(s.velocityAt(0.2), v, 1e-12);
  EXPECT_NEAR(s.angleAt(0.3), p + 0.05, 1e-12) << "0.1 s of braking from 1 rad/s";
  EXPECT_GT(s.angleAt(0.3), s.angleAt(0.35));
  const Extremes e = extremes(s, 0.0, 1.5);
  EXPECT_LE(e.max_speed, 1.0 + 1e-9);
  EXPECT_LE(e.max_accel, 10.0 * 1.001);
  EXPECT_EQ(s.angleAt(1.5), 0.0);
  // The move before the last command is kept for the steps of a scan that began before it.
  EXPECT_NEAR(s.angleAt(0.1), 0.05, 1e-12);
}

// urg_tilt_scan_node's continuous sweep: a set-point every 20 ms along a ramp from rest at the
// sweep's start to rest at its end; the telemetry samples the angle every 20 ms (at a phase of
// its own) and tf interpolates linearly between samples. The true tilt of every ray stays within
// one set-point increment of that interpolation, at the ramp's ends as in its middle.
TEST(TiltServo, ContinuousSweepTiltFollowsTheInterpolatedTelemetry)
{
  const TiltServoLimits limits;  // the emulator's defaults
  for (const double spacing_rad : {0.25 * M_PI / 180, 1.0 * M_PI / 180})
    for (const double phase_s : {0.0, 0.007, 0.013})
    {
      const double rate = spacing_rad / 0.1, from = -0.698, to = 0.1745, period = 0.02;
      const double duration = (to - from) / rate;
      TiltServo s(limits, from, 0.0);
      Trajectory tr;
      double last = 0.0;
      for (int k = 1;; ++k)
      {
        const double t = std::min(k * period, duration);
        sample(s, last, t, tr);
        s.command(t >= duration ? to : from + rate * t, t);
        last = t;
        if (t >= duration)
          break;
      }
      const double end = duration + 0.5;
      sample(s, last, end, tr);
      const auto at = [&](double t) { return static_cast<std::size_t>(std::lround(t / DT)); };
      double worst = 0.0, worst_at = 0.0;
      for (double t0 = phase_s; at(t0 + period) < tr.t.size(); t0 += period)
      {
        const std::size_t i0 = at(t0), i1 = at(t0 + period);
        for (std::size_t i = i0; i < i1; ++i)
        {
          const double err = std::fabs(tr.p[i] - (tr.p[i0] + (tr.p[i1] - tr.p[i0]) * (i - i0) / double(i1 - i0)));
          if (err > worst)
          {
            worst = err;
            worst_at = tr.t[i];
          }
        }
      }
      SCOPED_TRACE(testing::Message() << "spacing " << spacing_rad << " rad, telemetry phase " << phase_s << " s");
      EXPECT_LT(worst, rate * period) << "worst at t = " << worst_at << " s of " << duration;
      EXPECT_NEAR(s.angleAt(end), to, 1e-9) << "the servo arrives at the sweep's end";
      const Extremes e = extremes(tr);
      EXPECT_LE(e.max_speed, limits.rate_rad_s + 1e-9);
      EXPECT_LE(e.max_accel, limits.accel_rad_s2 * 1.001);
      // The servo keeps up with the ramp: never more than a few increments behind it.
      double lag = 0.0;
      for (std::size_t i = 0; i < tr.t.size() && tr.t[i] < duration; ++i)
        lag = std::max(lag, std::fabs(tr.p[i] - (from + rate * tr.t[i])));
      std::printf(
          "spacing %.4f rad, phase %.3f s: worst deviation from the interpolation %.2e rad (increment "
          "%.2e), lag %.2e rad\n",
          spacing_rad, phase_s, worst, rate * period, lag);
      EXPECT_LT(lag, 3 * rate * period);
    }
}

TEST(TiltServo, RefusesLimitsThatAreNotPositive)
{
  const auto bad = [](TiltServoLimits l) { EXPECT_THROW(TiltServo(l, 0.0, 0.0), ConfigError); };
  TiltServoLimits l;
  l.rate_rad_s = 0.0;
  bad(l);
  l = TiltServoLimits();
  l.accel_rad_s2 = -1.0;
  bad(l);
  l = TiltServoLimits();
  l.accel_rad_s2 = NAN;
  bad(l);
  l = TiltServoLimits();
  l.settle_s = -0.1;
  bad(l);
  EXPECT_NO_THROW(TiltServo(TiltServoLimits{1.0, 10.0, 0.0}, 0.0, 0.0));
}
