#pragma once
/// @file A snapshot of the elevation map: named float32 layers on one axis-aligned grid.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rover_turn_assist::elevation
{
/// Layer names written by ElevationGrid::toMap(), FilterChain::apply() and computeTraversability().
namespace layer
{
inline const std::string MEAN = "mean";  ///< [m] thesis average of the point heights (fused estimate when fusing)
inline const std::string VARIANCE = "variance";  ///< [m^2] spread of the point heights (Welford, n-1; 0 for one point)
inline const std::string COUNT = "count";        ///< points accumulated in the cell
inline const std::string MIN = "min";            ///< [m] lowest point height
inline const std::string MAX = "max";            ///< [m] highest point height
inline const std::string ESTIMATE_VARIANCE =
    "estimate_variance";  ///< [m^2] variance of the height estimate (noise model)
inline const std::string GAP_FLOOR =
    "gap_floor";  ///< [m] lowest traversable elevation under an overhang (GAP cells only)
inline const std::string CEILING =
    "ceiling";  ///< [m] bottom of the surface above the cell's lowest gap (VERTICAL/GAP cells)
inline const std::string ELEVATION = "elevation";  ///< [m] class-aware height: mean, max (vertical) or gap_floor (gap)
inline const std::string FILTERED = "filtered";    ///< [m] elevation after the filter chain
inline const std::string CLASS = "class";          ///< CellClass as a float, NaN = no data
inline const std::string MOTION_VARIANCE =
    "motion_variance";  ///< [m^2] horizontal uncertainty grown by the motion since measured (fusion)
inline const std::string KNOWLEDGE = "knowledge";  ///< Knowledge as a float: where a cell's height comes from
}  // namespace layer

/// Why a cell is known or unknown, stored as floats in layer::KNOWLEDGE (never NaN). The mapper
/// publishes it as the `ground_knowledge` grid so the operator sees what the planner trusts.
enum class Knowledge : int
{
  NEVER_SEEN = 0,     ///< no ray reached the cell
  SHADOWED = 1,       ///< unknown: behind a measured surface as seen from the laser
  BETWEEN_LINES = 2,  ///< unknown: between scan lines, too far apart to fill
  MEASURED = 3,       ///< points of the latest sweep
  INTERPOLATED = 4,   ///< filled between scan lines on smooth ground
  REMEMBERED = 5,     ///< from an earlier sweep, its variance grown by the motion since
  DRIVEN_OVER = 6,    ///< under the rover's footprint along the driven path
  BOUNDED = 7,        ///< hidden in a shadow, traversable by the line-of-sight height bound
};

/// Extended elevation classes (Pfaff et al.), stored as floats in layer::CLASS.
enum class CellClass : int
{
  FROM_ABOVE = 0,   ///< point heights agree: a surface sensed from above
  VERTICAL = 1,     ///< points spread vertically without a gap the rover fits through: an obstacle
  GAP = 2,          ///< a vertical gap taller than the rover (overhang); the floor under it is used
  TRAVERSABLE = 3,  ///< set by computeTraversability() on cells that are not lethal
};

/// Grid geometry with common::OccupancyGrid's conventions: cell (cx, cy) covers
/// [origin_x + cx*res, origin_x + (cx+1)*res) x the same in y; row-major, row 0 at the lowest y.
struct GridGeometry
{
  double resolution_m = 0.01;
  int width = 0;            ///< cells along x
  int height = 0;           ///< cells along y
  double origin_x_m = 0.0;  ///< lower-left corner of cell (0,0) in the map frame
  double origin_y_m = 0.0;

  std::size_t cells() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  /// Cell containing (x, y) [m]; may lie outside the grid.
  void worldToCell(double x_m, double y_m, int& cx, int& cy) const
  {
    cx = static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m));
    cy = static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m));
  }
  double cellCenterX(int cx) const { return origin_x_m + (cx + 0.5) * resolution_m; }
  double cellCenterY(int cy) const { return origin_y_m + (cy + 0.5) * resolution_m; }
  bool operator==(const GridGeometry& o) const
  {
    return resolution_m == o.resolution_m && width == o.width && height == o.height && origin_x_m == o.origin_x_m &&
           origin_y_m == o.origin_y_m;
  }
};

/// Named float32 layers sharing one geometry; NaN = unknown. Layers keep their insertion order.
class ElevationMap
{
public:
  static constexpr float NaN = std::numeric_limits<float>::quiet_NaN();

  ElevationMap() = default;
  explicit ElevationMap(const GridGeometry& geometry) : geometry_(geometry) {}

  const GridGeometry& geometry() const { return geometry_; }
  std::string frame_id = "odom";
  /// Where the laser stood for the sweep (map frame), if known: fill_gaps leaves the laser's
  /// shadows unknown (Mapper::compute sets it from its laser argument before the chain).
  std::optional<Eigen::Vector3d> laser;
  /// fill_gaps' shadow masks by min_occluder_m (shadowCells, gap_fill.h), a cache: the first pass
  /// computes its mask (about 50 ms on 800 x 800 cells), the chain's later passes reuse it.
  /// FilterChain::apply empties it before its first filter.
  mutable std::map<double, std::vector<std::uint8_t>> fill_shadow_masks;

  /// Add a layer filled with fill, or reset an existing one to fill. @return the layer; the
  /// reference stays valid when more layers are added.
  std::vector<float>& add(const std::string& name, float fill = NaN);
  /// Add (or replace) a layer with the given cells, taking them over without a copy.
  /// @throw DataError if data does not have geometry().cells() cells.
  std::vector<float>& add(const std::string& name, std::vector<float>&& data);
  bool has(const std::string& name) const;
  /// @throw DataError naming the layer if it does not exist.
  std::vector<float>& layer(const std::string& name);
  /// @throw DataError naming the layer if it does not exist.
  const std::vector<float>& layer(const std::string& name) const;
  const std::vector<std::string>& names() const { return names_; }

  /// Value of a layer at cell (cx, cy), which must be inside. @throw DataError if the layer is missing.
  float at(const std::string& name, int cx, int cy) const
  {
    return layer(name)[static_cast<std::size_t>(cy) * geometry_.width + cx];
  }

private:
  GridGeometry geometry_;
  std::vector<std::string> names_;
  std::deque<std::vector<float>> data_;  ///< deque: add() keeps references to other layers valid
};
}  // namespace rover_turn_assist::elevation
