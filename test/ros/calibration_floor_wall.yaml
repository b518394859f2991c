# Mount calibration scene for the rostests: the flat floor of flat_floor plus one straight wall
# 2.55 m ahead of the laser, perpendicular to the rover. The floor gives the roll, the wall's foot
# line the yaw (on a featureless floor the yaw is unobservable, see docs/cloud.md).
name: calibration_floor_wall
description: Flat floor at z = 0 with a 0.5 m wall across the rover's heading (inner face x = 3.0 m).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
walls:
  - {name: wall_ahead, from: [3.025, -4.0], to: [3.025, 4.0], thickness_m: 0.05, height_m: 0.5}
