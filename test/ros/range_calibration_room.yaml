# Range calibration check for range_calibration.test: a closed room around the rover, walls 1 m
# high with inner faces at x = 3.0 and -1.0 m and y = 1.2 and -1.6 m. The laser (at x = 0.45 m,
# tilt 0) sees them at 1.2 .. 3.0 m, inside the 0.2 .. 3.8 m of the calibration samples.
name: range_calibration_room
description: Closed room for the range calibration rostest (inner faces x = 3.0 / -1.0, y = 1.2 / -1.6).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
walls:
  - {name: front, from: [3.025, -1.7], to: [3.025, 1.3], thickness_m: 0.05, height_m: 1.0}
  - {name: back, from: [-1.025, -1.7], to: [-1.025, 1.3], thickness_m: 0.05, height_m: 1.0}
  - {name: left, from: [-1.1, 1.225], to: [3.1, 1.225], thickness_m: 0.05, height_m: 1.0}
  - {name: right, from: [-1.1, -1.625], to: [3.1, -1.625], thickness_m: 0.05, height_m: 1.0}
