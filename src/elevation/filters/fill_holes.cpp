// Filter type fill_holes: enclosed unknown regions filled from their rim.
#include <deque>

#include "filter_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

/// Fills enclosed unknown regions no larger than max_hole_area_m2 by float onion-peel
/// averaging from their rim inward (no 8-bit round trip). Regions touching the map border
/// are unexplored, not holes, and stay unknown.
class FillHolesFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"max_hole_area_m2"});
    max_hole_area_m2_ = p.getDouble("max_hole_area_m2", 0.0025, 0.0, 100.0);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    const auto& g = map.geometry();
    checkSize(g, in, "heights");
    out = in;
    const int w = g.width, h = g.height;
    const std::size_t max_cells =
        static_cast<std::size_t>(std::floor(max_hole_area_m2_ / (g.resolution_m * g.resolution_m) + 1e-9));
    std::vector<std::uint8_t> seen(in.size(), 0);
    std::vector<std::size_t> component, frontier;
    std::vector<float> next;
    for (std::size_t start = 0; start < in.size(); ++start)
    {
      if (seen[start] || std::isfinite(in[start]))
        continue;
      component.clear();
      bool border = false;
      std::deque<std::size_t> queue{start};
      seen[start] = 1;
      while (!queue.empty())
      {
        const std::size_t c = queue.front();
        queue.pop_front();
        component.push_back(c);
        const int x = static_cast<int>(c % w), y = static_cast<int>(c / w);
        if (x == 0 || y == 0 || x == w - 1 || y == h - 1)
          border = true;
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k)
        {
          const int nx = x + dx[k], ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h)
            continue;
          const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
          if (!seen[n] && !std::isfinite(in[n]))
          {
            seen[n] = 1;
            queue.push_back(n);
          }
        }
      }
      if (border || component.size() > max_cells)
        continue;
      // Peel: every pass fills the hole cells that touch known cells with their mean.
      while (!component.empty())
      {
        frontier.clear();
        next.clear();
        std::vector<std::size_t> remaining;
        for (std::size_t c : component)
        {
          const int x = static_cast<int>(c % w), y = static_cast<int>(c / w);
          double sum = 0.0;
          int n = 0;
          for (int j = y - 1; j <= y + 1; ++j)
            for (int i = x - 1; i <= x + 1; ++i)
            {
              const float v = out[static_cast<std::size_t>(j) * w + i];
              if (std::isfinite(v))
              {
                sum += v;
                ++n;
              }
            }
          if (n > 0)
          {
            frontier.push_back(c);
            next.push_back(static_cast<float>(sum / n));
          }
          else
            remaining.push_back(c);
        }
        for (std::size_t k = 0; k < frontier.size(); ++k)
          out[frontier[k]] = next[k];
        component.swap(remaining);
      }
    }
  }

private:
  double max_hole_area_m2_ = 0.0025;
};
}  // namespace

std::unique_ptr<MapFilter> filter_ops::makeFillHolesFilter() { return std::make_unique<FillHolesFilter>(); }
}  // namespace rover_turn_assist::elevation
