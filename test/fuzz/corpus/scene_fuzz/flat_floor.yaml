# Mount calibration scene: a large flat floor and nothing else. Every laser return within the
# URG-04LX's 5.6 m range comes from the floor plane z = 0, so the tilt/roll/yaw of the mount can be
# fitted to it (the rover's chassis box is not in the scene: the laser does not see it).
name: flat_floor
description: Flat floor at z = 0, no obstacles at all (mount calibration).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]   # x_m, y_m, yaw_deg
