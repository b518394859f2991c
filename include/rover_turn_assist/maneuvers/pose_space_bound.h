#pragma once
/// @file A lower bound on the length of collision-free paths that looks at positions and headings
/// together.
///
/// The disc and heading masks (lower_bound.h) rule a cell out one position at a time, so they
/// keep a gap open where the rectangle fits at some heading at every point but cannot turn from
/// one to the next (a kink between two buildings). This bound also follows which poses connect:
/// in windows around the bends of the current shortest path it flood-fills the free poses
/// (1 cm x 1 deg probes) from the window's rim, closes the cells no such pose reaches, and plans
/// again, until the path bends only where windows have been looked at (docs/maneuvers.md,
/// "Lower bound").
#include <map>
#include <utility>

#include "rover_turn_assist/maneuvers/lower_bound.h"

namespace rover_turn_assist::maneuvers
{
class PoseSpaceBound
{
public:
  /// Makes the heading mask (about a second on a street map). The checker must outlive this.
  PoseSpaceBound(const FootprintChecker& checker, const VehicleModel& vehicle);

  /// Lower bound on the length of every path from start to goal whose footprint is collision-free
  /// at every pose (continuously, which the sampled checker's accepted paths are up to a sample
  /// step). Seconds per query: a yardstick for the benchmark. Start and goal must be free poses.
  LengthLowerBound bound(const Pose2& start, const Pose2& goal);

  /// Windows flood-filled so far (results without start or goal inside are kept for later queries).
  int windowsAnalysed() const { return windows_analysed_; }

private:
  struct Window
  {
    int cx0, cy0, cx1, cy1;  ///< cells [cx0, cx1) x [cy0, cy1)
  };
  /// Cells of the window that no free pose reached from its rim (or from start / goal inside it).
  std::vector<std::pair<int, int>> unreachedCells(const Window& w, const Pose2& start, const Pose2& goal) const;

  const FootprintChecker& checker_;
  VehicleModel vehicle_;
  ReferencePoint ref_;
  BlockedMask headings_;
  int sub_;                                        ///< probes per cell side
  double probe_m_;                                 ///< probe width
  std::optional<FootprintChecker> probe_, block_;  ///< shrunk for a probe, and for 2 x 2 of them x 2 bins
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> cache_;  ///< by window centre node
  int windows_analysed_ = 0;
};
}  // namespace rover_turn_assist::maneuvers
