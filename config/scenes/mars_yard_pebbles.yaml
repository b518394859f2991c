# Mars yard with pebbles (issue 23): mars_yard plus six pebbles 3 .. 4.5 cm high (below the 5 cm
# step and the 0.10 m chassis clearance) 1 .. 2.7 m from the start, each casting a laser shadow
# 5 .. 20 cm long; they stand at least 0.55 m apart and off the lane straight ahead, so that the
# planner (whose disc keeps 0.27 m from a pebble's lethal edge) finds ways between them.
# Everything else as in mars_yard:
# a 10 m x 10 m heightmap (mars_yard_height.pgm, 0.05 m pixels, 16 bit; how it was
# made: docs/sim.md) with
# - a slope rising 0.30 m between x = 4 m and x = 6 m (8.5 deg) to a plateau,
# - a crater at (2.5, 2.5): bowl 0.15 m deep, radius 0.8 m, rim 0.05 m high,
# - a 1 cm undulation everywhere except within 1.5 m of the start,
# a drivable wedge ramp (0.2 m high, rising towards +y) at (0, 3.2),
# and rocks of various heights standing on the flat part (ground height 0 there):
# pebbles below the 0.10 m chassis clearance (drivable), rocks above it (obstacles).
name: mars_yard_pebbles
description: mars_yard with a field of pebbles 3 to 4.5 cm high 0.5 to 2 m around the start.
ground:
  type: heightmap
  image: mars_yard_height.pgm
  resolution_m: 0.05
  height_scale_m: 0.6        # grey 65535 is 0.6 m above grey 0
  origin: [-2.0, -5.0, -0.2] # x_m, y_m of the lower-left corner; height of grey 0
rover:
  start_pose: [0.0, 0.0, 0.0]
cylinders:
  - {name: pebble_1, center: [1.6, -0.6], radius_m: 0.06, height_m: 0.05, z_base_m: -0.02}
  - {name: pebble_2, center: [2.2, 0.4],  radius_m: 0.08, height_m: 0.07, z_base_m: -0.02}
  - {name: pebble_3, center: [1.15, 0.55],  radius_m: 0.04, height_m: 0.06,  z_base_m: -0.02}
  - {name: pebble_4, center: [0.95, -0.55], radius_m: 0.05, height_m: 0.055, z_base_m: -0.02}
  - {name: pebble_5, center: [1.35, -1.0],  radius_m: 0.03, height_m: 0.05,  z_base_m: -0.02}
  - {name: pebble_6, center: [2.0, 0.95],   radius_m: 0.05, height_m: 0.065, z_base_m: -0.02}
  - {name: pebble_7, center: [1.5, 1.05],   radius_m: 0.04, height_m: 0.06,  z_base_m: -0.02}
  - {name: pebble_8, center: [2.7, -0.4],   radius_m: 0.06, height_m: 0.06,  z_base_m: -0.02}
  - {name: rock_1,   center: [2.0, -1.5], radius_m: 0.15, height_m: 0.18, z_base_m: -0.02}
  - {name: rock_2,   center: [3.2, 0.2],  radius_m: 0.20, height_m: 0.30, z_base_m: -0.02}
  - {name: rock_3,   center: [1.0, 2.0],  radius_m: 0.12, height_m: 0.14, z_base_m: -0.02}
  - {name: boulder,  center: [3.0, -2.8], radius_m: 0.35, height_m: 0.45, z_base_m: -0.02}
boxes:
  - {name: slab_rock, center: [0.5, -2.5], size: [0.5, 0.3, 0.15], yaw_deg: 20, z_base_m: -0.02}
  - {name: flat_stone, center: [-1.0, 1.5], size: [0.3, 0.3, 0.06], yaw_deg: 45, z_base_m: -0.02}
ramps:
  - {name: wedge, center: [0.0, 3.2], size: [1.5, 0.8, 0.2], yaw_deg: 90, z_base_m: -0.02}
