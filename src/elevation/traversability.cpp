#include "rover_turn_assist/elevation/traversability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/filters.h"
#include "window_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
constexpr float INF = std::numeric_limits<float>::infinity();

/// out = sum over the window of kx[i] ky[j] v(x+i, y+j), zero outside the grid (no normalisation).
void separableSum(int w, int h, const std::vector<float>& v, const std::vector<float>& kx, const std::vector<float>& ky,
                  std::vector<float>& out)
{
  const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
  std::vector<float> tmp(v.size(), 0.0f);
  for (int y = 0; y < h; ++y)
  {
    const float* src = v.data() + static_cast<std::size_t>(y) * w;
    float* dst = tmp.data() + static_cast<std::size_t>(y) * w;
    for (int i = -rx; i <= rx; ++i)
    {
      const float k = kx[static_cast<std::size_t>(i + rx)];
      for (int x = std::max(0, -i); x < std::min(w, w - i); ++x)
        dst[x] += k * src[x + i];
    }
  }
  out.assign(v.size(), 0.0f);
  for (int y = 0; y < h; ++y)
  {
    float* dst = out.data() + static_cast<std::size_t>(y) * w;
    for (int j = -ry; j <= ry; ++j)
    {
      const int yy = y + j;
      if (yy < 0 || yy >= h)
        continue;
      const float k = ky[static_cast<std::size_t>(j + ry)];
      const float* src = tmp.data() + static_cast<std::size_t>(yy) * w;
      for (int x = 0; x < w; ++x)
        dst[x] += k * src[x];
    }
  }
}

int cellsFor(double length_m, double resolution_m)
{
  return std::max(1, static_cast<int>(std::lround(length_m / resolution_m)));
}
}  // namespace

void TraversabilityConfig::validate() const
{
  auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0)
      throw ConfigError(std::string("traversability: ") + name + " = " + std::to_string(v) + " must be positive");
  };
  positive(max_step_m, "max_step_m");
  positive(step_window_m, "step_window_m");
  positive(max_slope_rad, "max_slope_rad");
  if (max_slope_rad >= M_PI / 2)
    throw ConfigError("traversability: max_slope_rad must be below pi/2");
  positive(max_roughness_m, "max_roughness_m");
  positive(slope_window_m, "slope_window_m");
  positive(gap_clearance_m, "gap_clearance_m");
  positive(ceiling_window_m, "ceiling_window_m");
  if (unknown_value != common::OccupancyGrid::UNKNOWN && (unknown_value < 0 || unknown_value > 100))
    throw ConfigError("traversability: unknown_value = " + std::to_string(unknown_value) + " must be -1 or 0..100");
}

common::OccupancyGrid computeTraversability(ElevationMap& map, const TraversabilityConfig& config)
{
  config.validate();
  const GridGeometry& g = map.geometry();
  const std::vector<float>& hgt = map.has(layer::FILTERED) ? map.layer(layer::FILTERED) : map.layer(layer::ELEVATION);
  std::vector<float>& cls = map.layer(layer::CLASS);
  if (hgt.size() != g.cells() || cls.size() != g.cells())
    throw DataError("traversability: layer sizes do not match the grid");
  const int w = g.width, h = g.height;
  const std::size_t n = g.cells();

  // Lowest known height around each cell (NaN ignored).
  const std::vector<float> low = detail::windowMin(hgt, w, h, cellsFor(config.step_window_m, g.resolution_m));
  // Lowest ceiling (a surface seen above a gap) near each cell: a floor under a table.
  const std::vector<float> ceiling =
      map.has(layer::CEILING) ? detail::windowMin(map.layer(layer::CEILING), w, h, cellsFor(config.ceiling_window_m, g.resolution_m))
                              : std::vector<float>(n, INF);

  // Local mean and mean square for the roughness (box of the slope window).
  const int k = cellsFor(config.slope_window_m, g.resolution_m);
  std::vector<float> sq(n), mean, mean_sq;
  for (std::size_t i = 0; i < n; ++i)
    sq[i] = hgt[i] * hgt[i];
  const std::vector<float> box(static_cast<std::size_t>(2 * k + 1), 1.0f);
  separableWeightedFilter(g, hgt, {}, box, EdgeHandling::INSIDE, mean);
  separableWeightedFilter(g, sq, {}, box, EdgeHandling::INSIDE, mean_sq);
  // Variance of a plane z = gx x + gy y over the full window, per unit gradient squared.
  const double plane_var_per_grad2 = g.resolution_m * g.resolution_m * k * (k + 1) / 3.0;

  common::OccupancyGrid grid;
  grid.frame_id = map.frame_id;
  grid.resolution_m = g.resolution_m;
  grid.width = w;
  grid.height = h;
  grid.origin_x_m = g.origin_x_m;
  grid.origin_y_m = g.origin_y_m;
  grid.data.assign(n, static_cast<std::int8_t>(config.unknown_value));

  // Least-squares plane gradient over the window. Unknown cells count as the centre height
  // (no evidence of slope), so gx = (sum i*m*h - h_c * sum i*m) / (sum i^2 over a full window).
  std::vector<float> mh(n), m(n), s_ih_x, s_i_x, s_ih_y, s_i_y;
  for (std::size_t i = 0; i < n; ++i)
  {
    const bool ok = std::isfinite(hgt[i]);
    mh[i] = ok ? hgt[i] : 0.0f;
    m[i] = ok ? 1.0f : 0.0f;
  }
  std::vector<float> ramp(static_cast<std::size_t>(2 * k + 1));
  for (int i = -k; i <= k; ++i)
    ramp[static_cast<std::size_t>(i + k)] = static_cast<float>(i);
  separableSum(w, h, mh, ramp, box, s_ih_x);
  separableSum(w, h, m, ramp, box, s_i_x);
  separableSum(w, h, mh, box, ramp, s_ih_y);
  separableSum(w, h, m, box, ramp, s_i_y);
  const double sum_i2 = (2.0 * k + 1.0) * k * (k + 1.0) * (2.0 * k + 1.0) / 3.0;  // sum over the window of i^2
  const double denom = sum_i2 * g.resolution_m;

  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (!std::isfinite(hgt[i]))
        continue;
      if (std::isfinite(cls[i]) && static_cast<int>(cls[i]) == static_cast<int>(CellClass::VERTICAL))
      {
        grid.data[i] = common::OccupancyGrid::LETHAL;
        continue;
      }
      const double headroom = ceiling[i] - hgt[i];
      if (headroom > config.max_step_m && headroom < config.gap_clearance_m)
      {
        grid.data[i] = common::OccupancyGrid::LETHAL;  // under something lower than the rover
        continue;
      }
      const double step = hgt[i] - low[i];
      const double gx = (s_ih_x[i] - hgt[i] * s_i_x[i]) / denom;
      const double gy = (s_ih_y[i] - hgt[i] * s_i_y[i]) / denom;
      const double grad2 = gx * gx + gy * gy;
      const double slope = std::atan(std::sqrt(grad2));
      const double var = static_cast<double>(mean_sq[i]) - static_cast<double>(mean[i]) * mean[i];
      const double rough = std::sqrt(std::max(0.0, var - grad2 * plane_var_per_grad2));
      const double ratio =
          std::max({step / config.max_step_m, slope / config.max_slope_rad, rough / config.max_roughness_m});
      if (ratio > 1.0)
      {
        grid.data[i] = common::OccupancyGrid::LETHAL;
        continue;
      }
      grid.data[i] = static_cast<std::int8_t>(std::lround(99.0 * std::max(0.0, ratio)));
    }

  // Plateaus: the top of an obstacle wider than the step window passes the local tests, but
  // it is a region of non-lethal cells (cut off by the lethal rim) whose lowest cell is still a
  // step above the ground just beyond the rim. Such a region is lethal as a whole.
  const std::vector<float> ground = detail::windowMin(
      hgt, w, h, cellsFor(config.step_window_m + config.slope_window_m, g.resolution_m) + 1);
  std::vector<int> label(n, -1);
  std::vector<std::size_t> stack, members;
  auto passable = [&](std::size_t i) {
    return grid.data[i] != common::OccupancyGrid::LETHAL && std::isfinite(hgt[i]);
  };
  int next_label = 0;
  for (std::size_t start = 0; start < n; ++start)
  {
    if (label[start] >= 0 || !passable(start))
      continue;
    members.clear();
    stack.assign(1, start);
    label[start] = next_label;
    float comp_min = INF, ground_min = INF;
    while (!stack.empty())
    {
      const std::size_t c = stack.back();
      stack.pop_back();
      members.push_back(c);
      comp_min = std::min(comp_min, hgt[c]);
      ground_min = std::min(ground_min, ground[c]);
      const int x = static_cast<int>(c % w), y = static_cast<int>(c / w);
      const std::size_t nb[4] = {c - 1, c + 1, c - w, c + w};
      const bool ok[4] = {x > 0, x < w - 1, y > 0, y < h - 1};
      for (int k = 0; k < 4; ++k)
        if (ok[k] && label[nb[k]] < 0 && passable(nb[k]))
        {
          label[nb[k]] = next_label;
          stack.push_back(nb[k]);
        }
    }
    ++next_label;
    const bool plateau = comp_min - ground_min > config.max_step_m;
    for (std::size_t c : members)
    {
      if (plateau)
        grid.data[c] = common::OccupancyGrid::LETHAL;
      else if (static_cast<int>(cls[c]) != static_cast<int>(CellClass::GAP))  // keep "drivable under an overhang"
        cls[c] = static_cast<float>(CellClass::TRAVERSABLE);
    }
  }
  return grid;
}
}  // namespace rover_turn_assist::elevation
