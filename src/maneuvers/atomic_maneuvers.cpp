#include "rover_turn_assist/maneuvers/atomic_maneuvers.h"

#include <cmath>
#include <stdexcept>

namespace rover_turn_assist::maneuvers
{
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
}  // namespace rover_turn_assist::maneuvers
