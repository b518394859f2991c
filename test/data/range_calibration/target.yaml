# Range calibration target for make_samples (thesis 3.3.2): a flat white wall across the rover's
# heading, inner face at x = 5.0 m; --start-pose moves the rover to each target distance.
name: range_target
description: Flat floor at z = 0 with a 1 m wall across the heading (inner face x = 5.0 m).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [1.0, 0.0, 0.0]
walls:
  - {name: target, from: [5.025, -1.5], to: [5.025, 1.5], thickness_m: 0.05, height_m: 1.0}
