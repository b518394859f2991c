#pragma once
/// @file The customiser's methods (private to the maneuvers library): one file each in this folder,
/// listed in registry.cpp. Adding a method: its enumerator in Method (maneuver_planner.h), a file
/// here defining its MethodFunction (declared below, built by cmake/maneuvers.cmake), and one line
/// in registry.cpp's METHODS (docs/maneuvers.md, "Where the code is").
#include <vector>

#include "planning_context.h"

namespace rover_turn_assist::maneuvers
{
/// A method: the request's start and goal, its holonomic paths if it uses them. It returns a
/// path or why there is none; runMethod() then checks the path against plan()'s guarantees.
using MethodFunction = Attempt (*)(const PlanningContext& ctx, const MethodRequest& request);

struct MethodEntry
{
  Method method;
  const char* name;  ///< in messages, JSON and the CLI
  MethodFunction plan;
  bool in_auto;  ///< auto tries it (in the order of the registry)
};

/// Every method, in the order auto tries them.
const std::vector<MethodEntry>& methodRegistry();

/// Runs one method; a path that breaks a guarantee of plan() becomes a failure naming the broken
/// guarantee, so a wrong path is never returned. attempt.method is the method (auto: the winner).
Attempt runMethod(const PlanningContext& ctx, Method method, const MethodRequest& request);

/// The guarantees of plan() on a candidate: a path that breaks one is dropped and the reason says
/// which ("<attempt.method>: internal check failed: ...").
void checkGuarantees(const PlanningContext& ctx, const MethodRequest& request, Attempt& attempt);

Attempt planTurn(const PlanningContext& ctx, const MethodRequest& request);         // turn.cpp
Attempt planShift(const PlanningContext& ctx, const MethodRequest& request);        // shift.cpp
Attempt planSixAtomic(const PlanningContext& ctx, const MethodRequest& request);    // six_atomic.cpp
Attempt planSevenAtomic(const PlanningContext& ctx, const MethodRequest& request);  // seven_atomic.cpp
Attempt planSmooth(const PlanningContext& ctx, const MethodRequest& request);       // smooth.cpp
Attempt planLattice(const PlanningContext& ctx, const MethodRequest& request);      // lattice.cpp
Attempt planReedsShepp(const PlanningContext& ctx, const MethodRequest& request);   // reeds_shepp.cpp
Attempt planAuto(const PlanningContext& ctx, const MethodRequest& request);         // auto.cpp

/// reeds_shepp's lattice search from start to goal, shortcut (reeds_shepp.cpp; auto runs it last,
/// bounded by the best cost so far).
Attempt searchAround(const PlanningContext& ctx, const Pose2& start, const Pose2& goal, double bound);
}  // namespace rover_turn_assist::maneuvers
