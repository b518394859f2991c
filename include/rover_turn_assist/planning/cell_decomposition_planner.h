#pragma once
/// @file Exact-cell-decomposition planner for the equivalent holonomic robot (thesis 4.3.2, 4.4).
/// This is the API the Ackermann customiser builds on; the planning area may extend it.
///
/// Method (docs/planning.md): obstacles are grown by the robot radius on the grid; the free cells of
/// the grown grid form a rectilinear polygon, whose horizontal trapezoidal (sweep) decomposition
/// consists of rectangles. Rectangles sharing a piece of a horizontal line ("portal") are adjacent.
/// A* over the portals picks a cell sequence; the path is then the shortest polyline through that
/// sequence's portals (funnel), so every leg between two portal crossings lies inside one convex
/// cell. Connectivity is 4-connectivity of the grown grid.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/common/plan_error.h"
#include "rover_turn_assist/common/point2.h"

namespace rover_turn_assist::planning
{
/// Configuration of the planner (defaults are for a bare core; the node derives the radius from the URDF).
struct PlannerConfig
{
  double robot_radius_m = 0.30;     ///< obstacles are grown by this radius (configuration space), >= 0
  bool unknown_is_obstacle = true;  ///< unknown cells (< 0) and the area outside the map are obstacles
  int lethal_threshold = 50;        ///< cells with a value >= this are obstacles, 1..100
};
/// @throw ConfigError naming the bad field.
void validate(const PlannerConfig& config);

/// Outcome of plan() (never GoalUnknown: unknown cells are obstacles or free by unknown_is_obstacle).
using common::PlanError;

/// A point in the map frame [m] (the customiser's waypoints are the same type).
using common::Point2;

/// One path of the equivalent holonomic (point) robot.
struct HolonomicPath
{
  /// Map frame, m: start, the portal corners where the path bends (kept half a grid cell from the
  /// obstacle corner), bend points half a grid cell inside a cell where a leg would follow a cell
  /// border, goal. Straight legs between consecutive waypoints are collision-free in the grown grid.
  std::vector<Point2> waypoints;
  std::vector<int> cells;  ///< the cell sequence the path runs through (indices into cells())
  double length_m = 0.0;   ///< sum of the straight legs between the waypoints
};

/// Answer of plan(): the error and, on Ok, one or more paths.
struct PlanResult
{
  PlanError error = PlanError::NoMap;
  std::string message;               ///< for a person: why it failed
  std::vector<HolonomicPath> paths;  ///< shortest first, then alternatives through other cell sequences
};

/// One cell of the decomposition: the grid cells [min_cx, max_cx] x [min_cy, max_cy] (inclusive), a
/// rectangle of free configuration space.
struct Cell
{
  int min_cx = 0;
  int max_cx = 0;
  int min_cy = 0;
  int max_cy = 0;
};

/// The boundary piece two cells share: the horizontal segment y = y_m, x in [x0_m, x1_m] (map frame).
struct Portal
{
  int below = 0;  ///< cell whose top edge holds the segment
  int above = 0;  ///< cell whose bottom edge holds the segment
  double y_m = 0.0;
  double x0_m = 0.0;
  double x1_m = 0.0;
  Point2 midpoint() const { return {0.5 * (x0_m + x1_m), y_m}; }
};

/// Paths beyond the shortest are capped at this many, so a huge request cannot hang a caller.
constexpr int MAX_ALTERNATIVES = 32;

/// Builds the decomposition once per map (setMap) and answers many start/goal queries (plan).
class CellDecompositionPlanner
{
public:
  /// @throw ConfigError if the configuration is invalid (see validate()).
  explicit CellDecompositionPlanner(const PlannerConfig& config);
  ~CellDecompositionPlanner();
  CellDecompositionPlanner(const CellDecompositionPlanner&) = delete;
  CellDecompositionPlanner& operator=(const CellDecompositionPlanner&) = delete;

  /// Build the configuration space, the decomposition and the adjacency graph. On a throw the
  /// planner has no map (hasMap() is false), so it never plans on a stale map.
  /// @throw DataError if the grid is inconsistent (zero size, wrong data length, bad resolution/origin).
  void setMap(const common::OccupancyGrid& grid);
  bool hasMap() const;
  const PlannerConfig& config() const;

  /// Plan from start to goal (map frame, metres); the decomposition is reused between calls.
  /// @param alternatives extra paths wanted beyond the shortest; clamped to [0, MAX_ALTERNATIVES].
  ///        Alternatives are the next-shortest paths through different loopless cell sequences (Yen).
  /// @return error Ok with at least one path, or the error and a message; never throws for bad points.
  PlanResult plan(const Point2& start, const Point2& goal, int alternatives) const;

  /// The grown grid the decomposition covers (same geometry as the input; values FREE or LETHAL).
  /// Empty (width 0) without a map.
  const common::OccupancyGrid& configurationSpace() const;
  /// Cells of the decomposition; empty without a map.
  const std::vector<Cell>& cells() const;
  /// Shared boundaries of adjacent cells (the edges of the adjacency graph); empty without a map.
  const std::vector<Portal>& portals() const;
  /// Index of the cell containing (x, y) in the map frame, or -1 if the point is outside the map,
  /// in an obstacle or not finite.
  int cellAt(const Point2& p) const;
  /// Centre of a cell in the map frame. @pre 0 <= cell < cells().size()
  Point2 cellCentre(int cell) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
}  // namespace rover_turn_assist::planning
