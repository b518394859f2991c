#pragma once
/// @file Cusp repair (private to the maneuvers library): the stretch around each cusp searched again.
#include "planning_context.h"

namespace rover_turn_assist::maneuvers
{
/// A reversal transfer leaves a cusp where a wider forward swing would do, which no single
/// Reeds-Shepp curve between segment boundaries finds. Searches the stretch around each cusp
/// again (the lattice search, whose cost counts the cusp penalty) and keeps what is cheaper.
Path repairCusps(const PlanningContext& ctx, const Path& path);
}  // namespace rover_turn_assist::maneuvers
