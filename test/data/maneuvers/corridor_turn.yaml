# rover_sim's corridor_turn scene (config/scenes/corridor_turn.yaml) as a map_server map:
# inner wall faces at y = +-0.65 m, closed end at x = 3.0 m, the open end at x = -2.0 m is the map
# border. The rover starts at (1.0, 0.0, 0.0) facing the closed end; reversing the heading needs
# a multi-point turn.
image: corridor_turn.pgm
resolution: 0.05
origin: [-2.0, -0.75, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
