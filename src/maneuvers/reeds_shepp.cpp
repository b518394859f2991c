#include "rover_turn_assist/maneuvers/reeds_shepp.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <map>
#include <memory>
#include <stdexcept>

namespace rover_turn_assist::maneuvers
{
namespace
{
using RS = ompl::base::ReedsSheppStateSpace;

// Building an OMPL state space allocates and names its components, which costs far more than one
// Reeds-Shepp solution: each thread keeps a space and two states per radius it uses (the
// planners use a handful of radii).
struct Solver
{
  explicit Solver(double radius_m) : space(radius_m), a(space.allocState()), b(space.allocState()) {}
  ~Solver()
  {
    space.freeState(a);
    space.freeState(b);
  }
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
  RS space;
  ompl::base::State* a;
  ompl::base::State* b;
};

RS::ReedsSheppPath solve(double radius_m, const Pose2& from, const Pose2& to)
{
  constexpr std::size_t MAX_RADII = 16;
  thread_local std::map<double, std::unique_ptr<Solver>> solvers;
  auto it = solvers.find(radius_m);
  if (it == solvers.end())
  {
    if (solvers.size() >= MAX_RADII)
      solvers.clear();
    it = solvers.emplace(radius_m, std::make_unique<Solver>(radius_m)).first;
  }
  Solver& s = *it->second;
  auto* sa = s.a->as<RS::StateType>();
  auto* sb = s.b->as<RS::StateType>();
  sa->setXY(from.x_m, from.y_m);
  sa->setYaw(from.yaw_rad);
  sb->setXY(to.x_m, to.y_m);
  sb->setYaw(to.yaw_rad);
  return s.space.reedsShepp(s.a, s.b);
}
}  // namespace

double reedsSheppDistance(const Pose2& from, const Pose2& to, double radius_m)
{
  return radius_m * solve(radius_m, from, to).length();
}

Path reedsSheppPath(const VehicleModel& vehicle, const Pose2& from, const Pose2& to, double radius_m)
{
  if (!(radius_m >= vehicle.min_radius_m * (1.0 - 1e-12)))
    throw std::invalid_argument("reedsSheppPath: radius below the vehicle's minimum");
  const RS::ReedsSheppPath rs = solve(radius_m, from, to);
  PathBuilder b(from, vehicle.wheelbase_m);
  // OMPL: RS_LEFT turns counter-clockwise when driven forward; lengths are signed, unit radius.
  for (int i = 0; i < 5; ++i)
  {
    const double s = rs.length_[i] * radius_m;
    switch (rs.type_[i])
    {
      case RS::RS_LEFT: b.drive(1.0 / radius_m, s); break;
      case RS::RS_RIGHT: b.drive(-1.0 / radius_m, s); break;
      case RS::RS_STRAIGHT: b.drive(0.0, s); break;
      case RS::RS_NOP: break;
    }
  }
  return b.path();
}
}  // namespace rover_turn_assist::maneuvers
