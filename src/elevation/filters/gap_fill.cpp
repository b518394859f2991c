#include "rover_turn_assist/elevation/gap_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/shadow.h"
#include "../window_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
/// Calls f(first_cell_index, step_index_delta, steps, v0, v) for every pair of consecutive known
/// cells (finite in) of one row, column or diagonal at most max_gap_m apart with at least one
/// cell between them; step_index_delta is the index step from one cell of the line to the next.
template <typename F>
void forEachGap(const GridGeometry& g, const std::vector<float>& in, double max_gap_m, F&& f)
{
  const int w = g.width, h = g.height;
  // Each direction visits its lines' cells in increasing position while the grid is read row by
  // row: line(x, y) names the line, pos(x, y) the place on it, (sx, sy) the step along it.
  struct Direction
  {
    int sx, sy;
    int lines;
    int (*line)(int x, int y, int h);
    int (*pos)(int x, int y);
  };
  const Direction dirs[4] = {
      {1, 0, h, [](int, int y, int) { return y; }, [](int x, int) { return x; }},
      {0, 1, w, [](int x, int, int) { return x; }, [](int, int y) { return y; }},
      {1, 1, w + h - 1, [](int x, int y, int hh) { return x - y + hh - 1; }, [](int, int y) { return y; }},
      {-1, 1, w + h - 1, [](int x, int y, int) { return x + y; }, [](int, int y) { return y; }},
  };
  std::vector<int> last_pos, last_x, last_y;
  for (const Direction& d : dirs)
  {
    const double step_m = g.resolution_m * std::hypot(d.sx, d.sy);
    const int max_steps = static_cast<int>(std::floor(max_gap_m / step_m + 1e-9));
    if (max_steps < 2)
      continue;  // no cell fits between two known cells that close
    // No known cell yet on the line: far enough back that every gap from it is too long (and
    // p - NONE cannot overflow).
    const int NONE = -max_steps - 1 - std::max(w, h);
    last_pos.assign(static_cast<std::size_t>(d.lines), NONE);
    last_x.assign(last_pos.size(), 0);
    last_y.assign(last_pos.size(), 0);
    const long delta = static_cast<long>(d.sy) * w + d.sx;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        const float v = in[static_cast<std::size_t>(y) * w + x];
        if (!std::isfinite(v))
          continue;
        const auto l = static_cast<std::size_t>(d.line(x, y, h));
        const int p = d.pos(x, y);
        const int steps = p - last_pos[l];
        if (steps >= 2 && steps <= max_steps)
        {
          const std::size_t first = static_cast<std::size_t>(last_y[l]) * w + last_x[l];
          f(first, delta, steps, static_cast<float>(steps * step_m), in[first], v);
        }
        last_pos[l] = p;
        last_x[l] = x;
        last_y[l] = y;
      }
  }
}
}  // namespace

void fillScanGaps(const GridGeometry& g, const std::vector<float>& in, const GapFillLimits& limits,
                  const std::vector<std::uint8_t>& shadow, std::vector<float>& out)
{
  if (in.size() != g.cells())
    throw DataError("fill_gaps: " + std::to_string(in.size()) + " heights for " + std::to_string(g.cells()) + " cells");
  if (!shadow.empty() && shadow.size() != g.cells())
    throw DataError("fill_gaps: shadow mask of " + std::to_string(shadow.size()) + " cells for " +
                    std::to_string(g.cells()));
  out = in;
  // An edge beside a cell: the known heights within the window around it span more than a step
  // (NaN is ignored; a window without known cells spans -inf).
  const int r = static_cast<int>(std::floor(limits.edge_window_m / g.resolution_m + 1e-9));
  std::vector<float> lowest, negated(in.size()), highest;
  detail::windowMin(in, g.width, g.height, r, lowest);
  std::transform(in.begin(), in.end(), negated.begin(), [](float v) { return -v; });
  detail::windowMin(negated, g.width, g.height, r, highest);
  auto atEdge = [&](std::size_t c) { return -highest[c] - lowest[c] > limits.max_difference_m; };
  const double tan_slope = std::tan(limits.max_slope_rad);
  // Shortest bracketing gap found so far per cell [m]; the value it interpolates is in out.
  std::vector<float> best(in.size(), std::numeric_limits<float>::infinity());
  forEachGap(g, in, limits.max_gap_m, [&](std::size_t first, long delta, int steps, float span, float v0, float v) {
    if (std::fabs(v - v0) > std::min(limits.max_difference_m, span * tan_slope))
      return;  // a step, or a ramp down an object's face
    for (int k = 0; k <= steps; ++k)
    {
      const std::size_t c = first + static_cast<std::size_t>(k * delta);
      if (atEdge(c) || (!shadow.empty() && shadow[c]))
        return;
    }
    for (int k = 1; k < steps; ++k)
    {
      const std::size_t c = first + static_cast<std::size_t>(k * delta);
      if (span < best[c])
      {
        best[c] = span;
        out[c] = v0 + (v - v0) * static_cast<float>(k) / static_cast<float>(steps);
      }
    }
  });
}

std::vector<std::uint8_t> shadowCells(const ElevationMap& map, const std::vector<float>& in,
                                      const Eigen::Vector3d& laser, double min_occluder_m)
{
  const GridGeometry& g = map.geometry();
  if (in.size() != g.cells())
    throw DataError("fill_gaps: " + std::to_string(in.size()) + " heights for " + std::to_string(g.cells()) + " cells");
  // The shadow stage's own rule on these heights: its rays, horizon and far edges.
  ElevationMap view(g);
  view.add(layer::ELEVATION, std::vector<float>(in));
  if (map.has(layer::MAX))
    view.add(layer::MAX, std::vector<float>(map.layer(layer::MAX)));
  // Measured as the mapper labels it: points of this sweep, not a remembered or driven-over cell
  // (the fused grid's knowledge layer), which is no evidence of where a ray went.
  const std::vector<float>& count = map.layer(layer::COUNT);
  const std::vector<float>* kept = map.has(layer::KNOWLEDGE) ? &map.layer(layer::KNOWLEDGE) : nullptr;
  std::vector<float>& knowledge = view.add(layer::KNOWLEDGE, static_cast<float>(Knowledge::NEVER_SEEN));
  for (std::size_t i = 0; i < knowledge.size(); ++i)
    if (count[i] > 0.0f && std::isfinite(in[i]) &&
        !(kept && ((*kept)[i] == static_cast<float>(Knowledge::REMEMBERED) ||
                   (*kept)[i] == static_cast<float>(Knowledge::DRIVEN_OVER))))
      knowledge[i] = static_cast<float>(Knowledge::MEASURED);
  ShadowConfig config;
  config.min_occluder_m = min_occluder_m;
  classifyShadows(view, laser, config);
  // A ray crosses a cell within half a cell of its centre, so a shadow's side is known to a cell:
  // its 8-neighbours count as shadow too (-1 marks a shadow cell for the window minimum).
  std::vector<float> marked(g.cells()), grown;
  for (std::size_t i = 0; i < marked.size(); ++i)
    marked[i] = knowledge[i] == static_cast<float>(Knowledge::SHADOWED) ||
                        knowledge[i] == static_cast<float>(Knowledge::BOUNDED)
                    ? -1.0f
                    : 0.0f;
  detail::windowMin(marked, g.width, g.height, 1, grown);
  std::vector<std::uint8_t> shadow(g.cells(), 0);
  for (std::size_t i = 0; i < shadow.size(); ++i)
    shadow[i] = grown[i] < 0.0f && !std::isfinite(in[i]);
  return shadow;
}

std::vector<float> knowledgeLayer(const GridGeometry& g, const std::vector<float>& count,
                                  const std::vector<float>& filtered, double between_lines_max_m,
                                  double max_difference_m)
{
  if (count.size() != g.cells() || filtered.size() != g.cells())
    throw DataError("knowledge: layer sizes do not match the grid");
  std::vector<float> k(g.cells(), static_cast<float>(Knowledge::NEVER_SEEN));
  std::vector<float> measured(g.cells(), ElevationMap::NaN);
  for (std::size_t i = 0; i < k.size(); ++i)
  {
    if (count[i] > 0.0f && std::isfinite(filtered[i]))
    {
      k[i] = static_cast<float>(Knowledge::MEASURED);
      measured[i] = filtered[i];
    }
    else if (std::isfinite(filtered[i]))
      k[i] = static_cast<float>(Knowledge::INTERPOLATED);
  }
  const float between = static_cast<float>(Knowledge::BETWEEN_LINES);
  forEachGap(g, measured, between_lines_max_m, [&](std::size_t first, long delta, int steps, float, float v0, float v) {
    if (std::fabs(v - v0) > max_difference_m)
      return;  // an edge, a step or a shadow: not smooth ground between two lines
    for (int j = 1; j < steps; ++j)
    {
      const std::size_t c = first + static_cast<std::size_t>(j * delta);
      if (!std::isfinite(filtered[c]))
        k[c] = between;
    }
  });
  return k;
}

namespace
{
class FillGapsFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"max_gap_m", "max_height_difference_m", "max_slope_rad", "edge_window_m", "min_occluder_m"});
    limits_.max_gap_m = p.getDouble("max_gap_m", 0.15, 1e-6, 10.0);
    limits_.max_difference_m = p.getDouble("max_height_difference_m", 0.05, 0.0, 10.0);
    limits_.max_slope_rad = p.getDouble("max_slope_rad", 0.8, 0.0, 1.5);
    limits_.edge_window_m = p.getDouble("edge_window_m", 0.05, 0.0, 1.0);
    min_occluder_m_ = p.getDouble("min_occluder_m", 0.05, 0.0, 10.0);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    if (!map.laser)
    {
      fillScanGaps(map.geometry(), in, limits_, {}, out);
      return;
    }
    // A later pass reuses the first pass's mask: its unknown cells are a subset of the first
    // pass's, and the cells it filled hold no points, so they are no evidence of a ray either.
    auto mask = map.fill_shadow_masks.find(min_occluder_m_);
    if (mask == map.fill_shadow_masks.end())
      mask = map.fill_shadow_masks.emplace(min_occluder_m_, shadowCells(map, in, *map.laser, min_occluder_m_)).first;
    fillScanGaps(map.geometry(), in, limits_, mask->second, out);
  }

private:
  GapFillLimits limits_;
  double min_occluder_m_ = 0.05;
};
}  // namespace

std::unique_ptr<MapFilter> makeFillGapsFilter() { return std::make_unique<FillGapsFilter>(); }
}  // namespace rover_turn_assist::elevation
