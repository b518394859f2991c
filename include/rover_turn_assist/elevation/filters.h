#pragma once
/// @file NaN-aware float filters on elevation layers, an in-house registry and a filter chain
/// configured as a list of {name, type, params} (ros1-style.md section 7). Implementation:
/// src/elevation/filters/, one file per filter type (named as the type), registry.cpp, chain.cpp.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/elevation/elevation_map.h"
#include "rover_turn_assist/elevation/param_map.h"

namespace rover_turn_assist::elevation
{
/// One filter of the chain. configure() is called once before apply().
class MapFilter
{
public:
  virtual ~MapFilter() = default;
  /// @throw ConfigError naming the bad or unknown parameter.
  virtual void configure(const ParamMap& params) = 0;
  /// Filter heights in [m] (row-major over map.geometry()) into out (resized). map supplies the
  /// auxiliary layers (variance, count). NaN = unknown; unknown cells stay unknown unless the
  /// filter fills holes. @throw DataError if a needed layer is missing or sizes disagree.
  virtual void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const = 0;
};

using FilterFactory = std::function<std::unique_ptr<MapFilter>()>;

/// Filter types by name (no pluginlib on Debian: a static table).
class FilterRegistry
{
public:
  /// @throw ConfigError if type is already registered.
  void add(const std::string& type, FilterFactory make);
  /// @throw ConfigError naming the type (and the known ones) if it is unknown.
  std::unique_ptr<MapFilter> create(const std::string& type) const;
  std::vector<std::string> types() const;

private:
  std::map<std::string, FilterFactory> factories_;
};

/// mean, median, convolution, weighted_convolution, spike_median_5x5, certainty, fill_holes, fill_gaps (gap_fill.h).
const FilterRegistry& builtinFilters();

/// One entry of the chain's YAML list.
struct FilterSpec
{
  std::string name;
  std::string type;
  ParamMap params;
};

/// An ordered list of configured filters: reads layer::ELEVATION, writes layer::FILTERED.
class FilterChain
{
public:
  /// An empty chain copies elevation into filtered.
  FilterChain() = default;
  /// @throw ConfigError on an empty or duplicate name, an unknown type or a bad parameter
  /// (the message names the filter).
  explicit FilterChain(const std::vector<FilterSpec>& specs, const FilterRegistry& registry = builtinFilters());
  /// Run every filter in order. @throw DataError if the map lacks a needed layer.
  void apply(ElevationMap& map) const;
  /// Run one filter of the chain (by index) from in to out, e.g. for benchmarks.
  void applyOne(std::size_t index, const ElevationMap& map, const std::vector<float>& in,
                std::vector<float>& out) const;
  std::size_t size() const { return filters_.size(); }
  const std::vector<std::string>& names() const { return names_; }

private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<MapFilter>> filters_;
};

/// Edge policy shared by the window filters (names as grid_map's edge_handling): inside = the
/// window is cropped to the map and weights renormalised; empty = cells whose window leaves
/// the map become NaN.
enum class EdgeHandling
{
  INSIDE,
  EMPTY
};

/// Weighted NaN-aware separable convolution: out = sum k_x k_y a v / sum k_x k_y a over the
/// finite neighbours, where a is a per-cell weight (NaN or 0 = ignored) and k a symmetric odd
/// 1-D kernel. Cells with a NaN value stay NaN. Used by mean, convolution and
/// weighted_convolution; public so tests and benchmarks can call it directly.
/// @param a per-cell weights, or empty for all ones.
void separableWeightedFilter(const GridGeometry& geometry, const std::vector<float>& v, const std::vector<float>& a,
                             const std::vector<float>& kernel, EdgeHandling edge, std::vector<float>& out);

/// NaN-aware k x k median (median of the finite neighbours; mean of the two middle values for
/// an even count). Cells with a NaN value stay NaN.
void medianFilter(const GridGeometry& geometry, const std::vector<float>& v, int size, EdgeHandling edge,
                  std::vector<float>& out);
}  // namespace rover_turn_assist::elevation
