#include "rover_turn_assist/elevation/elevation_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"
#include "window_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
constexpr float NaNf = std::numeric_limits<float>::quiet_NaN();

/// How many points ahead integrate() prefetches their cell.
constexpr std::size_t PREFETCH = 24;

int positiveMod(int a, int m)
{
  const int r = a % m;
  return r < 0 ? r + m : r;
}
}  // namespace

void GridConfig::validate() const
{
  const std::string grid = "elevation grid: ";
  common::requirePositive(resolution_m, grid + "resolution_m");
  common::requirePositive(length_x_m, grid + "length_x_m");
  common::requirePositive(length_y_m, grid + "length_y_m");
  common::requirePositive(mahalanobis_threshold, grid + "mahalanobis_threshold");
  common::requirePositive(point_noise_m, grid + "point_noise_m");
  common::requirePositive(min_variance_m2, grid + "min_variance_m2");
  common::requirePositive(max_variance_m2, grid + "max_variance_m2");
  if (max_variance_m2 < min_variance_m2)
    throw ConfigError("elevation grid: max_variance_m2 must be >= min_variance_m2");
  common::requireNonNegative(multi_height_noise_m2, grid + "multi_height_noise_m2");
  common::requirePositive(vertical_spread_m, grid + "vertical_spread_m");
  common::requireNonNegative(vertical_std_m, grid + "vertical_std_m");
  common::requirePositive(interval_join_m, grid + "interval_join_m");
  common::requirePositive(gap_clearance_m, grid + "gap_clearance_m");
  common::requirePositive(max_remembered_sigma_m, grid + "max_remembered_sigma_m");
}

ElevationGrid::ElevationGrid(const GridConfig& config, double center_x_m, double center_y_m) : config_(config)
{
  config_.validate();
  const double wx = std::ceil(config_.length_x_m / config_.resolution_m - 1e-9);
  const double wy = std::ceil(config_.length_y_m / config_.resolution_m - 1e-9);
  if (wx * wy > static_cast<double>(config_.max_cells))
    throw ConfigError("elevation grid: " + std::to_string(wx) + " x " + std::to_string(wy) +
                      " cells exceed max_cells = " + std::to_string(config_.max_cells));
  if (!std::isfinite(center_x_m) || !std::isfinite(center_y_m))
    throw ConfigError("elevation grid: centre is not finite");
  geometry_.resolution_m = config_.resolution_m;
  geometry_.width = static_cast<int>(wx);
  geometry_.height = static_cast<int>(wy);
  geometry_.origin_x_m =
      std::floor((center_x_m - 0.5 * geometry_.width * geometry_.resolution_m) / geometry_.resolution_m) *
      geometry_.resolution_m;
  geometry_.origin_y_m =
      std::floor((center_y_m - 0.5 * geometry_.height * geometry_.resolution_m) / geometry_.resolution_m) *
      geometry_.resolution_m;
  allocate();
}

ElevationGrid::ElevationGrid(const GridConfig& config, const GridGeometry& geometry)
  : config_(config),
    geometry_(geometry)
{
  config_.resolution_m = geometry.resolution_m;
  config_.validate();
  if (geometry.width <= 0 || geometry.height <= 0 || !std::isfinite(geometry.origin_x_m) ||
      !std::isfinite(geometry.origin_y_m))
    throw ConfigError("elevation grid: geometry must have positive size and a finite origin");
  if (geometry.cells() > config_.max_cells)
    throw ConfigError("elevation grid: " + std::to_string(geometry.width) + " x " + std::to_string(geometry.height) +
                      " cells exceed max_cells = " + std::to_string(config_.max_cells));
  allocate();
}

void ElevationGrid::allocate()
{
  cells_.assign(geometry_.cells(), Cell{});
  last_touched_.clear();
}

// inline: these run per point or cell, and a shared library call (PLT) costs more than they do.
inline void ElevationGrid::resetCell(std::size_t s) { cells_[s] = Cell{}; }

void ElevationGrid::updateThresholds(const GridConfig& config)
{
  config.validate();
  if (config.resolution_m != config_.resolution_m || config.fuse_sweeps != config_.fuse_sweeps)
    throw ConfigError("elevation grid: resolution_m and fuse_sweeps cannot change without a new grid");
  const double lx = config_.length_x_m, ly = config_.length_y_m;
  const std::size_t max_cells = config_.max_cells;
  config_ = config;
  // The explicit-geometry constructor ignores the lengths; keep what the grid was built with.
  config_.length_x_m = lx;
  config_.length_y_m = ly;
  config_.max_cells = max_cells;
}

void ElevationGrid::clear() { allocate(); }

GridGeometry ElevationGrid::geometry() const { return geometry_; }

inline std::size_t ElevationGrid::storageIndex(int cx, int cy) const
{
  int sx = cx + offset_x_;
  if (sx >= geometry_.width)
    sx -= geometry_.width;
  int sy = cy + offset_y_;
  if (sy >= geometry_.height)
    sy -= geometry_.height;
  return static_cast<std::size_t>(sy) * geometry_.width + sx;
}

inline void ElevationGrid::classifySweepCell(const float* z, std::size_t n, float& gap_floor, float& ceiling,
                                             std::int8_t& cls) const
{
  gap_floor = NaNf;
  ceiling = NaNf;
  const float spread = z[n - 1] - z[0];
  if (spread <= config_.vertical_spread_m)
  {
    cls = static_cast<std::int8_t>(CellClass::FROM_ABOVE);
    return;
  }
  // Intervals of heights joined across small gaps; the first gap the rover fits through makes
  // the cell an overhang whose floor is the top of the stack below it (Pfaff et al.).
  for (std::size_t i = 1; i < n; ++i)
  {
    const float gap = z[i] - z[i - 1];
    if (gap > config_.interval_join_m && std::isnan(ceiling))
      ceiling = z[i];
    if (gap > config_.interval_join_m && gap > config_.gap_clearance_m)
    {
      gap_floor = z[i - 1];
      ceiling = z[i];
      cls = static_cast<std::int8_t>(CellClass::GAP);
      return;
    }
  }
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    mean += z[i];
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    var += (z[i] - mean) * (z[i] - mean);
  var /= static_cast<double>(n);
  // Range noise alone can spread a well-sampled flat cell beyond tau; only a real spread of
  // heights (an edge, a wall) makes it vertical.
  cls = static_cast<std::int8_t>(std::sqrt(var) > config_.vertical_std_m ? CellClass::VERTICAL : CellClass::FROM_ABOVE);
  if (cls != static_cast<std::int8_t>(CellClass::VERTICAL))
    ceiling = NaNf;  // one stray point above a flat cell is not a ceiling
}

BinningStats ElevationGrid::integrate(const std::vector<Point3f>& points)
{
  BinningStats stats;
  const auto& g = geometry_;
  const float inv_res = static_cast<float>(1.0 / g.resolution_m);
  const double ox = g.origin_x_m, oy = g.origin_y_m;
  points_.resize(points.size());
  std::size_t n_in = 0;
  for (const Point3f& p : points)
  {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      ++stats.non_finite;
      continue;
    }
    const float fx = static_cast<float>((p.x - ox) * inv_res);
    const float fy = static_cast<float>((p.y - oy) * inv_res);
    if (!(fx >= 0.0f && fy >= 0.0f && fx < static_cast<float>(g.width) && fy < static_cast<float>(g.height)))
    {
      ++stats.outside;
      continue;
    }
    points_[n_in].cell = static_cast<std::uint32_t>(storageIndex(static_cast<int>(fx), static_cast<int>(fy)));
    points_[n_in++].z = p.z;
  }
  points_.resize(n_in);
  stats.accepted = n_in;
  // Points by cell, keeping their order within a cell: an LSD radix sort, 11 bits a pass. The
  // cells are then visited in memory order, which prefetching can run ahead of.
  constexpr unsigned DIGIT = 11;
  unsigned bits = 1;
  while ((std::size_t{1} << bits) < g.cells())
    ++bits;
  points_tmp_.resize(points_.size());
  for (unsigned shift = 0; shift < bits; shift += DIGIT)
  {
    std::uint32_t start[(1u << DIGIT) + 1] = {};
    for (const CellPoint& p : points_)
      ++start[((p.cell >> shift) & ((1u << DIGIT) - 1)) + 1];
    for (unsigned d = 0; d < (1u << DIGIT); ++d)
      start[d + 1] += start[d];
    for (const CellPoint& p : points_)
      points_tmp_[start[(p.cell >> shift) & ((1u << DIGIT) - 1)]++] = p;
    points_.swap(points_tmp_);
  }

  // Replace mode needs no clearing: toMap() reads only the cells in last_touched_, and each is
  // written whole here.
  for (std::uint32_t s : last_touched_)
    cells_[s].measured_now = false;
  last_touched_.clear();
  const double point_var = config_.point_noise_m * config_.point_noise_m;
  const double bound_var = config_.max_remembered_sigma_m * config_.max_remembered_sigma_m;
  for (std::size_t b = 0, e; b < points_.size(); b = e)
  {
    const std::uint32_t s = points_[b].cell;
    e = b + 1;
    while (e < points_.size() && points_[e].cell == s)
      ++e;
    // The grid is far larger than the caches: ask for the cells a few points ahead.
    __builtin_prefetch(&cells_[points_[std::min(e + PREFETCH, points_.size() - 1)].cell], 1);
    last_touched_.push_back(s);
    const std::uint32_t n = static_cast<std::uint32_t>(e - b);
    cell_z_.resize(n);
    float* z = cell_z_.data();
    for (std::uint32_t k = 0; k < n; ++k)
      z[k] = points_[b + k].z;
    // Welford over the sweep's points, in double: the thesis average and the point spread. Most
    // cells of a 1 cm grid hold one point, where it gives mean z and m2 0 without a division.
    double mean = z[0], m2 = 0.0;
    for (std::uint32_t k = 1; k < n; ++k)
    {
      const double d = z[k] - mean;
      mean += d / (k + 1);
      m2 += d * (z[k] - mean);
    }
    if (n > 1)
      std::sort(z, z + n);
    float gap_floor, ceiling;
    std::int8_t cls;
    classifySweepCell(z, n, gap_floor, ceiling, cls);
    const double meas_var = std::clamp(point_var / n, config_.min_variance_m2, config_.max_variance_m2);

    // Fusion: the estimate's variance as it stands now, grown by the motion since it was measured.
    double var = 0.0;
    bool fresh = !config_.fuse_sweeps || cells_[s].count == 0;
    if (!fresh)
    {
      const int cx = positiveMod(static_cast<int>(s % g.width) - offset_x_, g.width);
      const int cy = positiveMod(static_cast<int>(s / g.width) - offset_y_, g.height);
      const double motion =
          motionVariance(g.cellCenterX(cx), g.cellCenterY(cy), cells_[s].seen_pos_sigma, cells_[s].seen_yaw_sigma);
      fresh = motion > bound_var;  // forgotten: nothing to fuse with
      var = cells_[s].est_var + motion;
    }
    const double h = cells_[s].h;
    // The gate weighs the difference by both variances: a noisy single point from far away must
    // not pass for something new over a well-measured cell.
    if (!fresh && std::fabs(mean - h) / std::sqrt(var + meas_var) > config_.mahalanobis_threshold)
    {
      if (mean < h)
      {
        // Lower than the estimate: grow its uncertainty instead of averaging two surfaces, so a
        // persistent change is fused after a few sweeps (elevation_mapping's rule).
        cells_[s].est_var =
            static_cast<float>(std::min(cells_[s].est_var + config_.multi_height_noise_m2, config_.max_variance_m2));
        ++stats.cells_rejected;
        continue;
      }
      // Higher: a rock placed since, or a remembered cell that drifted. Missing an obstacle is
      // worse than forgetting free ground, so the new sweep wins.
      fresh = true;
      ++stats.cells_overridden;
    }
    cells_[s].measured_now = true;
    cells_[s].seen_pos_sigma = pos_sigma_;
    cells_[s].seen_yaw_sigma = yaw_sigma_;
    if (fresh)
    {
      cells_[s].h = static_cast<float>(mean);
      cells_[s].est_var = static_cast<float>(meas_var);
      cells_[s].pts_mean = mean;
      cells_[s].pts_m2 = m2;
      cells_[s].count = n;
      cells_[s].min = z[0];
      cells_[s].max = z[n - 1];
      cells_[s].gap_floor = gap_floor;
      cells_[s].ceiling = ceiling;
      cells_[s].cls = cls;
      ++stats.cells_updated;
      continue;
    }
    cells_[s].h = static_cast<float>((var * mean + meas_var * h) / (var + meas_var));
    cells_[s].est_var = static_cast<float>(std::max(var * meas_var / (var + meas_var), config_.min_variance_m2));
    // Chan et al.'s merge of two Welford accumulators.
    const double na = cells_[s].count, nb = n, nt = na + nb;
    const double delta = mean - cells_[s].pts_mean;
    cells_[s].pts_mean += delta * nb / nt;
    cells_[s].pts_m2 += m2 + delta * delta * na * nb / nt;
    cells_[s].count += n;
    cells_[s].min = std::min(cells_[s].min, z[0]);
    cells_[s].max = std::max(cells_[s].max, z[n - 1]);
    cells_[s].gap_floor = gap_floor;
    cells_[s].ceiling = ceiling;
    cells_[s].cls = cls;
    ++stats.cells_updated;
  }
  return stats;
}

bool ElevationGrid::updateOdometry(const OdometrySample& o)
{
  if (!std::isfinite(o.x_m) || !std::isfinite(o.y_m) || !std::isfinite(o.yaw_rad) ||
      !std::isfinite(o.position_var_m2) || !std::isfinite(o.yaw_var_rad2) || o.position_var_m2 < 0.0 ||
      o.yaw_var_rad2 < 0.0)
    return false;
  // Dead reckoning's variances only grow; lower ones are a new odometry whose frame has jumped.
  if (o.position_var_m2 < odometry_.position_var_m2 * (1.0 - 1e-6) ||
      o.yaw_var_rad2 < odometry_.yaw_var_rad2 * (1.0 - 1e-6))
    allocate();
  odometry_ = o;
  pos_sigma_ = static_cast<float>(std::sqrt(o.position_var_m2));
  yaw_sigma_ = static_cast<float>(std::sqrt(o.yaw_var_rad2));
  return true;
}

inline double ElevationGrid::motionVariance(double x_m, double y_m, float position_sigma_then,
                                            float yaw_sigma_then) const
{
  const double dx = x_m - odometry_.x_m, dy = y_m - odometry_.y_m;
  const double dp = std::max(0.0f, pos_sigma_ - position_sigma_then), dh = std::max(0.0f, yaw_sigma_ - yaw_sigma_then);
  return dp * dp + dh * dh * (dx * dx + dy * dy);
}

void ElevationGrid::markDrivenOver(const RobotBox& footprint)
{
  if (!config_.fuse_sweeps)
    return;
  const auto& g = geometry_;
  const double c = std::cos(odometry_.yaw_rad), sn = std::sin(odometry_.yaw_rad);
  // The footprint's circumscribed square around the pose, in cells.
  const double reach =
      std::max({std::hypot(footprint.min_x_m, footprint.min_y_m), std::hypot(footprint.min_x_m, footprint.max_y_m),
                std::hypot(footprint.max_x_m, footprint.min_y_m), std::hypot(footprint.max_x_m, footprint.max_y_m)});
  int x0, y0, x1, y1;
  g.worldToCell(odometry_.x_m - reach, odometry_.y_m - reach, x0, y0);
  g.worldToCell(odometry_.x_m + reach, odometry_.y_m + reach, x1, y1);
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, g.width - 1);
  y1 = std::min(y1, g.height - 1);
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx)
    {
      const double dx = g.cellCenterX(cx) - odometry_.x_m, dy = g.cellCenterY(cy) - odometry_.y_m;
      const double rx = c * dx + sn * dy, ry = -sn * dx + c * dy;
      const double inset =
          std::min({rx - footprint.min_x_m, footprint.max_x_m - rx, ry - footprint.min_y_m, footprint.max_y_m - ry});
      if (inset <= 0.0)
        continue;
      Cell& cell = cells_[storageIndex(cx, cy)];
      // Keep the older marking while it still lies deeper inside, after its own uncertainty.
      if (std::isfinite(cell.drove_pos_sigma) &&
          1e-3 * cell.drove_inset_mm - std::sqrt(motionVariance(g.cellCenterX(cx), g.cellCenterY(cy),
                                                                cell.drove_pos_sigma, cell.drove_yaw_sigma)) >
              inset)
        continue;
      cell.drove_pos_sigma = pos_sigma_;
      cell.drove_yaw_sigma = yaw_sigma_;
      cell.drove_inset_mm = static_cast<std::uint16_t>(std::min(65535.0, std::floor(inset * 1e3)));
    }
}

Knowledge ElevationGrid::knowledgeOf(const Cell& c, double x_m, double y_m, double& motion_var,
                                     double& height_motion_var) const
{
  const double bound_var = config_.max_remembered_sigma_m * config_.max_remembered_sigma_m;
  // The heights are kept while their own motion variance is within the bound (also the latest
  // sweep's, once the rover has driven on far enough).
  height_motion_var = NaNf;
  if (c.count > 0)
  {
    const double mv = motionVariance(x_m, y_m, c.seen_pos_sigma, c.seen_yaw_sigma);
    if (mv <= bound_var)
      height_motion_var = mv;
  }
  if (std::isfinite(c.drove_pos_sigma) &&
      (c.count == 0 || c.drove_pos_sigma + c.drove_yaw_sigma > c.seen_pos_sigma + c.seen_yaw_sigma))
  {
    // Driving over is the newer evidence; it holds while the cell still lies inside the footprint
    // after the uncertainty the motion since has added.
    const double mv = motionVariance(x_m, y_m, c.drove_pos_sigma, c.drove_yaw_sigma);
    if (mv <= bound_var && std::sqrt(mv) < 1e-3 * c.drove_inset_mm)
    {
      motion_var = mv;
      return Knowledge::DRIVEN_OVER;
    }
  }
  if (std::isnan(height_motion_var))
    return Knowledge::NEVER_SEEN;
  motion_var = height_motion_var;
  return c.measured_now ? Knowledge::MEASURED : Knowledge::REMEMBERED;
}

void ElevationGrid::moveTo(double center_x_m, double center_y_m)
{
  if (!std::isfinite(center_x_m) || !std::isfinite(center_y_m))
    return;
  auto& g = geometry_;
  const double new_ox = std::floor((center_x_m - 0.5 * g.width * g.resolution_m) / g.resolution_m) * g.resolution_m;
  const double new_oy = std::floor((center_y_m - 0.5 * g.height * g.resolution_m) / g.resolution_m) * g.resolution_m;
  const long dx = std::lround((new_ox - g.origin_x_m) / g.resolution_m);
  const long dy = std::lround((new_oy - g.origin_y_m) / g.resolution_m);
  if (dx == 0 && dy == 0)
    return;
  if (std::labs(dx) >= g.width || std::labs(dy) >= g.height)
  {
    for (std::size_t s = 0; s < g.cells(); ++s)
      resetCell(s);
    offset_x_ = offset_y_ = 0;
  }
  else
  {
    // Columns that leave on one side re-enter on the other: clear their storage.
    for (long k = 0; k < std::labs(dx); ++k)
    {
      const int col = dx > 0 ? static_cast<int>(k) : static_cast<int>(g.width - 1 - k);
      const int sx = positiveMod(col + offset_x_, g.width);
      for (int sy = 0; sy < g.height; ++sy)
        resetCell(static_cast<std::size_t>(sy) * g.width + sx);
    }
    for (long k = 0; k < std::labs(dy); ++k)
    {
      const int row = dy > 0 ? static_cast<int>(k) : static_cast<int>(g.height - 1 - k);
      const int sy = positiveMod(row + offset_y_, g.height);
      for (int sx = 0; sx < g.width; ++sx)
        resetCell(static_cast<std::size_t>(sy) * g.width + sx);
    }
    offset_x_ = positiveMod(offset_x_ + static_cast<int>(dx), g.width);
    offset_y_ = positiveMod(offset_y_ + static_cast<int>(dy), g.height);
  }
  g.origin_x_m += static_cast<double>(dx) * g.resolution_m;
  g.origin_y_m += static_cast<double>(dy) * g.resolution_m;
}

ElevationMap ElevationGrid::toMap() const
{
  enum Layer
  {
    MEAN,
    VARIANCE,
    COUNT,
    MIN,
    MAX,
    EST,
    GAP,
    CEIL,
    CLS,
    ELEV,
    MOTION,
    KNOW,
    LAYERS
  };
  const std::string* names[LAYERS] = {
      &layer::MEAN,  &layer::VARIANCE,          &layer::COUNT,           &layer::MIN,
      &layer::MAX,   &layer::ESTIMATE_VARIANCE, &layer::GAP_FLOOR,       &layer::CEILING,
      &layer::CLASS, &layer::ELEVATION,         &layer::MOTION_VARIANCE, &layer::KNOWLEDGE};
  const int w = geometry_.width, h = geometry_.height;
  const std::size_t W = static_cast<std::size_t>(w);
  // Row by row: a row of every layer is appended with its default and written while it is in
  // cache (filling whole layers first and scattering the cells into them missed the cache per
  // cell).
  std::vector<float> data[LAYERS];
  for (auto& d : data)
    d.reserve(geometry_.cells());
  float* row[LAYERS];  // this row of each layer
  auto at = [&](Layer l, int cx) -> float& { return row[l][cx]; };
  bool any_gap = false;
  // height_motion_var: the motion variance of the cell's heights, NaN = no heights kept.
  auto write = [&](const Cell& c, int cx, Knowledge knowledge, double motion_var, double height_motion_var) {
    at(MOTION, cx) = static_cast<float>(motion_var);
    at(KNOW, cx) = static_cast<float>(knowledge);
    if (std::isnan(height_motion_var))
      return;
    const std::uint32_t n = c.count;
    at(MEAN, cx) = c.h;
    at(VARIANCE, cx) = n > 1 ? static_cast<float>(c.pts_m2 / (n - 1)) : 0.0f;
    at(COUNT, cx) = static_cast<float>(n);
    at(MIN, cx) = c.min;
    at(MAX, cx) = c.max;
    at(EST, cx) = static_cast<float>(c.est_var + height_motion_var);
    at(GAP, cx) = c.gap_floor;
    at(CEIL, cx) = c.ceiling;
    at(CLS, cx) = c.cls;
    switch (static_cast<CellClass>(c.cls))
    {
      case CellClass::VERTICAL: at(ELEV, cx) = c.max; break;
      case CellClass::GAP:
        at(ELEV, cx) = c.gap_floor;
        any_gap = true;
        break;
      default: at(ELEV, cx) = c.h;
    }
  };
  for (int cy = 0; cy < h; ++cy)
  {
    for (int l = 0; l < LAYERS; ++l)
    {
      data[l].insert(data[l].end(), W,
                     l == COUNT  ? 0.0f
                     : l == KNOW ? static_cast<float>(Knowledge::NEVER_SEEN)
                                 : NaNf);
      row[l] = data[l].data() + static_cast<std::size_t>(cy) * W;
    }
    if (!config_.fuse_sweeps)
    {
      // Replace mode: only the last sweep's cells hold data, so visit just those of this row.
      const std::size_t first = static_cast<std::size_t>(positiveMod(cy + offset_y_, h)) * W;
      for (auto it = std::lower_bound(last_touched_.begin(), last_touched_.end(), first);
           it != last_touched_.end() && *it < first + W; ++it)
        if (cells_[*it].count > 0)  // not cleared by a move since
          write(cells_[*it], positiveMod(static_cast<int>(*it - first) - offset_x_, w), Knowledge::MEASURED, 0.0, 0.0);
    }
    else
    {
      const double y_m = geometry_.cellCenterY(cy);
      for (int cx = 0; cx < w; ++cx)
      {
        const Cell& c = cells_[storageIndex(cx, cy)];
        if (c.count == 0 && !std::isfinite(c.drove_pos_sigma))
          continue;
        double motion_var = 0.0, height_motion_var = 0.0;
        const Knowledge k = knowledgeOf(c, geometry_.cellCenterX(cx), y_m, motion_var, height_motion_var);
        if (k != Knowledge::NEVER_SEEN)  // forgotten cells stay unknown
          write(c, cx, k, motion_var, height_motion_var);
      }
    }
  }
  ElevationMap map(geometry_);
  for (int l = 0; l < LAYERS; ++l)
    map.add(*names[l], std::move(data[l]));
  if (any_gap)
    inferOverhangs(map);
  return map;
}

void ElevationGrid::inferOverhangs(ElevationMap& map) const
{
  if (config_.overhang_search_m <= 0.0)
    return;
  const int w = geometry_.width, h = geometry_.height;
  const int r = std::max(1, static_cast<int>(std::lround(config_.overhang_search_m / geometry_.resolution_m)));
  auto& cls = map.layer(layer::CLASS);
  auto& mn = map.layer(layer::MIN);
  auto& gap = map.layer(layer::GAP_FLOOR);
  auto& ceil = map.layer(layer::CEILING);
  auto& elev = map.layer(layer::ELEVATION);
  const float gap_class = static_cast<float>(CellClass::GAP);
  // -1 where a proven gap is, so the window minimum finds GAP cells nearby.
  std::vector<float> gap_mark(cls.size(), NaNf);
  for (std::size_t i = 0; i < cls.size(); ++i)
    if (cls[i] == gap_class)
      gap_mark[i] = -1.0f;
  const std::vector<float> near_gap = detail::windowMin(gap_mark, w, h, r);
  // The floor near a cell: the lowest point of the ordinary cells and the floors under gaps.
  std::vector<float> floor(mn.size(), NaNf);
  for (std::size_t i = 0; i < mn.size(); ++i)
    floor[i] = cls[i] == gap_class ? gap[i] : mn[i];
  const std::vector<float> low = detail::windowMin(floor, w, h, r);
  for (std::size_t i = 0; i < cls.size(); ++i)
  {
    if (!(near_gap[i] < 0.0f) || cls[i] == gap_class || !std::isfinite(mn[i]) || !std::isfinite(low[i]))
      continue;
    if (mn[i] - low[i] > config_.gap_clearance_m)
    {
      cls[i] = gap_class;
      gap[i] = low[i];
      ceil[i] = mn[i];
      elev[i] = low[i];
    }
  }
}
}  // namespace rover_turn_assist::elevation
