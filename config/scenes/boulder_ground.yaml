# Open flat ground with one boulder (issue 16): the test goal lies 2.5 m away, (2.3, 1.0, 0 deg)
# from the start, and the boulder (radius 0.15 m, 0.15 m high: above the 0.10 m chassis
# clearance, an obstacle) stands half-way on the straight line to it, so the maneuver must pass
# beside it. Its shadow, as seen from the laser 0.35 m up, ends about 1.5 m from the laser, short
# of the goal (a taller boulder would hide the goal until the rover moves).
name: boulder_ground
description: Flat ground, a 0.15 m boulder half-way on the straight line to a goal 2.5 m away.
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
cylinders:
  - {name: boulder, center: [1.15, 0.5], radius_m: 0.15, height_m: 0.15}
