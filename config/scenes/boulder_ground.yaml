# Open flat ground with one boulder (issue 16): the test goal lies 2.5 m away, (2.3, 1.0, 0 deg)
# from the start, and the boulder (radius 0.15 m, 0.25 m high, well above the 0.10 m chassis
# clearance) stands on the straight line to it, so the maneuver must pass beside it.
name: boulder_ground
description: Flat ground, a 0.25 m boulder on the straight line to a goal 2.5 m away.
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
cylinders:
  - {name: boulder, center: [1.4, 0.61], radius_m: 0.15, height_m: 0.25}
