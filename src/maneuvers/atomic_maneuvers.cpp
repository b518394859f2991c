#include "rover_turn_assist/maneuvers/atomic_maneuvers.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rover_turn_assist::maneuvers
{
namespace
{
// Heading to drive a leg with: along it or reversed, whichever needs the smaller rotation first.
std::vector<double> legHeadings(double yaw, double psi)
{
  const double back = wrapAngle(psi + M_PI);
  if (std::abs(wrapAngle(psi - yaw)) <= std::abs(wrapAngle(back - yaw)))
    return {psi, back};
  return {back, psi};
}
}  // namespace

Path turnManeuver(const VehicleModel& vehicle, const Pose2& start, double delta_rad, int pieces, bool reverse_arcs)
{
  if (pieces < 1)
    throw std::invalid_argument("turnManeuver: pieces must be >= 1");
  if (!(std::abs(delta_rad) <= M_PI + 1e-12))
    throw std::invalid_argument("turnManeuver: |delta| must be <= pi");
  const double rho = vehicle.min_radius_m;
  const double sign = delta_rad >= 0.0 ? 1.0 : -1.0;
  const double piece = std::abs(delta_rad) / pieces;
  // Arcs add heading in the requested sense: forward-left (or reverse-right) for delta > 0.
  const double gear = reverse_arcs ? -1.0 : 1.0;
  const double k = sign * gear / rho;
  const double straight = -gear * 2.0 * rho * std::sin(0.5 * piece);
  PathBuilder b(start, vehicle.wheelbase_m);
  b.drive(k, gear * rho * 0.5 * piece);
  for (int i = 0; i < pieces; ++i)
  {
    b.drive(0.0, straight);
    b.drive(k, gear * rho * (i + 1 < pieces ? piece : 0.5 * piece));
  }
  return b.path();
}

Path shiftManeuver(const VehicleModel& vehicle, const Pose2& start, double forward_m, double left_m, bool reverse_arcs,
                   bool straight_first)
{
  const double rho = vehicle.min_radius_m;
  const double d = std::abs(left_m);
  const double dtheta = std::acos(2.0 * rho / (2.0 * rho + d));
  const double gear = reverse_arcs ? -1.0 : 1.0;
  // Forward arcs left-then-right shift to the right (planning.md 2.4). Driving that maneuver
  // backwards from its end (reverse right, forward straight, reverse left) shifts to the left, so
  // the first arc turns the same way in both gears.
  const double first = left_m < 0.0 ? 1.0 : -1.0;
  PathBuilder b(start, vehicle.wheelbase_m);
  if (straight_first)
    b.drive(0.0, forward_m);
  if (d > 0.0)
  {
    b.drive(first / rho, gear * rho * dtheta);
    b.drive(0.0, -gear * 2.0 * rho * std::tan(dtheta));
    b.drive(-first / rho, gear * rho * dtheta);
  }
  if (!straight_first)
    b.drive(0.0, forward_m);
  return b.path();
}

Path straightTo(const VehicleModel& vehicle, const Pose2& from, double heading, const Point2& to)
{
  const double dist = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
  const double along = (to.x_m - from.x_m) * std::cos(heading) + (to.y_m - from.y_m) * std::sin(heading);
  return PathBuilder({from.x_m, from.y_m, heading}, vehicle.wheelbase_m).drive(0.0, along >= 0 ? dist : -dist).path();
}

std::optional<Path> rotateTo(const ManeuverFit& fit, const Pose2& pose, double target_yaw)
{
  const double delta = wrapAngle(target_yaw - pose.yaw_rad);
  if (std::abs(delta) < 1e-9)
    return Path{};
  for (int pieces = 1; pieces <= fit.max_turn_pieces; ++pieces)
    for (bool reverse_arcs : {false, true})
    {
      Path p = turnManeuver(fit.vehicle, pose, delta, pieces, reverse_arcs);
      if (fit.checker.pathFree(p))
        return p;
    }
  return std::nullopt;
}

std::optional<Path> shiftTo(const ManeuverFit& fit, const Pose2& pose, const Point2& target)
{
  const double dx = target.x_m - pose.x_m, dy = target.y_m - pose.y_m;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double forward = dx * c + dy * s, left = -dx * s + dy * c;
  for (bool straight_first : {true, false})
    for (bool reverse_arcs : {false, true})
    {
      Path p =
          shiftManeuver(fit.vehicle, pose, forward, std::abs(left) < 1e-9 ? 0.0 : left, reverse_arcs, straight_first);
      if (fit.checker.pathFree(p))
        return p;
    }
  return std::nullopt;
}

std::optional<Path> turnToFace(const ManeuverFit& fit, const Pose2& at, const Point2& to)
{
  if (std::hypot(to.x_m - at.x_m, to.y_m - at.y_m) <= SAME_POINT_M)
    return Path{};
  for (double t : legHeadings(at.yaw_rad, std::atan2(to.y_m - at.y_m, to.x_m - at.x_m)))
    if (auto rot = rotateTo(fit, at, t))
      return rot;
  return std::nullopt;
}

std::optional<Path> turnAndDrive(const ManeuverFit& fit, const Pose2& from, const Point2& to)
{
  if (std::hypot(to.x_m - from.x_m, to.y_m - from.y_m) <= SAME_POINT_M)
    return Path{};
  for (double heading : legHeadings(from.yaw_rad, std::atan2(to.y_m - from.y_m, to.x_m - from.x_m)))
  {
    if (!fit.checker.pathFree(straightTo(fit.vehicle, from, heading, to)))  // cheaper than the turn: test it first
      continue;
    const auto rot = rotateTo(fit, from, heading);
    if (!rot)
      continue;
    Path straight = straightTo(fit.vehicle, rot->empty() ? from : rot->endPose(), heading, to);
    if (fit.checker.pathFree(straight))
      return PathBuilder(from, fit.vehicle.wheelbase_m).append(*rot).append(straight).path();
  }
  return std::nullopt;
}

std::optional<Path> sevenAtomicManeuver(const ManeuverFit& fit, const Pose2& from, const Pose2& to)
{
  const auto leg = turnAndDrive(fit, from, {to.x_m, to.y_m});
  if (!leg)
    return std::nullopt;
  const auto rot = rotateTo(fit, leg->empty() ? from : leg->endPose(), to.yaw_rad);
  if (!rot)
    return std::nullopt;
  return PathBuilder(from, fit.vehicle.wheelbase_m).append(*leg).append(*rot).path();
}

std::optional<Path> sixAtomicManeuver(const ManeuverFit& fit, const Pose2& from, const Pose2& to)
{
  const auto sh = shiftTo(fit, from, {to.x_m, to.y_m});
  if (!sh)
    return std::nullopt;
  PathBuilder b(from, fit.vehicle.wheelbase_m);
  b.append(*sh);
  const auto rot = rotateTo(fit, b.pose(), to.yaw_rad);
  if (!rot)
    return std::nullopt;
  return b.append(*rot).path();
}
}  // namespace rover_turn_assist::maneuvers
