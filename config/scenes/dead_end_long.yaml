# A long dead end: 1.30 m between the walls' inner faces (as corridor_turn), 7 m long, closed at
# x = 3.0 m. The rover starts 3 m before the closed end; driven 2 m in, it must turn around on
# the ground it saw and drove over on the way (issue 17). Walls are 0.05 m thick and 0.5 m high.
name: dead_end_long
description: Dead end 1.3 m wide and 7 m long, rover 3 m before its closed end.
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [0.0, 0.0, 0.0]
walls:
  - {name: left_wall,  from: [-4.0, 0.675], to: [3.05, 0.675],  thickness_m: 0.05, height_m: 0.5}
  - {name: right_wall, from: [-4.0, -0.675], to: [3.05, -0.675], thickness_m: 0.05, height_m: 0.5}
  - {name: end_wall,   from: [3.025, -0.70], to: [3.025, 0.70],  thickness_m: 0.05, height_m: 0.5}
