# The thesis' "completely defined scene" (test case 4): boxes of known size on a flat floor, so a
# map or a plan can be compared with the exact geometry. All boxes stand on the floor (z_base 0).
#   name        centre (x, y) [m]   size x * y * z [m]     yaw    notes
#   block_a     (2.0,  0.8)         0.40 * 0.40 * 0.30      0     above the clearance: obstacle
#   block_b     (2.5, -0.9)         0.60 * 0.30 * 0.20     30 deg obstacle
#   pillar_c    (3.5,  0.0)         0.30 * 0.30 * 0.50      0     taller than the rover
#   sill_d      (1.4,  0.0)         0.20 * 1.00 * 0.08      0     below the 0.10 m clearance: drivable
name: box_field
description: Completely defined scene - four boxes of known size on a flat floor (see the file header).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
boxes:
  - {name: block_a,  center: [2.0, 0.8],  size: [0.40, 0.40, 0.30]}
  - {name: block_b,  center: [2.5, -0.9], size: [0.60, 0.30, 0.20], yaw_deg: 30}
  - {name: pillar_c, center: [3.5, 0.0],  size: [0.30, 0.30, 0.50]}
  - {name: sill_d,   center: [1.4, 0.0],  size: [0.20, 1.00, 0.08]}
