#include "rover_turn_assist/elevation/gap_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
void fillScanGaps(const GridGeometry& g, const std::vector<float>& in, double max_gap_m, double max_difference_m,
                  std::vector<float>& out)
{
  if (in.size() != g.cells())
    throw DataError("fill_gaps: " + std::to_string(in.size()) + " heights for " + std::to_string(g.cells()) + " cells");
  const int w = g.width, h = g.height;
  out = in;
  // Shortest bracketing gap found so far per cell [m]; the value it interpolates is in out.
  std::vector<float> best(in.size(), std::numeric_limits<float>::infinity());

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
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        const float v = in[static_cast<std::size_t>(y) * w + x];
        if (!std::isfinite(v))
          continue;
        const auto l = static_cast<std::size_t>(d.line(x, y, h));
        const int p = d.pos(x, y);
        const int steps = p - last_pos[l];
        const float v0 = steps <= max_steps ? in[static_cast<std::size_t>(last_y[l]) * w + last_x[l]] : v;
        if (steps >= 2 && steps <= max_steps && std::fabs(v - v0) <= max_difference_m)
        {
          const float span = static_cast<float>(steps * step_m);
          for (int k = 1; k < steps; ++k)
          {
            const std::size_t c = static_cast<std::size_t>(last_y[l] + k * d.sy) * w + (last_x[l] + k * d.sx);
            if (span < best[c])
            {
              best[c] = span;
              out[c] = v0 + (v - v0) * static_cast<float>(k) / static_cast<float>(steps);
            }
          }
        }
        last_pos[l] = p;
        last_x[l] = x;
        last_y[l] = y;
      }
  }
}

namespace
{
class FillGapsFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"max_gap_m", "max_height_difference_m"});
    max_gap_m_ = p.getDouble("max_gap_m", 0.15, 1e-6, 10.0);
    max_difference_m_ = p.getDouble("max_height_difference_m", 0.05, 0.0, 10.0);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    fillScanGaps(map.geometry(), in, max_gap_m_, max_difference_m_, out);
  }

private:
  double max_gap_m_ = 0.15;
  double max_difference_m_ = 0.05;
};
}  // namespace

std::unique_ptr<MapFilter> makeFillGapsFilter()
{
  return std::make_unique<FillGapsFilter>();
}
}  // namespace rover_turn_assist::elevation
