# Overhangs: the rover (0.385 m high: the laser housing's top in the URDF) fits under the bar but
# not under the table.
# - bar: 0.05 m thick, its underside 0.45 m above the floor, 1.6 m long across the lane at x = 2,
#   carried by two posts outside the rover's lane (y = +-0.75).
# - table: 0.8 m x 0.8 m top, 0.04 m thick, underside at 0.25 m (inside the chassis band
#   0.10 .. 0.385 m), four legs of radius 0.02 m, centred at (2.0, -2.0).
name: overhang
description: A bar the rover passes under (underside 0.45 m) and a low table it does not (0.25 m).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
boxes:
  - {name: bar, center: [2.0, 0.0], size: [0.05, 1.6, 0.05], z_base_m: 0.45}
  - {name: table_top, center: [2.0, -2.0], size: [0.8, 0.8, 0.04], z_base_m: 0.25}
cylinders:
  - {name: bar_post_left,  center: [2.0, 0.75],  radius_m: 0.03, height_m: 0.50}
  - {name: bar_post_right, center: [2.0, -0.75], radius_m: 0.03, height_m: 0.50}
  - {name: table_leg_1, center: [1.63, -1.63], radius_m: 0.02, height_m: 0.25}
  - {name: table_leg_2, center: [2.37, -1.63], radius_m: 0.02, height_m: 0.25}
  - {name: table_leg_3, center: [1.63, -2.37], radius_m: 0.02, height_m: 0.25}
  - {name: table_leg_4, center: [2.37, -2.37], radius_m: 0.02, height_m: 0.25}
