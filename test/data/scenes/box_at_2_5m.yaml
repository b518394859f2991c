# Coverage test (test/unit/elevation/coverage_test.cpp): one 10 cm cube on a flat floor, its centre
# 2.5 m ahead of the laser (the laser is 0.45 m ahead of base_link) and 0.3 m to the left.
name: box_at_2_5m
description: Flat floor with a 10 cm cube 2.5 m from the laser.
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
boxes:
  - {name: cube, center: [2.95, 0.3], size: [0.10, 0.10, 0.10]}
