#pragma once
/// @file Exact-cell-decomposition planner for the equivalent holonomic robot (thesis 4.3.2, 4.4).
/// This is the API the Ackermann customiser builds on; the planning area may extend it.
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"

namespace rover_turn_assist::planning
{
struct PlannerConfig
{
  double robot_radius_m = 0.30;   ///< obstacles are grown by this radius (configuration space)
  bool unknown_is_obstacle = true;
  int lethal_threshold = 50;      ///< cells with a value >= this are obstacles
};
/// @throw ConfigError naming the bad field.
void validate(const PlannerConfig& config);

enum class PlanError
{
  Ok,
  StartInvalid,
  GoalInvalid,
  StartInObstacle,
  GoalInObstacle,
  NoPath,
  NoMap
};
const char* toString(PlanError error);

struct Point2
{
  double x_m = 0.0;
  double y_m = 0.0;
};

struct HolonomicPath
{
  std::vector<Point2> waypoints;  ///< start, cell-boundary midpoints / centroids, goal
  std::vector<int> cells;         ///< the cell sequence the path runs through
  double length_m = 0.0;
};

struct PlanResult
{
  PlanError error = PlanError::NoMap;
  std::string message;             ///< for a person: why it failed
  std::vector<HolonomicPath> paths;  ///< shortest first, then alternatives through other cell sequences
};

class CellDecompositionPlanner
{
public:
  explicit CellDecompositionPlanner(const PlannerConfig& config);
  ~CellDecompositionPlanner();
  /// Build the configuration space, the decomposition and the adjacency graph.
  /// @throw DataError if the grid is inconsistent (zero size, wrong data length).
  void setMap(const common::OccupancyGrid& grid);
  bool hasMap() const;
  /// Plan from start to goal (map frame, metres); the decomposition is reused between calls.
  PlanResult plan(const Point2& start, const Point2& goal, int alternatives) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
}  // namespace rover_turn_assist::planning
