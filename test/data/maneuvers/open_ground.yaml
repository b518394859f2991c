# "Open ground" for the customiser's benchmark and tests: 20 x 20 m at 0.1 m, 2 % of it in
# scattered 0.3 m blocks (seeded), with 16 start / goal pose pairs at least 5 m apart and random
# headings in open_ground_pairs.csv (both footprints free).
image: open_ground.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
