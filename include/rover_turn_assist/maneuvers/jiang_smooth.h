#pragma once
/// @file Jiang, Seneviratne & Earles' smooth path construction as the thesis describes it (§4.3):
/// configurations laid along a holonomic path, the largest steering angle its local free space
/// allows at each (eq. 4.4 and the inequality after it), and direct, indirect or reversal
/// transfers between adjacent configurations. Step by step in docs/maneuvers.md ("Jiang et al.").
#include <cstddef>
#include <string>
#include <vector>

#include "rover_turn_assist/maneuvers/footprint_checker.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
/// How a transfer between two adjacent configurations moves (thesis §4.3.4).
enum class TransferKind
{
  Direct,    ///< forward; the curvature (the path's second derivative) never changes sign
  Indirect,  ///< forward; the curvature changes sign (an S-shape)
  Reversal   ///< contains reverse motion (movements in opposite directions)
};
/// "direct", "indirect", "reversal".
const char* toString(TransferKind kind);

struct JiangConfig
{
  int max_subdivision_depth = 5;  ///< halvings of a blocked transfer before a reversal is tried, 0..8
  int max_reversal_swings = 12;   ///< most full-lock swings (one cusp each) of a reversal, 1..64
};
/// @throw ConfigError naming the bad field.
void validate(const JiangConfig& config);

/// A configuration q_i laid on the holonomic path.
struct JiangConfiguration
{
  Pose2 pose;
  double path_s_m = 0.0;      ///< arc length along the holonomic path [m]
  double d_min_m = 0.0;       ///< smallest free width across the path near it (capped, see freeWidthM) [m]
  double steering_rad = 0.0;  ///< largest steering angle D_min allows (largestSteeringRad)
};

struct JiangTransfer
{
  std::size_t from = 0;  ///< index into JiangReport::configurations
  std::size_t to = 0;
  TransferKind kind = TransferKind::Direct;
  double steering_rad = 0.0;  ///< largest steering its arcs use: the limit, or a gentler retry (reversals: full lock)
  double length_m = 0.0;
  int cusps = 0;  ///< direction changes inside the transfer
};

struct JiangReport
{
  std::vector<JiangConfiguration> configurations;  ///< in path order, start first, goal last
  std::vector<JiangTransfer> transfers;            ///< transfers[i] joins configurations i and i + 1
};

struct JiangResult
{
  bool ok = false;
  Path path;                        ///< start -> goal when ok
  JiangReport report;               ///< of the holonomic path used (of the last one tried on failure)
  std::size_t holonomic_index = 0;  ///< which of the paths given was used (0-based)
  std::string message;              ///< "jiang: holonomic path 2/3, 4 direct, ..." or every path's failure reason
};

/// Swept width of the rover turning at steering angle alpha (thesis eq. 4.4, corrected; see
/// docs/maneuvers.md): rho_max - rho_min of the annulus its footprint sweeps [m]. 2b for alpha = 0.
double sweptWidthM(const VehicleModel& vehicle, double steering_rad);
/// Largest steering angle in [0, max_steering_rad] with D_min - w_s(alpha) > 0, in closed form;
/// a negative value if even straight motion does not fit (D_min <= 2b).
double largestSteeringRad(const VehicleModel& vehicle, double d_min_m);
/// D_min at (x, y): the free width between the obstacles on either side along the unit normal
/// (nx, ny), each side marched in steps of step_m and capped at cap_m [m].
double freeWidthM(const FootprintChecker& checker, double x_m, double y_m, double nx, double ny, double cap_m,
                  double step_m);

/// Shortest collision-free forward transfer between two configurations at turning radius radius_m
/// (Dubins words: LSL, RSR, LSR, RSL, LRL, RLR), classified as Direct or Indirect by its
/// curvature signs. Empty if no word is free.
Path forwardTransfer(const VehicleModel& vehicle, const FootprintChecker& checker, const Pose2& from, const Pose2& to,
                     double radius_m);

/// Smooth path along one holonomic path (base_link positions at its ends, as toBaseLinkWaypoints
/// gives). Deterministic; every path returned with ok starts at start, ends at goal (1e-6 m),
/// keeps |curvature| <= 1/rho and is collision-free at every checker sample.
/// @throw DataError if a pose or waypoint is not finite or the path has fewer than 2 points.
/// @throw ConfigError if the configuration is invalid.
JiangResult jiangSmooth(const VehicleModel& vehicle, const FootprintChecker& checker, const Pose2& start,
                        const Pose2& goal, const Waypoints& holonomic, const JiangConfig& config = {});
/// Tries the holonomic paths in order (shortest first, e.g. the planner's Yen alternatives) and
/// returns the first that works; on failure the message lists every path's reason.
/// @throw DataError, ConfigError as jiangSmooth().
JiangResult jiangSmoothAlternatives(const VehicleModel& vehicle, const FootprintChecker& checker, const Pose2& start,
                                    const Pose2& goal, const std::vector<Waypoints>& holonomic_paths,
                                    const JiangConfig& config = {});
}  // namespace rover_turn_assist::maneuvers
