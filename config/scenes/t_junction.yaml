# A T junction (issue 16): a corridor 1.45 m wide between the walls' inner faces along x, closed at
# x = 2.35 m, with a branch 1.45 m wide to the left (+y) between x = 0.90 m and x = 2.35 m. The
# rover starts in the corridor facing the closed end; the test goal lies 2.3 m away in the branch,
# facing into it (1.95, 1.3, 90 deg): in the part of the branch the laser sees past the corner at
# (0.90, 0.725) from the start (the branch's near side is in the corner's shadow until the rover
# turns in). Walls are 0.05 m thick and 0.5 m high.
name: t_junction
description: T junction, corridors 1.45 m wide, branch to the left 0.9 m ahead of the rover.
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
walls:
  - {name: right_wall,       from: [-2.0, -0.75], to: [2.40, -0.75], thickness_m: 0.05, height_m: 0.5}
  - {name: end_wall,         from: [2.375, -0.775], to: [2.375, 4.0], thickness_m: 0.05, height_m: 0.5}
  - {name: left_wall,        from: [-2.0, 0.75],  to: [0.90, 0.75],  thickness_m: 0.05, height_m: 0.5}
  - {name: branch_left_wall, from: [0.875, 0.725], to: [0.875, 4.0], thickness_m: 0.05, height_m: 0.5}
