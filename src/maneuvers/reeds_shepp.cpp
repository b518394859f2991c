#include "rover_turn_assist/maneuvers/reeds_shepp.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <memory>
#include <stdexcept>

namespace rover_turn_assist::maneuvers
{
namespace
{
using RS = ompl::base::ReedsSheppStateSpace;

RS::ReedsSheppPath solve(const RS& space, const Pose2& from, const Pose2& to)
{
  ompl::base::State* a = space.allocState();
  ompl::base::State* b = space.allocState();
  auto* sa = a->as<RS::StateType>();
  auto* sb = b->as<RS::StateType>();
  sa->setXY(from.x_m, from.y_m);
  sa->setYaw(from.yaw_rad);
  sb->setXY(to.x_m, to.y_m);
  sb->setYaw(to.yaw_rad);
  RS::ReedsSheppPath path = space.reedsShepp(a, b);
  space.freeState(a);
  space.freeState(b);
  return path;
}
}  // namespace

double reedsSheppDistance(const Pose2& from, const Pose2& to, double radius_m)
{
  const RS space(radius_m);
  return radius_m * solve(space, from, to).length();
}

Path reedsSheppPath(const VehicleModel& vehicle, const Pose2& from, const Pose2& to, double radius_m)
{
  if (!(radius_m >= vehicle.min_radius_m * (1.0 - 1e-12)))
    throw std::invalid_argument("reedsSheppPath: radius below the vehicle's minimum");
  const RS space(radius_m);
  const RS::ReedsSheppPath rs = solve(space, from, to);
  PathBuilder b(from, vehicle.wheelbase_m);
  // OMPL: RS_LEFT turns counter-clockwise when driven forward; lengths are signed, unit radius.
  for (int i = 0; i < 5; ++i)
  {
    const double s = rs.length_[i] * radius_m;
    switch (rs.type_[i])
    {
      case RS::RS_LEFT:
        b.drive(1.0 / radius_m, s);
        break;
      case RS::RS_RIGHT:
        b.drive(-1.0 / radius_m, s);
        break;
      case RS::RS_STRAIGHT:
        b.drive(0.0, s);
        break;
      case RS::RS_NOP:
        break;
    }
  }
  return b.path();
}
}  // namespace rover_turn_assist::maneuvers
