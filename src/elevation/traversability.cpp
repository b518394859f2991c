#include "rover_turn_assist/elevation/traversability.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "filters/filter_ops.h"
#include "window_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
constexpr float INF = std::numeric_limits<float>::infinity();

/// Sums of one row of plane-fit windows: box of m, mh, mh^2, ramp of mh, ramp of m.
enum PlaneChannel
{
  BM,
  BMH,
  BMH2,
  RMH,
  RM,
  CH
};

/// One row step of the plane fit's column sums: the ramps lose the box (every offset drops by
/// one), the leaving row's sums go out of the box (its ramp weight drop_weight), the entering
/// row's come in (add_weight). Per column the operations are those of a pass per step in that
/// order, so the sums are bit-identical to such passes. A missing row is a row of zeros, which
/// changes no sum (none is ever -0).
RTA_ROW_LOOP void stepColumns(std::size_t W, const float* const* drop, double drop_weight, const float* const* add,
                              double add_weight, double* __restrict n, double* __restrict s, double* __restrict ss,
                              double* __restrict sx, double* __restrict nx, double* __restrict ramp_mh,
                              double* __restrict ramp_m)
{
  const float *d_m = drop[BM], *d_mh = drop[BMH], *d_mh2 = drop[BMH2], *d_rmh = drop[RMH], *d_rm = drop[RM];
  const float *a_m = add[BM], *a_mh = add[BMH], *a_mh2 = add[BMH2], *a_rmh = add[RMH], *a_rm = add[RM];
  for (std::size_t x = 0; x < W; ++x)
  {
    const double rmh = ramp_mh[x] - s[x] + drop_weight * d_mh[x];
    const double rm = ramp_m[x] - n[x] + drop_weight * d_m[x];
    n[x] = n[x] - d_m[x] + a_m[x];
    s[x] = s[x] - d_mh[x] + a_mh[x];
    ss[x] = ss[x] - d_mh2[x] + a_mh2[x];
    sx[x] = sx[x] - d_rmh[x] + a_rmh[x];
    nx[x] = nx[x] - d_rm[x] + a_rm[x];
    ramp_mh[x] = rmh + add_weight * a_mh[x];
    ramp_m[x] = rm + add_weight * a_m[x];
  }
}

/// Row sums from the prefix sums (in double, over a row padded with k unknown cells each side)
/// of m, mh, mh^2 and of t m, t mh (t: padded position): box = P[x+2k+1] - P[x], ramp =
/// Q[x+2k+1] - Q[x] - (x+k) box.
RTA_ROW_LOOP void rowSumsFromPrefix(std::size_t W, std::size_t k, const double* pm, const double* ph, const double* ph2,
                                    const double* qm, const double* qh, float* const* out)
{
  float* __restrict o_m = out[BM];
  float* __restrict o_mh = out[BMH];
  float* __restrict o_mh2 = out[BMH2];
  float* __restrict o_rmh = out[RMH];
  float* __restrict o_rm = out[RM];
  const std::size_t span = 2 * k + 1;
  for (std::size_t x = 0; x < W; ++x)
  {
    // Through int: a 64-bit integer to double does not vectorise before AVX-512.
    const double centre = static_cast<double>(static_cast<int>(x + k));
    const double box_m = pm[x + span] - pm[x], box_h = ph[x + span] - ph[x];
    o_m[x] = static_cast<float>(box_m);
    o_mh[x] = static_cast<float>(box_h);
    o_mh2[x] = static_cast<float>(ph2[x + span] - ph2[x]);
    o_rm[x] = static_cast<float>(qm[x + span] - qm[x] - centre * box_m);
    o_rmh[x] = static_cast<float>(qh[x + span] - qh[x] - centre * box_h);
  }
}

/// Local least-squares plane of the known heights over a (2k+1)^2 window (cropped at the
/// border) of every known cell: its squared gradient and the RMS of the heights about it. With
/// offsets i, j in x, y, m = 1 for a known cell (0 unknown) and h its height (0 unknown), the
/// window sums are n = sum m, s = sum m h, ss = sum m h^2, sx = sum i m h, nx = sum i m,
/// sy = sum j m h, ny = sum j m. Unknown cells count as the centre height (no evidence of
/// slope), so gx = (sx - h_c nx) / (res sum i^2 over a full window).
///
/// Two fused passes whose cost does not grow with k, writing only the two results: each row is
/// summed along x from prefix sums in double into a ring of 2k+2 rows; the columns follow by
/// running sums in double (the box adds the entering row and drops the leaving one; the ramp
/// follows R(y) = R(y-1) + k v(y-k-1) + (k+1) v(y+k) - B(y)). Rows without a known cell are
/// skipped (their sums are zeros).
void planeFit(const std::vector<float>& hgt, int w, int h, int k, double resolution_m, std::vector<float>& grad2,
              std::vector<float>& rough)
{
  const std::size_t W = static_cast<std::size_t>(w);
  const int ring = 2 * k + 2;
  thread_local std::vector<float> rows;
  rows.resize(static_cast<std::size_t>(CH * ring) * W);
  std::vector<char> row_known(static_cast<std::size_t>(ring), 0);
  std::vector<const float*> sums_of(static_cast<std::size_t>(ring) * CH);
  for (int r = 0; r < ring; ++r)
    for (int c = 0; c < CH; ++c)
      sums_of[static_cast<std::size_t>(r) * CH + c] = rows.data() + (static_cast<std::size_t>(r) * CH + c) * W;
  // The sums of row y, null if it has no known cell.
  auto rowSums = [&](int y) {
    return row_known[y % ring] ? sums_of.data() + static_cast<std::size_t>(y % ring) * CH : nullptr;
  };
  const std::size_t L = W + 2 * static_cast<std::size_t>(k) + 1;
  thread_local std::vector<double> pm, ph, ph2, qm, qh;
  for (auto* p : {&pm, &ph, &ph2, &qm, &qh})
    p->resize(L);
  auto sumRow = [&](int y) {
    const float* src = hgt.data() + static_cast<std::size_t>(y) * W;
    row_known[y % ring] = std::any_of(src, src + W, [](float v) { return v == v; });
    if (!row_known[y % ring])
      return;
    double am = 0.0, ah = 0.0, ah2 = 0.0, bm = 0.0, bh = 0.0;
    auto store = [&](std::size_t t) {
      pm[t] = am;
      ph[t] = ah;
      ph2[t] = ah2;
      qm[t] = bm;
      qh[t] = bh;
    };
    const std::size_t pad = static_cast<std::size_t>(k);
    std::size_t t = 0;
    for (; t < pad; ++t)
      store(t);
    // Without a branch on the cell (known cells are scattered: it mispredicts): an unknown cell
    // adds zeros, which change no sum (none is ever -0).
    for (; t < W + pad; ++t)
    {
      store(t);
      const float v = src[t - pad];
      const bool known = v == v;
      const double m = known ? 1.0 : 0.0, d = known ? static_cast<double>(v) : 0.0, u = static_cast<double>(t);
      am += m;
      ah += d;
      ah2 += d * d;
      bm += m * u;
      bh += u * d;
    }
    for (; t < L; ++t)
      store(t);
    float* out[CH];
    for (int c = 0; c < CH; ++c)
      out[c] = rows.data() + (static_cast<std::size_t>(y % ring) * CH + c) * W;
    rowSumsFromPrefix(W, static_cast<std::size_t>(k), pm.data(), ph.data(), ph2.data(), qm.data(), qh.data(), out);
  };
  const std::vector<float> zero_row(W, 0.0f);
  const float* const zeros[CH] = {zero_row.data(), zero_row.data(), zero_row.data(), zero_row.data(), zero_row.data()};
  // Column sums: box of the five row sums, and ramps of the box of m and of mh.
  std::vector<double> acc(CH * W, 0.0), ramp_mh(W, 0.0), ramp_m(W, 0.0);
  double* n = acc.data() + BM * W;
  double* s = acc.data() + BMH * W;
  double* ss = acc.data() + BMH2 * W;
  double* sx = acc.data() + RMH * W;
  double* nx = acc.data() + RM * W;
  const double sum_i2 = (2.0 * k + 1.0) * k * (k + 1.0) * (2.0 * k + 1.0) / 3.0;
  const double inv_denom = 1.0 / (sum_i2 * resolution_m);
  // Variance of a plane z = gx x + gy y over the full window, per unit gradient squared.
  const double plane_var_per_grad2 = resolution_m * resolution_m * k * (k + 1) / 3.0;
  grad2.resize(hgt.size());
  rough.resize(hgt.size());
  for (int y = 0; y <= std::min(k, h - 1); ++y)
  {
    sumRow(y);
    if (const float* const* in = rowSums(y))
      for (std::size_t x = 0; x < W; ++x)
      {
        n[x] += in[BM][x];
        s[x] += in[BMH][x];
        ss[x] += in[BMH2][x];
        sx[x] += in[RMH][x];
        nx[x] += in[RM][x];
        ramp_mh[x] += static_cast<double>(y) * in[BMH][x];
        ramp_m[x] += static_cast<double>(y) * in[BM][x];
      }
  }
  for (int y = 0; y < h; ++y)
  {
    if (y > 0)
    {
      // Every offset drops by one: ramp -= box(y-1); the leaving row had offset -k - 1 after
      // that shift, the entering row has +k.
      const int add = y + k, drop = y - k - 1;
      if (add < h)
        sumRow(add);
      const float* const* leaving = drop >= 0 ? rowSums(drop) : nullptr;
      const float* const* entering = add < h ? rowSums(add) : nullptr;
      stepColumns(W, leaving ? leaving : zeros, k + 1.0, entering ? entering : zeros, k, n, s, ss, sx, nx,
                  ramp_mh.data(), ramp_m.data());
    }
    const float* src = hgt.data() + static_cast<std::size_t>(y) * W;
    float* g2 = grad2.data() + static_cast<std::size_t>(y) * W;
    float* ro = rough.data() + static_cast<std::size_t>(y) * W;
    for (std::size_t x = 0; x < W; ++x)
    {
      if (!(src[x] == src[x]))
        continue;
      const double hc = src[x];
      const double gx = (sx[x] - hc * nx[x]) * inv_denom;
      const double gy = (ramp_mh[x] - hc * ramp_m[x]) * inv_denom;
      const double gg = gx * gx + gy * gy;
      const double mean = s[x] / n[x];
      const double var = ss[x] / n[x] - mean * mean;
      g2[x] = static_cast<float>(gg);
      ro[x] = static_cast<float>(std::sqrt(std::max(0.0, var - gg * plane_var_per_grad2)));
    }
  }
}

int cellsFor(double length_m, double resolution_m)
{
  return std::max(1, static_cast<int>(std::lround(length_m / resolution_m)));
}

/// A ceiling cell: index and height.
struct CeilingCell
{
  std::size_t index;
  float z;
};

/// The cells of the ceiling layer without the false ceilings of wall faces: a VERTICAL cell's
/// gap is not real where an 8-neighbour that is VERTICAL without any gap (no ceiling) spans it,
/// i.e. has points from at least interval_join below the ceiling up to the ceiling.
std::vector<CeilingCell> confirmedCeilings(const ElevationMap& map, const std::vector<float>& cls,
                                           double interval_join_m)
{
  std::vector<CeilingCell> cells;
  const std::vector<float>& ceiling = map.layer(layer::CEILING);
  const bool spans = map.has(layer::MIN) && map.has(layer::MAX);
  const std::vector<float>* mn = spans ? &map.layer(layer::MIN) : nullptr;
  const std::vector<float>* mx = spans ? &map.layer(layer::MAX) : nullptr;
  const int w = map.geometry().width, h = map.geometry().height;
  const float vertical = static_cast<float>(CellClass::VERTICAL);
  const float join = static_cast<float>(interval_join_m);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float c = ceiling[i];
      if (!std::isfinite(c))
        continue;
      bool confirmed = true;
      if (spans && cls[i] == vertical)
      {
        for (int dy = -1; dy <= 1 && confirmed; ++dy)
          for (int dx = -1; dx <= 1 && confirmed; ++dx)
          {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h)
              continue;
            const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
            confirmed = !(cls[n] == vertical && std::isnan(ceiling[n]) && (*mn)[n] <= c - join && (*mx)[n] >= c);
          }
      }
      if (confirmed)
        cells.push_back({i, c});
    }
  return cells;
}

/// The ceilings over the floor in a rectangle of the grid; none outside it.
struct CeilingPatch
{
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<float> z;  ///< +infinity: no ceiling
  float at(int x, int y) const
  {
    x -= x0;
    y -= y0;
    return x >= 0 && y >= 0 && x < w && y < h ? z[static_cast<std::size_t>(y) * w + x] : INF;
  }
};

/// Morphological closing of the ceiling cells with a (2r+1)^2 square, each closed cell carrying
/// the lowest ceiling of its window: a table top sampled every few cells covers the floor cells
/// between its samples, but does not grow beyond them (a dilation would: a stray wall point above
/// the floor at a wall's foot would make the floor beside the wall lethal). Ceilings are rare
/// (walls' feet, tables), so only their bounding box grown by 2r is closed: the cells the
/// dilation covers lie within r of a ceiling, so their whole window is inside it.
CeilingPatch closeCeilings(const std::vector<CeilingCell>& cells, int w, int h, int r)
{
  CeilingPatch patch;
  if (cells.empty())
    return patch;
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (const CeilingCell& c : cells)
  {
    const int x = static_cast<int>(c.index % w), y = static_cast<int>(c.index / w);
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  patch.x0 = std::max(0, x0 - 2 * r);
  patch.y0 = std::max(0, y0 - 2 * r);
  patch.w = std::min(w - 1, x1 + 2 * r) - patch.x0 + 1;
  patch.h = std::min(h - 1, y1 + 2 * r) - patch.y0 + 1;
  std::vector<float> sub(static_cast<std::size_t>(patch.w) * patch.h, INF);
  for (const CeilingCell& c : cells)
  {
    const int x = static_cast<int>(c.index % w) - patch.x0, y = static_cast<int>(c.index / w) - patch.y0;
    sub[static_cast<std::size_t>(y) * patch.w + x] = c.z;
  }
  patch.z = detail::windowMin(sub, patch.w, patch.h, r);
  std::vector<float> covered(patch.z.size());
  for (std::size_t i = 0; i < covered.size(); ++i)
    covered[i] = patch.z[i] < INF ? 1.0f : 0.0f;
  const std::vector<float> all_covered = detail::windowMin(covered, patch.w, patch.h, r);
  for (std::size_t i = 0; i < covered.size(); ++i)
    if (all_covered[i] < 1.0f)
      patch.z[i] = INF;
  return patch;
}

/// Unknown cells inside the boxes placed at pose become free.
void clearAssumedFree(const GridGeometry& g, const std::vector<float>& hgt, const std::vector<RobotBox>& boxes,
                      const RobotPose& pose, common::OccupancyGrid& grid)
{
  for (const RobotBox& b : boxes)
    common::forEachCellInRect(g.origin_x_m, g.origin_y_m, g.resolution_m, g.width, g.height,
                              {b.min_x_m, b.max_x_m, b.min_y_m, b.max_y_m}, pose.x_m, pose.y_m, pose.yaw_rad,
                              [&](int cx, int cy) {
                                const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
                                if (!std::isfinite(hgt[i]))
                                  grid.data[i] = 0;
                              });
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
  if (bounded_cost < 0 || bounded_cost > 99)
    throw ConfigError("traversability: bounded_cost = " + std::to_string(bounded_cost) + " must be in 0..99");
  if (unknown_value != common::OccupancyGrid::UNKNOWN && (unknown_value < 0 || unknown_value > 100))
    throw ConfigError("traversability: unknown_value = " + std::to_string(unknown_value) + " must be -1 or 0..100");
}

common::OccupancyGrid gridLike(const ElevationMap& map, std::int8_t fill)
{
  const GridGeometry& g = map.geometry();
  common::OccupancyGrid grid;
  grid.frame_id = map.frame_id;
  grid.resolution_m = g.resolution_m;
  grid.width = g.width;
  grid.height = g.height;
  grid.origin_x_m = g.origin_x_m;
  grid.origin_y_m = g.origin_y_m;
  grid.data.assign(g.cells(), fill);
  return grid;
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

  // Lowest and highest known height around each cell (NaN ignored).
  const int step_r = cellsFor(config.step_window_m, g.resolution_m);
  const std::vector<float> low = detail::windowMin(hgt, w, h, step_r);
  std::vector<float> negated(n);
  std::transform(hgt.begin(), hgt.end(), negated.begin(), [](float v) { return -v; });
  const std::vector<float> minus_high = detail::windowMin(negated, w, h, step_r);
  // The largest rise across the step window that is both a climbable step and no steeper than
  // the slope limit.
  const double climbable_rise_m =
      std::min(config.max_step_m, 2.0 * step_r * g.resolution_m * std::tan(config.max_slope_rad));
  // The ceiling over each cell: a floor under a table.
  const CeilingPatch ceiling = map.has(layer::CEILING)
                                   ? closeCeilings(confirmedCeilings(map, cls, config.interval_join_m), w, h,
                                                   cellsFor(config.ceiling_window_m, g.resolution_m))
                                   : CeilingPatch{};

  // Local plane fit over the slope window: slope and roughness.
  std::vector<float> grad2, rough;
  planeFit(hgt, w, h, cellsFor(config.slope_window_m, g.resolution_m), g.resolution_m, grad2, rough);

  common::OccupancyGrid grid = gridLike(map, static_cast<std::int8_t>(config.unknown_value));

  // Known, non-lethal cells not yet visited by the plateau search below.
  std::vector<std::uint8_t> open(n, 0);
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
      const double headroom = ceiling.at(x, y) - hgt[i];
      if (headroom > config.max_step_m && headroom < config.gap_clearance_m)
      {
        grid.data[i] = common::OccupancyGrid::LETHAL;  // under something lower than the rover
        continue;
      }
      const double step = hgt[i] - low[i];
      const double slope = std::atan(std::sqrt(static_cast<double>(grad2[i])));
      // Where all the heights within the step window lie within a climbable rise of each other,
      // a steep plane over the (smaller) slope window is the edge of a step the wheels climb and
      // the chassis clears: it costs what that rise costs. A slope beyond the limit that tilts
      // the rover spans the step window and rises more than that across it; an obstacle's foot
      // lies within the relief of its top.
      const double relief = -minus_high[i] - low[i];
      const double slope_ratio = relief <= climbable_rise_m
                                     ? std::min(slope / config.max_slope_rad, relief / climbable_rise_m)
                                     : slope / config.max_slope_rad;
      const double ratio = std::max({step / config.max_step_m, slope_ratio, rough[i] / config.max_roughness_m});
      if (ratio > 1.0)
      {
        grid.data[i] = common::OccupancyGrid::LETHAL;
        continue;
      }
      grid.data[i] = static_cast<std::int8_t>(std::lround(99.0 * std::max(0.0, ratio)));
      open[i] = 1;
    }

  // Plateaus: the top of an obstacle wider than the step window passes the local tests, but
  // it is a region of non-lethal cells (cut off by the lethal rim) whose lowest cell is still a
  // step above the ground just beyond the rim. Such a region is lethal as a whole.
  const std::vector<float> ground =
      detail::windowMin(hgt, w, h, cellsFor(config.step_window_m + config.slope_window_m, g.resolution_m) + 1);
  std::vector<std::size_t> stack, members;
  for (std::size_t start = 0; start < n; ++start)
  {
    if (!open[start])
      continue;
    members.clear();
    stack.assign(1, start);
    open[start] = 0;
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
      const bool ok[4] = {x > 0, x<w - 1, y> 0, y < h - 1};
      for (int k = 0; k < 4; ++k)
        if (ok[k] && open[nb[k]])
        {
          open[nb[k]] = 0;
          stack.push_back(nb[k]);
        }
    }
    const bool plateau = comp_min - ground_min > config.max_step_m;
    for (std::size_t c : members)
    {
      if (plateau)
        grid.data[c] = common::OccupancyGrid::LETHAL;
      else if (static_cast<int>(cls[c]) != static_cast<int>(CellClass::GAP))  // keep "drivable under an overhang"
        cls[c] = static_cast<float>(CellClass::TRAVERSABLE);
    }
  }
  if (map.has(layer::KNOWLEDGE))
  {
    const std::vector<float>& knowledge = map.layer(layer::KNOWLEDGE);
    const float bounded = static_cast<float>(Knowledge::BOUNDED);
    for (std::size_t i = 0; i < n; ++i)
      if (knowledge[i] == bounded && !std::isfinite(hgt[i]))
        grid.data[i] = static_cast<std::int8_t>(config.bounded_cost);
  }
  clearAssumedFree(g, hgt, assumed_free, pose, grid);
  if (map.has(layer::KNOWLEDGE))
  {
    // The rover stood there: free, whatever an older sweep remembered.
    const std::vector<float>& knowledge = map.layer(layer::KNOWLEDGE);
    for (std::size_t i = 0; i < n; ++i)
      if (knowledge[i] == static_cast<float>(Knowledge::DRIVEN_OVER))
        grid.data[i] = 0;
  }
  return grid;
}
}  // namespace rover_turn_assist::elevation
