#pragma once
/// @file Range model of the tilting URG-04LX: ray casting from the laser pose into a Terrain, range
/// errors, noise, error codes and mixed pixels. The scan source of sim::UrgEmulator, and a
/// stop-and-scan sweep generator for tests that need scans without the emulators. ROS-free.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/terrain.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace rover_turn_assist::sim
{
/// URG-04LX scan geometry (PP reply of the sensor).
struct UrgGeometry
{
  static constexpr int STEPS = 769;                               ///< steps 0..768 in a raw scan
  static constexpr int FIRST_STEP = 44;                           ///< AMIN: first real measurement
  static constexpr int LAST_STEP = 725;                           ///< AMAX
  static constexpr int FRONT_STEP = 384;                          ///< AFRT: along the laser's x axis
  static constexpr int RESOLUTION = 1024;                         ///< ARES: steps per revolution
  static constexpr double STEP_TIME_S = 60.0 / (600.0 * 1024.0);  ///< beam travel time per step [s] (600 rpm)
  /// Beam angle of a step about the laser's z axis, CCW positive [rad].
  static double angle(int step);
};

/// Raw value codes used by the model (shared/reference/scip2-urg04lx.md section 10).
struct UrgCodes
{
  static constexpr std::uint32_t NO_RETURN = 0;        ///< nothing within range
  static constexpr std::uint32_t OTHERS = 6;           ///< grazing incidence or too close
  static constexpr std::uint32_t NEIGHBOURS = 7;       ///< both neighbouring steps are errors
  static constexpr std::uint32_t NOT_MEASURABLE = 19;  ///< steps outside 44..725 (inside the housing)
  static constexpr std::uint32_t MIN_RANGE_MM = 20;
  static constexpr std::uint32_t MAX_RANGE_MM = 5600;
};

/// Error model of the simulated sensor (rover_sim's --range-* and --mount-* flags).
struct LaserModelConfig
{
  double range_noise_m = 0.005;  ///< standard deviation of Gaussian range noise [m], >= 0; 0 = exact
  bool mixed_pixels = true;      ///< values between foreground and background at depth edges
  double range_gain = 1.0;       ///< reported = range_gain * true + range_offset_m (before noise), > 0
  double range_offset_m = 0.0;   ///< [m]
  double mount_roll_rad = 0.0;   ///< misalignment about the laser's x axis, after the tilt [rad] (see laserInBase)
  double mount_yaw_rad = 0.0;    ///< misalignment about the laser's z axis, after the tilt [rad]
  /// More grazing than this: code 6, in (0, pi/2]. 85 deg: matte ground returns out to 4 m from a
  /// laser 0.35 m up (Kneip et al., ICRA 2009: faulty returns at high incidence are mainly a matter
  /// of shiny surfaces); 80 deg (rover_sim before issue 16) hides all ground beyond 2 m.
  double max_incidence_rad = 85.0 * M_PI / 180.0;
  double mixed_pixel_jump_m = 0.10;  ///< depth difference inside one beam that makes a mixed pixel [m], > 0
  std::uint32_t seed = 1;            ///< of the noise generator

  /// @throw ConfigError naming the first value out of the range documented above.
  void validate() const;
};

/// Produces raw URG scans from the world. Not thread-safe (owns the noise generator).
class LaserModel
{
public:
  /// @param terrain not owned, must outlive the model
  /// @param geometry the rover (laser mount and tilt axis)
  /// @throw ConfigError if a config value is out of the range documented in LaserModelConfig (validate())
  LaserModel(const Terrain* terrain, const common::VehicleGeometry& geometry, const LaserModelConfig& config);

  /// Laser pose in base_link at a tilt angle, misalignment included: the sensor is misaligned
  /// relative to the servo axis (thesis 3.3.3), so the misalignment follows the tilt:
  /// T_base_tilt_base * T_tilt_base_tilt0 * R(tilt_axis, tilt) * T_tilt_laser * Rz(mount_yaw) * Rx(mount_roll),
  /// i.e. laser_mount_joint's origin rotation composed with rpy (mount_roll, 0, mount_yaw).
  Eigen::Isometry3d laserInBase(double tilt_rad) const;
  /// T_world_laser for a planar rover pose (resting on the terrain: Terrain::groundContact) and a
  /// tilt angle [rad].
  Eigen::Isometry3d laserInWorld(const Pose2& pose, double tilt_rad) const;

  /// One scan: steps 0..768, step s measured at step0_time_s + s * STEP_TIME_S with the tilt
  /// tilt_at(that time); the rover stands at pose for the whole scan. Draws noise (not const).
  /// @param pose rover base_link in the world frame
  /// @param tilt_at tilt_joint angle [rad] as a function of time [s]
  /// @param step0_time_s time at which the beam passes step 0 [s]
  /// @param[out] out 769 values: mm (20..5600) or a code of UrgCodes
  /// @param[out] true_ranges_m optional: the exact range of each step's central ray [m], NaN if no hit
  void scan(const Pose2& pose, const std::function<double(double)>& tilt_at, double step0_time_s, UrgRawScan& out,
            std::vector<double>* true_ranges_m = nullptr);

private:
  double castStep(const Eigen::Isometry3d& T_world_laser, double angle_rad, double& incidence_rad) const;

  const Terrain* terrain_;
  common::VehicleGeometry geometry_;
  LaserModelConfig config_;
  Eigen::Isometry3d T_tilt_laser_misaligned_;
  std::mt19937 rng_;
};

/// One scan of a stop-and-scan sweep.
struct SweepScan
{
  double tilt_rad = 0.0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();   ///< rover resting at the pose
  Eigen::Isometry3d T_world_laser = Eigen::Isometry3d::Identity();  ///< true laser pose (misalignment included)
  UrgRawScan raw;                                                   ///< 769 values as LaserModel::scan
};

/// Scans at each tilt angle with the servo at rest and the rover standing at pose (a full
/// stop-and-scan sweep without the emulators). A range r at step s is the point
/// T_world_laser * (r cos a, r sin a, 0) with a = UrgGeometry::angle(s).
/// @throw ConfigError as LaserModel
std::vector<SweepScan> generateSweep(const Terrain& terrain, const common::VehicleGeometry& geometry, const Pose2& pose,
                                     const std::vector<double>& tilts_rad, const LaserModelConfig& config);
}  // namespace rover_turn_assist::sim
