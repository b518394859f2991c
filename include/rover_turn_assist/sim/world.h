#pragma once
/// @file The simulated world: a Scene turned into geometry queries (sim::Terrain) for the C167
/// emulator (collisions, inclinometer) and the laser ray caster. ROS-free.
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/scene.h"
#include "rover_turn_assist/sim/terrain.h"

namespace rover_turn_assist::sim
{
/// A scene plus the rover's shape. Changed only by addCylinder(); concurrent const calls are safe.
class World : public Terrain
{
public:
  /// @param scene the scene (a heightmap image is read now)
  /// @param geometry the rover (footprint, clearance, height, wheel positions)
  /// @throw ConfigError if the heightmap image cannot be read or is not greyscale
  World(const Scene& scene, const common::VehicleGeometry& geometry);
  ~World() override;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Load a scene by name or path (see resolveScenePath) and build the world.
  /// @throw ConfigError for a missing or malformed scene file or image
  static std::unique_ptr<World> load(const std::string& name_or_path, const common::VehicleGeometry& geometry);

  const Scene& scene() const;
  /// Place one more cylinder (a rock put down while the simulation runs). Not thread-safe with
  /// the queries. @throw ConfigError for a non-positive or non-finite size or centre.
  void addCylinder(const CylinderSpec& cylinder);
  const common::VehicleGeometry& geometry() const;

  /// True if the chassis footprint at pose overlaps a box or cylinder whose z extent overlaps the
  /// chassis band [ground_clearance, height] above the ground contact height at pose.
  bool footprintCollides(const Pose2& pose) const override;
  /// Height of the support surface under each wheel (ground or ramp): base_link height = mean of the
  /// rear wheels, pitch from the front/rear difference over the wheelbase, roll from left/right over
  /// the track (REP-103 signs).
  GroundContact groundContact(const Pose2& pose) const override;
  /// First hit of a ray with the ground, a ramp, a box or a cylinder.
  /// @param origin_w start [m, world], @param dir_w direction (normalised here), @param max_range_m
  /// @param[out] incidence_rad angle between -dir and the surface normal at the hit [0, pi/2]
  /// @return distance [m] or -1 if nothing is hit within max_range_m
  double castRay(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w, double max_range_m,
                 double& incidence_rad) const override;

  /// Ground height (flat plane or heightmap, bilinear; outside the image: the nearest edge pixel) [m].
  double groundHeight(double x_m, double y_m) const;
  /// Height the wheels stand on at (x, y): the ground or a ramp top, whichever is higher [m].
  double supportHeight(double x_m, double y_m) const;
  /// Pose of base_link in the world for a planar pose resting on the terrain (z, pitch, roll from
  /// groundContact): T = Translation(x, y, z) * Rz(yaw) * Ry(pitch) * Rx(roll).
  Eigen::Isometry3d baseTransform(const Pose2& pose) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// T_world_base for a planar pose and its ground contact (see World::baseTransform).
Eigen::Isometry3d baseTransform(const Pose2& pose, const GroundContact& contact);
}  // namespace rover_turn_assist::sim
