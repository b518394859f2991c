# A dead-end corridor: 1.30 m between the walls' inner faces, 5 m long, closed at x = 3.0 m.
# The rover starts inside facing the closed end. With the URDF's minimum turning radius
# (0.40 m / tan 0.45 = 0.83 m) and 0.44 m width, a U-turn needs about 2.1 m, so reversing the
# heading takes a multi-point turn. Walls are 0.05 m thick and 0.5 m high.
name: corridor_turn
description: Dead-end corridor 1.3 m wide, rover facing the closed end (multi-point turn needed).
ground: {type: flat, z_m: 0.0}
rover:
  start_pose: [1.0, 0.0, 0.0]
walls:
  - {name: left_wall,  from: [-2.0, 0.675], to: [3.05, 0.675],  thickness_m: 0.05, height_m: 0.5}
  - {name: right_wall, from: [-2.0, -0.675], to: [3.05, -0.675], thickness_m: 0.05, height_m: 0.5}
  - {name: end_wall,   from: [3.025, -0.70], to: [3.025, 0.70],  thickness_m: 0.05, height_m: 0.5}
