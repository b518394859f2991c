#include "rover_turn_assist/sim/laser_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"
#include "rover_turn_assist/sim/world.h"

namespace rover_turn_assist::sim
{
namespace
{
constexpr double NO_HIT = -1.0;
constexpr double MAX_RANGE_M = UrgCodes::MAX_RANGE_MM / 1000.0;
}  // namespace

void LaserModelConfig::validate() const
{
  const std::string model = "laser model: ";
  common::requireNonNegative(range_noise_m, model + "range_noise_m");
  common::requirePositive(range_gain, model + "range_gain");
  common::requireFinite(range_offset_m, model + "range_offset_m");
  common::requireFinite(mount_roll_rad, model + "mount_roll_rad");
  common::requireFinite(mount_yaw_rad, model + "mount_yaw_rad");
  if (!(max_incidence_rad > 0.0 && max_incidence_rad <= M_PI / 2))
    throw ConfigError("laser model: max_incidence_rad must lie in (0, pi/2]");
  common::requirePositive(mixed_pixel_jump_m, model + "mixed_pixel_jump_m");
}

double UrgGeometry::angle(int step) { return (step - FRONT_STEP) * 2.0 * M_PI / RESOLUTION; }

LaserModel::LaserModel(const Terrain* terrain, const common::VehicleGeometry& geometry, const LaserModelConfig& config)
  : terrain_(terrain),
    geometry_(geometry),
    config_(config),
    rng_(config.seed)
{
  config.validate();
  // The sensor sits crooked on its bracket (laser_mount_joint), so the misalignment turns with the
  // tilt: the calibration estimates exactly this rotation.
  T_tilt_laser_misaligned_ = geometry.T_tilt_laser * Eigen::AngleAxisd(config.mount_yaw_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(config.mount_roll_rad, Eigen::Vector3d::UnitX());
}

Eigen::Isometry3d LaserModel::laserInBase(double tilt_rad) const
{
  return geometry_.T_base_tilt_base * geometry_.T_tilt_base_tilt0 *
         Eigen::Isometry3d(Eigen::AngleAxisd(tilt_rad, geometry_.tilt_axis)) * T_tilt_laser_misaligned_;
}

Eigen::Isometry3d LaserModel::laserInWorld(const Pose2& pose, double tilt_rad) const
{
  return baseTransform(pose, terrain_->groundContact(pose)) * laserInBase(tilt_rad);
}

double LaserModel::castStep(const Eigen::Isometry3d& T_world_laser, double angle_rad, double& incidence_rad) const
{
  const Eigen::Vector3d dir = T_world_laser.linear() * Eigen::Vector3d(std::cos(angle_rad), std::sin(angle_rad), 0.0);
  // Cast as far as a true range can still be reported within 5.6 m once gain and offset apply.
  const double reach = (MAX_RANGE_M - std::min(0.0, config_.range_offset_m)) / config_.range_gain + 0.1;
  const double d = terrain_->castRay(T_world_laser.translation(), dir, reach, incidence_rad);
  return d >= 0.0 ? d : NO_HIT;
}

void LaserModel::scan(const Pose2& pose, const std::function<double(double)>& tilt_at, double step0_time_s,
                      UrgRawScan& out, std::vector<double>* true_ranges_m)
{
  constexpr int N = UrgGeometry::STEPS;
  const Eigen::Isometry3d T_world_base = baseTransform(pose, terrain_->groundContact(pose));
  std::vector<Eigen::Isometry3d> T_world_laser(N, Eigen::Isometry3d::Identity());
  std::vector<double> dist(N, NO_HIT), incidence(N, 0.0);
  for (int s = UrgGeometry::FIRST_STEP; s <= UrgGeometry::LAST_STEP; ++s)
  {
    T_world_laser[s] = T_world_base * laserInBase(tilt_at(step0_time_s + s * UrgGeometry::STEP_TIME_S));
    dist[s] = castStep(T_world_laser[s], UrgGeometry::angle(s), incidence[s]);
  }
  if (true_ranges_m)
  {
    true_ranges_m->assign(N, std::numeric_limits<double>::quiet_NaN());
    for (int s = 0; s < N; ++s)
      if (dist[s] != NO_HIT)
        (*true_ranges_m)[s] = dist[s];
  }

  out.assign(N, UrgCodes::NOT_MEASURABLE);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double half_width = 2.0 * M_PI / UrgGeometry::RESOLUTION / 3.0;
  for (int s = UrgGeometry::FIRST_STEP; s <= UrgGeometry::LAST_STEP; ++s)
  {
    double d = dist[s];
    if (d == NO_HIT)
    {
      out[s] = UrgCodes::NO_RETURN;
      continue;
    }
    auto jump = [&](int n) { return dist[n] != NO_HIT && std::abs(dist[n] - d) > config_.mixed_pixel_jump_m; };
    if (config_.mixed_pixels && (jump(s - 1) || jump(s + 1)))
    {
      // The beam spot straddles a depth edge: the sensor averages the returns it sees inside it.
      double sum = d, lo = d, hi = d, unused = 0.0;
      int hits = 1;
      for (double side : {-half_width, half_width})
      {
        const double e = castStep(T_world_laser[s], UrgGeometry::angle(s) + side, unused);
        if (e == NO_HIT)
          continue;
        sum += e;
        ++hits;
        lo = std::min(lo, e);
        hi = std::max(hi, e);
      }
      if (hi - lo > config_.mixed_pixel_jump_m)
        d = sum / hits;
    }
    // Beyond the maximum nothing comes back whatever the angle; nearer, a grazing spot is too weak.
    if (config_.range_gain * d + config_.range_offset_m > MAX_RANGE_M)
    {
      out[s] = UrgCodes::NO_RETURN;
      continue;
    }
    if (incidence[s] > config_.max_incidence_rad)
    {
      out[s] = UrgCodes::OTHERS;
      continue;
    }
    double measured = config_.range_gain * d + config_.range_offset_m;
    if (config_.range_noise_m > 0.0)
      measured += config_.range_noise_m * noise(rng_);
    const double mm = std::round(measured * 1000.0);
    if (mm < UrgCodes::MIN_RANGE_MM)
      out[s] = UrgCodes::OTHERS;
    else if (mm > UrgCodes::MAX_RANGE_MM)
      out[s] = UrgCodes::NO_RETURN;
    else
      out[s] = static_cast<std::uint32_t>(mm);
  }
  // A lone valid value between two errors is not trusted by the sensor (code 7).
  const UrgRawScan first = out;
  auto error = [&](int s) { return first[s] < UrgCodes::MIN_RANGE_MM; };
  for (int s = UrgGeometry::FIRST_STEP + 1; s < UrgGeometry::LAST_STEP; ++s)
    if (!error(s) && error(s - 1) && error(s + 1))
      out[s] = UrgCodes::NEIGHBOURS;
}

std::vector<SweepScan> generateSweep(const Terrain& terrain, const common::VehicleGeometry& geometry, const Pose2& pose,
                                     const std::vector<double>& tilts_rad, const LaserModelConfig& config)
{
  LaserModel model(&terrain, geometry, config);
  std::vector<SweepScan> sweep;
  const Eigen::Isometry3d T_world_base = baseTransform(pose, terrain.groundContact(pose));
  for (double tilt : tilts_rad)
  {
    SweepScan scan;
    scan.tilt_rad = tilt;
    scan.T_world_base = T_world_base;
    scan.T_world_laser = model.laserInWorld(pose, tilt);
    model.scan(
        pose, [tilt](double) { return tilt; }, 0.0, scan.raw);
    sweep.push_back(std::move(scan));
  }
  return sweep;
}
}  // namespace rover_turn_assist::sim
