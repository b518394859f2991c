#include "rover_turn_assist/sim/tilt_servo.h"

#include <algorithm>
#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::sim
{
namespace
{
// The residual oscillation after a move: 2 % of the move, at most 5 mrad (and within the
// acceleration limit, below), under an envelope that starts and ends at zero.
constexpr double OVERSHOOT_FRACTION = 0.02;
constexpr double MAX_OVERSHOOT_RAD = 0.005;
constexpr double OSCILLATIONS_PER_SETTLE = 2.0;
}  // namespace

TiltServo::TiltServo(const TiltServoLimits& limits, double angle_rad, double now_s) : limits_(limits)
{
  if (!(limits.rate_rad_s > 0.0) || !std::isfinite(limits.rate_rad_s) || !(limits.accel_rad_s2 > 0.0) ||
      !std::isfinite(limits.accel_rad_s2) || !(limits.settle_s >= 0.0) || !std::isfinite(limits.settle_s) ||
      !std::isfinite(angle_rad))
    throw ConfigError("tilt servo: slew rate and acceleration must be positive, the settle time not negative");
  move_.t0_s = move_.arrival_s = now_s;
  move_.p0_rad = move_.target_rad = angle_rad;
  previous_ = move_;
}

TiltServo::Move TiltServo::plan(double p, double v, double target, double now_s) const
{
  const double a = limits_.accel_rad_s2, vmax = limits_.rate_rad_s;
  Move m;
  m.t0_s = now_s;
  m.p0_rad = p;
  m.v0_rad_s = v;
  m.target_rad = target;
  const auto add = [&m](double duration_s, double accel) {
    if (duration_s > 0.0)
      m.phases[m.n_phases++] = {duration_s, accel};
  };
  // Moving away from the target, or too fast to stop at it: brake to rest first.
  const double stop = v * std::fabs(v) / (2.0 * a);
  if (v != 0.0 && (v * (target - p) < 0.0 || std::fabs(stop) > std::fabs(target - p)))
  {
    add(std::fabs(v) / a, -std::copysign(a, v));
    p += stop;
    v = 0.0;
  }
  const double d = std::fabs(target - p), dir = target >= p ? 1.0 : -1.0;
  const double u = std::min(std::fabs(v), vmax);  // towards the target now
  const double peak = std::sqrt(a * d + 0.5 * u * u);
  if (peak <= vmax)
  {
    add((peak - u) / a, dir * a);
    add(peak / a, -dir * a);
  }
  else
  {
    add((vmax - u) / a, dir * a);
    add((d - (vmax * vmax - u * u) / (2.0 * a) - vmax * vmax / (2.0 * a)) / vmax, 0.0);
    add(vmax / a, -dir * a);
  }
  m.arrival_s = now_s;
  for (int i = 0; i < m.n_phases; ++i)
    m.arrival_s += m.phases[i].duration_s;
  if (limits_.settle_s > 0.0)
  {
    // |oscillation''| <= amplitude * (w^2 + 8 w / S + 8 / S^2) for envelope 4x(1-x), x = s / S.
    const double S = limits_.settle_s, w = 2.0 * M_PI * OSCILLATIONS_PER_SETTLE / S;
    const double within_accel = a / (w * w + 8.0 * w / S + 8.0 / (S * S));
    m.overshoot_rad =
        std::copysign(std::min({OVERSHOOT_FRACTION * std::fabs(target - m.p0_rad), MAX_OVERSHOOT_RAD, within_accel}),
                      target - m.p0_rad);
  }
  return m;
}

TiltServo::State TiltServo::stateOf(const Move& m, double t_s) const
{
  double tau = t_s - m.t0_s;
  if (tau <= 0.0)
    return {m.p0_rad, m.v0_rad_s};
  double p = m.p0_rad, v = m.v0_rad_s;
  for (int i = 0; i < m.n_phases; ++i)
  {
    const double dt = std::min(tau, m.phases[i].duration_s), acc = m.phases[i].accel_rad_s2;
    p += v * dt + 0.5 * acc * dt * dt;
    v += acc * dt;
    tau -= dt;
    if (tau <= 0.0)
      return {p, v};
  }
  const double S = limits_.settle_s;
  if (!(S > 0.0) || tau >= S)
    return {m.target_rad, 0.0};
  const double x = tau / S, w = 2.0 * M_PI * OSCILLATIONS_PER_SETTLE / S;
  const double env = 4.0 * x * (1.0 - x), env_rate = 4.0 * (1.0 - 2.0 * x) / S;
  return {m.target_rad + m.overshoot_rad * env * std::sin(w * tau),
          m.overshoot_rad * (env_rate * std::sin(w * tau) + env * w * std::cos(w * tau))};
}

void TiltServo::command(double target_rad, double now_s)
{
  const State s = stateOf(moveAt(now_s), now_s);
  previous_ = move_;
  move_ = plan(s.p_rad, s.v_rad_s, target_rad, now_s);
}

double TiltServo::angleAt(double t_s) const { return stateOf(moveAt(t_s), t_s).p_rad; }
double TiltServo::velocityAt(double t_s) const { return stateOf(moveAt(t_s), t_s).v_rad_s; }
bool TiltServo::moving(double t_s) const { return t_s < move_.arrival_s + limits_.settle_s; }
}  // namespace rover_turn_assist::sim
