#include <cmath>

#include "methods.h"

namespace rover_turn_assist::maneuvers
{
const std::vector<MethodEntry>& methodRegistry()
{
  // auto tries them in this order (reeds_shepp's lattice search runs after all of them).
  static const std::vector<MethodEntry> METHODS{
      {Method::Turn, "turn", planTurn, true},
      {Method::Shift, "shift", planShift, true},
      {Method::ReedsShepp, "reeds_shepp", planReedsShepp, true},
      {Method::Lattice, "lattice", planLattice, true},
      // Not in auto: its cheaper paths trade length for cusps (an open-ground pair: 1.21 x the
      // Reeds-Shepp distance without a cusp instead of 1.05 with one, where auto promises 1.1 x the
      // bound) and auto's 1 cm U-turn goes from about 10 ms to 0.2 s (docs/maneuvers.md, "Jiang et al.").
      {Method::Smooth, "smooth", planSmooth, false},
      {Method::SevenAtomic, "seven_atomic", planSevenAtomic, true},
      {Method::SixAtomic, "six_atomic", planSixAtomic, true},
      {Method::Auto, "auto", planAuto, false},
  };
  return METHODS;
}

const char* toString(Method method)
{
  for (const auto& m : methodRegistry())
    if (m.method == method)
      return m.name;
  return "unknown";
}

bool parseMethod(const std::string& name, Method& method)
{
  for (const auto& m : methodRegistry())
    if (name == m.name)
    {
      method = m.method;
      return true;
    }
  return false;
}

void checkGuarantees(const PlanningContext& ctx, const MethodRequest& request, Attempt& attempt)
{
  if (!attempt.path)
    return;
  const Path& p = *attempt.path;
  const Pose2 &start = request.start, &goal = request.goal;
  auto violation = [&]() -> std::string {
    if (p.empty())
      return std::hypot(goal.x_m - start.x_m, goal.y_m - start.y_m) < 1e-6 &&
                     std::abs(wrapAngle(goal.yaw_rad - start.yaw_rad)) < 1e-6
                 ? ""
                 : "empty path";
    const Pose2 s = p.startPose(), e = p.endPose();
    if (std::hypot(s.x_m - start.x_m, s.y_m - start.y_m) > 1e-6 ||
        std::abs(wrapAngle(s.yaw_rad - start.yaw_rad)) > 1e-6)
      return "path does not start at the start pose";
    if (std::hypot(e.x_m - goal.x_m, e.y_m - goal.y_m) > 1e-3 || std::abs(wrapAngle(e.yaw_rad - goal.yaw_rad)) > 1e-3)
      return "path does not end at the goal pose";
    if (p.maxAbsCurvature1pm() > ctx.vehicle.maxCurvature1pm() * (1.0 + 1e-9))
      return "curvature above 1/rho";
    if (!ctx.checker.pathFree(p))
      return "footprint collides";
    return "";
  };
  const std::string bad = violation();
  if (bad.empty())
    return;
  attempt.reason = std::string(toString(attempt.method)) + ": internal check failed: " + bad;
  attempt.path.reset();
}

Attempt runMethod(const PlanningContext& ctx, Method method, const MethodRequest& request)
{
  for (const auto& m : methodRegistry())
    if (m.method == method)
    {
      Attempt a = m.plan(ctx, request);
      // auto checks its candidates as it runs them.
      if (method != Method::Auto)
      {
        a.method = method;
        checkGuarantees(ctx, request, a);
      }
      return a;
    }
  Attempt unknown;
  unknown.reason = "unknown method";
  return unknown;
}
}  // namespace rover_turn_assist::maneuvers
