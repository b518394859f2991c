#pragma once
/// @file Filling the unknown cells between the scan lines of one sweep (filter type fill_gaps).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "rover_turn_assist/elevation/filters.h"

namespace rover_turn_assist::elevation
{
/// What a gap between scan lines may span and still be filled (filter fill_gaps' parameters).
struct GapFillLimits
{
  double max_gap_m = 0.15;         ///< longest gap between the two known ends [m]
  double max_difference_m = 0.05;  ///< ends, and any two known cells near the gap, differ by at most this [m]
  double max_slope_rad = 0.8;      ///< ends differ by at most the gap's length x tan(this): 46 deg
  /// Half-width of the square around each cell of the gap whose known cells must not differ by
  /// more than max_difference_m (an edge beside the gap) [m]; 0 = only the cell itself.
  double edge_window_m = 0.05;
};

/// A tilting scanner leaves rows of points on the ground that grow apart with range (at 1 deg
/// per scan and 0.35 m laser height: 6 cm at 1 m, 12 cm at 1.5 m). An unknown cell between two
/// known cells of the same row, column or diagonal at most max_gap_m apart is filled by linear
/// interpolation between them, using the direction with the shortest such gap. A gap is refused
/// (stays unknown) when its ends differ by more than max_difference_m or than its slope bound (a
/// step or a ramp down a face), when the known cells within edge_window_m of one of its cells
/// differ by more than max_difference_m (it borders an edge, even where its ends agree), or when
/// one of its cells is marked in shadow (non-empty, one byte per cell: a laser shadow, left to
/// the shadow stage). Only input cells bracket (a filled cell never bridges another gap); cells
/// outside every bracket stay unknown, so the edge of the seen area does not grow.
/// @param out resized to in.size(). @throw DataError if in or shadow does not match the geometry.
void fillScanGaps(const GridGeometry& geometry, const std::vector<float>& in, const GapFillLimits& limits,
                  const std::vector<std::uint8_t>& shadow, std::vector<float>& out);

/// The unknown cells of in (NaN) that lie in a laser shadow cast from laser (map frame), as 1:
/// classifyShadows (shadow.h) on in, with the cells of map that hold points (layer::COUNT > 0)
/// as the measured ones and their highest points (layer::MAX if present) as where the rays went.
/// A cell is in a shadow when the horizon over the measured cells between the laser and it
/// passes more than min_occluder_m above the measured ground beyond it, or when one of its
/// 8-neighbours is (a ray crosses a cell within half a cell of its centre). A shadow that runs
/// off the map has no ground seen beyond it and is not found (see docs/elevation.md).
/// @throw DataError if map lacks the count layer or in does not match its geometry.
std::vector<std::uint8_t> shadowCells(const ElevationMap& map, const std::vector<float>& in,
                                      const Eigen::Vector3d& laser, double min_occluder_m);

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

/// The fill_gaps filter: params {max_gap_m (0.15), max_height_difference_m (0.05), max_slope_rad
/// (0.8), edge_window_m (0.05), min_occluder_m (0.05)}. Shadows are refused only where the map
/// knows its laser (ElevationMap::laser; the mapper sets it from the sweep's laser origin); the
/// first pass's shadowCells mask is kept in ElevationMap::fill_shadow_masks and reused by a later
/// pass with the same min_occluder_m.
std::unique_ptr<MapFilter> makeFillGapsFilter();
}  // namespace rover_turn_assist::elevation
