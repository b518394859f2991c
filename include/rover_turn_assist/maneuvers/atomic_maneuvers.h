#pragma once
/// @file Thesis 4.2 atomic maneuvers with the corrected formulas of shared/reference/planning.md 2.1/2.4,
/// and their combinations (4.2.3: the 6-atomic shift + turn, the 7-atomic turn + straight + turn)
/// fitted into a map.
#include <optional>

#include "rover_turn_assist/maneuvers/footprint_checker.h"
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
/// Points closer than this are one point [m]: a leg that short has no direction.
constexpr double SAME_POINT_M = 1e-3;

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

/// The map a maneuver must fit into: the rover, the map's footprint checker, and how many
/// repetitions of the turning maneuver may be tried (>= 1).
struct ManeuverFit
{
  const VehicleModel& vehicle;
  const FootprintChecker& checker;
  int max_turn_pieces;
};

/// Straight from the pose's position to `to` with the given heading (forward or reverse, whichever
/// reaches `to`); not checked against the map.
Path straightTo(const VehicleModel& vehicle, const Pose2& from, double heading, const Point2& to);

/// Turning maneuver to target_yaw at the pose's position that is collision-free: fewest
/// repetitions first, both gear variants. An empty path if the heading is already target_yaw;
/// nullopt if every variant collides.
std::optional<Path> rotateTo(const ManeuverFit& fit, const Pose2& pose, double target_yaw);

/// Shifting maneuver from the pose to the target position (heading kept) that is collision-free:
/// the straight first, then after, both gear variants; nullopt if every variant collides.
std::optional<Path> shiftTo(const ManeuverFit& fit, const Pose2& pose, const Point2& target);

/// Turn on the spot to face `to` or its reverse, whichever needs the smaller rotation first (the
/// heading kept if `to` is at the pose).
std::optional<Path> turnToFace(const ManeuverFit& fit, const Pose2& at, const Point2& to);

/// The 7-atomic maneuver's rotate-move part: turn at the pose to face `to` (or its reverse: the
/// straight is then driven backwards) and drive there; nullopt if every variant collides.
std::optional<Path> turnAndDrive(const ManeuverFit& fit, const Pose2& from, const Point2& to);

/// The 7-atomic maneuver (thesis 4.2.3, rotate-move-rotate): turnAndDrive to the target's position,
/// then turn to its heading. Along a holonomic path each leg's last turn is the next leg's first,
/// so the seven_atomic method chains turnAndDrive and ends with this maneuver at the goal.
std::optional<Path> sevenAtomicManeuver(const ManeuverFit& fit, const Pose2& from, const Pose2& to);

/// The 6-atomic maneuver (thesis 4.2.3): shift to the target's position, then turn to its heading.
/// Along a holonomic path the six_atomic method turns to face the next leg instead, and ends
/// with this maneuver at the goal.
std::optional<Path> sixAtomicManeuver(const ManeuverFit& fit, const Pose2& from, const Pose2& to);
}  // namespace rover_turn_assist::maneuvers
