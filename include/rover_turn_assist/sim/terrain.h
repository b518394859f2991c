#pragma once
/// @file What the emulators ask of the simulated world (implemented by sim::World).
#include <Eigen/Core>

namespace rover_turn_assist::sim
{
/// Planar rover pose in the world frame: base_link (rear-axle midpoint) position and heading.
struct Pose2
{
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// Attitude of the rover resting on the terrain at a planar pose.
struct GroundContact
{
  double z_m = 0.0;        ///< height of base_link above the world origin
  double pitch_rad = 0.0;  ///< REP-103: positive = nose down
  double roll_rad = 0.0;   ///< REP-103: positive = left side up
};

/// Read-only view of the world used by the C167 emulator (collisions, inclinometer) and by the
/// laser ray caster. Implementations must be safe to call from one thread at a time.
class Terrain
{
public:
  virtual ~Terrain() = default;
  /// @return true if the rover's chassis footprint at pose intersects an obstacle it cannot
  /// drive over or under (walls, boxes, rocks above the clearance, a table lower than the rover).
  virtual bool footprintCollides(const Pose2& pose) const = 0;
  /// Height and attitude of the rover standing at pose (from the ground under its four wheels).
  virtual GroundContact groundContact(const Pose2& pose) const = 0;
  /// Cast one ray. @param origin_w, dir_w start and unit direction in the world frame [m].
  /// @param[out] incidence_rad angle between the ray and the surface normal at the hit.
  /// @return distance to the first hit [m], or a negative value if nothing is hit within max_range_m.
  virtual double castRay(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w, double max_range_m,
                         double& incidence_rad) const = 0;
};
}  // namespace rover_turn_assist::sim
