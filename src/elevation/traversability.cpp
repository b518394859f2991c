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

/// The ceiling layer without the false ceilings of wall faces: a VERTICAL cell's gap is not
/// real where an 8-neighbour that is VERTICAL without any gap (no ceiling) spans it, i.e. has
/// points from at least interval_join below the ceiling up to the ceiling.
std::vector<float> confirmedCeilings(const ElevationMap& map, const std::vector<float>& cls, double interval_join_m)
{
  std::vector<float> ceiling = map.layer(layer::CEILING);
  if (!map.has(layer::MIN) || !map.has(layer::MAX))
    return ceiling;
  const auto& mn = map.layer(layer::MIN);
  const auto& mx = map.layer(layer::MAX);
  const std::vector<float>& original = map.layer(layer::CEILING);
  const int w = map.geometry().width, h = map.geometry().height;
  const float vertical = static_cast<float>(CellClass::VERTICAL);
  const float join = static_cast<float>(interval_join_m);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float c = original[i];
      if (!std::isfinite(c) || cls[i] != vertical)
        continue;
      for (int dy = -1; dy <= 1 && std::isfinite(ceiling[i]); ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h)
            continue;
          const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
          if (cls[n] == vertical && std::isnan(original[n]) && mn[n] <= c - join && mx[n] >= c)
          {
            ceiling[i] = std::numeric_limits<float>::quiet_NaN();
            break;
          }
        }
    }
  return ceiling;
}

/// Morphological closing of the ceiling cells with a (2r+1)^2 square, each closed cell carrying
/// the lowest ceiling of its window: a table top sampled every few cells covers the floor cells
/// between its samples, but does not grow beyond them (a dilation would: a stray wall point above
/// the floor at a wall's foot would make the floor beside the wall lethal). Others are +infinity.
std::vector<float> closeCeilings(const std::vector<float>& ceilings, int w, int h, int r)
{
  std::vector<float> dilated = detail::windowMin(ceilings, w, h, r);
  std::vector<float> covered(dilated.size());
  for (std::size_t i = 0; i < dilated.size(); ++i)
    covered[i] = dilated[i] < INF ? 1.0f : 0.0f;
  const std::vector<float> all_covered = detail::windowMin(covered, w, h, r);
  for (std::size_t i = 0; i < dilated.size(); ++i)
    if (all_covered[i] < 1.0f)
      dilated[i] = INF;
  return dilated;
}

/// Unknown cells inside the boxes placed at pose become free.
void clearAssumedFree(const GridGeometry& g, const std::vector<float>& hgt, const std::vector<RobotBox>& boxes,
                      const RobotPose& pose, common::OccupancyGrid& grid)
{
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  for (const RobotBox& b : boxes)
  {
    // Bounding box of the placed rectangle in cells.
    double lo_x = INF, hi_x = -INF, lo_y = INF, hi_y = -INF;
    for (double bx : {b.min_x_m, b.max_x_m})
      for (double by : {b.min_y_m, b.max_y_m})
      {
        const double wx = pose.x_m + c * bx - s * by, wy = pose.y_m + s * bx + c * by;
        lo_x = std::min(lo_x, wx);
        hi_x = std::max(hi_x, wx);
        lo_y = std::min(lo_y, wy);
        hi_y = std::max(hi_y, wy);
      }
    const int x0 = std::max(0, static_cast<int>(std::floor((lo_x - g.origin_x_m) / g.resolution_m)));
    const int x1 = std::min(g.width - 1, static_cast<int>(std::floor((hi_x - g.origin_x_m) / g.resolution_m)));
    const int y0 = std::max(0, static_cast<int>(std::floor((lo_y - g.origin_y_m) / g.resolution_m)));
    const int y1 = std::min(g.height - 1, static_cast<int>(std::floor((hi_y - g.origin_y_m) / g.resolution_m)));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
      {
        const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
        if (std::isfinite(hgt[i]))
          continue;
        const double dx = g.cellCenterX(cx) - pose.x_m, dy = g.cellCenterY(cy) - pose.y_m;
        const double rx = c * dx + s * dy, ry = -s * dx + c * dy;
        if (rx >= b.min_x_m && rx <= b.max_x_m && ry >= b.min_y_m && ry <= b.max_y_m)
          grid.data[i] = 0;
      }
  }
}
}  // namespace

std::vector<RobotBox> assumedFreeBoxes(const common::VehicleGeometry& v, bool footprint, bool blind_zone,
                                       double margin_m)
{
  if (!std::isfinite(margin_m) || margin_m < 0.0)
    throw ConfigError("traversability: assumed_free_margin_m = " + std::to_string(margin_m) + " must be >= 0");
  std::vector<RobotBox> boxes;
  const double hw = v.footprint_half_width_m + margin_m;
  if (footprint)
    boxes.push_back({v.footprint_min_x_m - margin_m, v.footprint_max_x_m + margin_m, -hw, hw});
  if (blind_zone)
  {
    // Nearest ground line of the laser's forward ray over the tilt range (ground: z = 0).
    double ground_x = INF;
    for (double tilt : {v.tilt_min_rad, v.tilt_max_rad})
    {
      const Eigen::Isometry3d T = v.laserPose(tilt);
      const Eigen::Vector3d o = T.translation(), d = T.linear().col(0);
      if (d.z() < -1e-9 && o.z() > 0.0)
        ground_x = std::min(ground_x, o.x() - o.z() / d.z() * d.x());
    }
    if (std::isfinite(ground_x) && ground_x > v.footprint_max_x_m)
      boxes.push_back({v.footprint_max_x_m - margin_m, ground_x + margin_m, -hw, hw});
  }
  return boxes;
}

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
  positive(interval_join_m, "interval_join_m");
  if (unknown_value != common::OccupancyGrid::UNKNOWN && (unknown_value < 0 || unknown_value > 100))
    throw ConfigError("traversability: unknown_value = " + std::to_string(unknown_value) + " must be -1 or 0..100");
}

common::OccupancyGrid computeTraversability(ElevationMap& map, const TraversabilityConfig& config,
                                            const std::vector<RobotBox>& assumed_free, const RobotPose& pose)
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
  // The ceiling over each cell: a floor under a table.
  const std::vector<float> ceiling =
      map.has(layer::CEILING)
          ? closeCeilings(confirmedCeilings(map, cls, config.interval_join_m), w, h,
                          cellsFor(config.ceiling_window_m, g.resolution_m))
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
  clearAssumedFree(g, hgt, assumed_free, pose, grid);
  return grid;
}
}  // namespace rover_turn_assist::elevation
