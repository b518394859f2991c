#pragma once
/// @file Filling the unknown cells between the scan lines of one sweep (filter type fill_gaps).
#include <memory>
#include <vector>

#include "rover_turn_assist/elevation/filters.h"

namespace rover_turn_assist::elevation
{
/// A tilting scanner leaves rows of points on the ground that grow apart with range (at 1 deg
/// per scan and 0.35 m laser height: 6 cm at 1 m, 12 cm at 1.5 m). An unknown cell between two
/// known cells of the same row, column or diagonal at most max_gap_m apart is filled by linear
/// interpolation between them, using the direction with the shortest such gap. Ends differing
/// by more than max_difference_m bound a shadow (behind an obstacle) or an edge, not a sampling
/// gap: that gap stays unknown. Only input cells bracket (a filled cell never bridges another
/// gap); cells outside every bracket stay unknown, so the edge of the seen area does not grow.
/// @param out resized to in.size(). @throw DataError if in does not match the geometry.
void fillScanGaps(const GridGeometry& geometry, const std::vector<float>& in, double max_gap_m, double max_difference_m,
                  std::vector<float>& out);

/// Why each cell is known or unknown after the filter chain (layer::KNOWLEDGE values): MEASURED
/// where the sweep put points (count > 0), INTERPOLATED where the chain filled a height without
/// points (between scan lines, holes, certainty fill), BETWEEN_LINES where a cell is still unknown
/// but lies between two measured cells of one row, column or diagonal at most between_lines_max_m
/// apart whose heights differ by at most max_difference_m (smooth ground the scan lines were too
/// far apart to fill: a finer sweep spacing would show it), NEVER_SEEN otherwise.
/// @throw DataError if a layer does not match the geometry.
std::vector<float> knowledgeLayer(const GridGeometry& geometry, const std::vector<float>& count,
                                  const std::vector<float>& filtered, double between_lines_max_m,
                                  double max_difference_m);

/// The fill_gaps filter: params {max_gap_m (0.15), max_height_difference_m (0.05)}.
std::unique_ptr<MapFilter> makeFillGapsFilter();
}  // namespace rover_turn_assist::elevation
