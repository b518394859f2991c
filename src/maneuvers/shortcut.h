#pragma once
/// @file Reeds-Shepp shortcutting of a path (private to the maneuvers library), and the splicing
/// the cusp repair shares.
#include <cstddef>
#include <utility>

#include "planning_context.h"

namespace rover_turn_assist::maneuvers
{
/// Greedily replaces stretches between segment boundaries by the single Reeds-Shepp curve between
/// them where that curve is collision-free and lowers length + cusp penalty, repeated while it pays.
Path shortcutAll(const PlanningContext& ctx, Path path);

/// Costs of segments i..j-1 of path and of mid in their place (mid joins their ends), the cusps
/// at both joins included.
std::pair<double, double> replacementCosts(const PlanningContext& ctx, const Path& path, std::size_t i, std::size_t j,
                                           const Path& mid);

/// path with segments i..j-1 replaced by mid.
Path splice(const PlanningContext& ctx, const Path& path, std::size_t i, std::size_t j, const Path& mid);
}  // namespace rover_turn_assist::maneuvers
