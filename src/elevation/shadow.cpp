#include "rover_turn_assist/elevation/shadow.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
void ShadowConfig::validate() const
{
  auto check = [](double v, double lo, double hi, const char* name) {
    if (!std::isfinite(v) || v < lo || v > hi)
      throw ConfigError(std::string("shadows: ") + name + " = " + std::to_string(v) + " must be in [" +
                        std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  check(min_occluder_m, 0.0, 10.0, "shadow_min_height_m");
  check(max_rise_m, 0.0, 10.0, "max_rise_m");
  check(crossable_gap_m, 0.0, 10.0, "crossable_gap_m");
}

Eigen::Vector3d boundingLaserOrigin(const common::VehicleGeometry& vehicle, const Eigen::Isometry3d& T_map_base)
{
  // The origin's height is a sinusoid of the tilt: sampling at 0.5 deg finds its top within
  // a fraction of a millimetre for any mount a few centimetres off the axis.
  Eigen::Vector3d best = (T_map_base * vehicle.laserPose(vehicle.tilt_min_rad)).translation();
  const double step = 0.5 * M_PI / 180.0;
  for (double t = vehicle.tilt_min_rad; t <= vehicle.tilt_max_rad + 1e-12; t += step)
  {
    const Eigen::Vector3d o = (T_map_base * vehicle.laserPose(std::min(t, vehicle.tilt_max_rad))).translation();
    if (o.z() > best.z())
      best = o;
  }
  return best;
}

namespace
{
/// One cell an unknown run of a ray passes.
struct RunCell
{
  std::size_t index;
  double d;  ///< horizontal distance from the laser [m]
};
}  // namespace

ShadowStats classifyShadows(ElevationMap& map, const Eigen::Vector3d& laser, const ShadowConfig& config)
{
  config.validate();
  const GridGeometry& g = map.geometry();
  const std::vector<float>& hgt = map.has(layer::FILTERED) ? map.layer(layer::FILTERED) : map.layer(layer::ELEVATION);
  std::vector<float>& knowledge = map.layer(layer::KNOWLEDGE);
  // Where the rays went: the highest point of each hit cell (a higher point draws a higher, safer
  // bound; the filtered height is smoothed and can lie below what the ray hit).
  const std::vector<float>& hit = map.has(layer::MAX) ? map.layer(layer::MAX) : hgt;
  std::vector<float>& bound_layer = map.add(layer::SHADOW_BOUND);
  ShadowStats stats;
  if (!config.enabled || g.cells() == 0 || !laser.allFinite())
    return stats;
  const std::size_t n = g.cells();
  // Per cell over all rays through it: a shadow run passed it, a run through it was not bounded,
  // the highest bound.
  std::vector<std::uint8_t> shadow(n, 0), fail(n, 0);
  std::vector<float> bound(n, -std::numeric_limits<float>::infinity());

  const float measured = static_cast<float>(Knowledge::MEASURED);
  const double res = g.resolution_m, zl = laser.z();
  double reach = 0.0;
  for (double x : {g.origin_x_m, g.origin_x_m + g.width * res})
    for (double y : {g.origin_y_m, g.origin_y_m + g.height * res})
      reach = std::max(reach, std::hypot(x - laser.x(), y - laser.y()));
  const double ds = res;
  const int rays = std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * reach / ds)));
  const int samples = static_cast<int>(std::ceil(reach / ds));
  std::vector<RunCell> run;
  for (int r = 0; r < rays; ++r)
  {
    const double a = 2.0 * M_PI * r / rays, ca = std::cos(a), sa = std::sin(a);
    double horizon = -std::numeric_limits<double>::infinity();  // steepest slope from L over known cells
    bool have_f = false;
    double d_f = 0.0, z_f = 0.0, horizon_at_run = horizon;
    std::size_t last = n;
    run.clear();
    auto failRun = [&]() {
      for (const RunCell& c : run)
        fail[c.index] = 1;
      run.clear();
    };
    for (int k = 1; k <= samples; ++k)
    {
      const double d = k * ds;
      int cx, cy;
      g.worldToCell(laser.x() + d * ca, laser.y() + d * sa, cx, cy);
      if (!g.inside(cx, cy))
      {
        // Beyond the map nothing is known: the run has no far edge.
        failRun();
        have_f = false;
        last = n;
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(cy) * g.width + cx;
      if (i == last)
        continue;
      last = i;
      if (!std::isfinite(hgt[i]))
      {
        if (run.empty())
          horizon_at_run = horizon;
        run.push_back({i, d});
        continue;
      }
      // Only a cell this sweep's rays hit is evidence of where a ray went; a filled or
      // remembered height is not, so such a cell neither ends a run nor raises the horizon.
      if (knowledge[i] != measured || !std::isfinite(hit[i]))
        continue;
      const float z = hit[i];
      const double slope = (z - zl) / d;
      if (!run.empty())
      {
        if (!have_f)
          failRun();
        else
        {
          // The ray that reached this cell passed over the run: the bound. A horizon slightly
          // above it (range noise) would mean the ray could not have come through, so the higher
          // of the two is kept.
          const double s = std::max(slope, horizon_at_run);
          const double d0 = run.front().d;
          const bool is_shadow = zl + horizon_at_run * d0 > z + config.min_occluder_m;
          // The shadow proper ends where the horizon meets P's height; the rest of the run is the
          // gap to the next scan line. Each stretch must be one the wheels bridge.
          const double d_end = horizon_at_run < 0.0 ? std::clamp((z - zl) / horizon_at_run, d_f, d) : d;
          // A horizon passing above P itself means the ray that reached P did not cross the
          // horizon's cell but passed beside it (rays are a cell apart): the run lies along an
          // occluder's edge, where the hidden cells may be on the occluder, above the line.
          const bool beside = zl + horizon_at_run * d > z + config.min_occluder_m;
          const bool ok = !beside && d_end - d_f <= config.crossable_gap_m && d - d_end <= config.crossable_gap_m &&
                          zl + s * d0 - std::min<double>(z_f, z) <= config.max_rise_m;
          for (const RunCell& c : run)
          {
            shadow[c.index] |= is_shadow;
            fail[c.index] |= !ok;
            bound[c.index] = std::max(bound[c.index], static_cast<float>(zl + s * c.d));
          }
          run.clear();
        }
      }
      horizon = std::max(horizon, slope);
      have_f = true;
      d_f = d;
      z_f = z;
    }
    failRun();
  }

  const float never = static_cast<float>(Knowledge::NEVER_SEEN), between = static_cast<float>(Knowledge::BETWEEN_LINES);
  // A ray crosses a cell within half a cell of its centre, so a measured neighbour above the
  // bound (the edge of a surface the ray passed beside) may reach into the cell. Along the ray
  // the bound falls by the ray's descent over the cell, which the neighbour before it may exceed.
  auto neighbourAbove = [&](std::size_t i) {
    const int x = static_cast<int>(i % g.width), y = static_cast<int>(i / g.width);
    const double d = std::max(res, std::hypot(g.cellCenterX(x) - laser.x(), g.cellCenterY(y) - laser.y()));
    const double limit = bound[i] + std::max(0.0, zl - bound[i]) * 1.5 * res / d;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (!g.inside(x + dx, y + dy))
          continue;
        const std::size_t j = static_cast<std::size_t>(y + dy) * g.width + (x + dx);
        if (knowledge[j] == measured && hit[j] > limit)
          return true;
      }
    return false;
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    if (std::isfinite(hgt[i]) || !shadow[i] || (knowledge[i] != never && knowledge[i] != between))
      continue;
    if (fail[i] || neighbourAbove(i))
    {
      knowledge[i] = static_cast<float>(Knowledge::SHADOWED);
      ++stats.shadowed;
    }
    else
    {
      knowledge[i] = static_cast<float>(Knowledge::BOUNDED);
      bound_layer[i] = bound[i];
      ++stats.bounded;
    }
  }
  return stats;
}
}  // namespace rover_turn_assist::elevation
