#pragma once
/// @file The bounded lattice search (private to the maneuvers library): A* over exact primitives
/// with Reeds-Shepp shots, for reeds_shepp where the direct curve is blocked and for smooth's
/// last-resort transfers and cusp repair.
#include <limits>
#include <optional>

#include "planning_context.h"

namespace rover_turn_assist::maneuvers
{
/// A transfer the Reeds-Shepp curves cannot make: A* over exact primitives (arcs at full lock and
/// straights, both gears) on a grid of poses, with the Reeds-Shepp distance as heuristic and a
/// Reeds-Shepp shot to qb as the last piece. bound: nothing costing this much or more is wanted
/// (A* stops there). nullopt if nothing is found within max_expansions.
std::optional<Path> latticeSearch(const PlanningContext& ctx, const Pose2& qa, const Pose2& qb,
                                  int max_expansions = 4000, double bound = std::numeric_limits<double>::infinity());
}  // namespace rover_turn_assist::maneuvers
