#pragma once
/// @file Thesis 4.2 atomic maneuvers with the corrected formulas of shared/reference/planning.md 2.1/2.4.
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
/// Basic turning maneuver (4.2.1) repeated `pieces` times about the same point: arcs at minimum
/// radius of heading change delta/(2 pieces) at both ends, delta/pieces in between, joined by
/// straights of 2 rho sin(|delta|/(2 pieces)) in the opposite gear. pieces = 1 is the thesis'
/// 3-segment maneuver; more pieces keep the rover closer to the pivot (2 rho sin(|delta|/(4 pieces))).
/// The end position equals the start position, the heading changes by delta.
/// @param[in] delta_rad   heading change, |delta| <= pi
/// @param[in] reverse_arcs  false: arcs forward, straights reverse; true: the mirror variant
/// @throw std::invalid_argument if pieces < 1 or |delta| > pi
Path turnManeuver(const VehicleModel& vehicle, const Pose2& start, double delta_rad, int pieces, bool reverse_arcs);

/// Basic shifting maneuver (4.2.2, Latombe's type 1) for the lateral part of a displacement plus a
/// straight for the longitudinal part; the heading is unchanged.
/// @param[in] forward_m   displacement along the start heading [m]
/// @param[in] left_m      displacement to the left of the start heading [m]
/// @param[in] reverse_arcs  false: arcs forward, middle straight reverse; true: the mirror variant
/// @param[in] straight_first  drive the longitudinal straight before (true) or after the shift
Path shiftManeuver(const VehicleModel& vehicle, const Pose2& start, double forward_m, double left_m, bool reverse_arcs,
                   bool straight_first);
}  // namespace rover_turn_assist::maneuvers
