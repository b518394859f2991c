elevation_mapper:
  resolution_m: 0.05            # thesis 3.2: 1 cm cells
  length_x_m: 2.0               # node: map extent around the rover
  length_y_m: 1.5
  fuse_sweeps: true             # false: each sweep replaces the map (thesis); true: inverse-variance fusion
  mahalanobis_threshold: 2.5    # fusion gate (elevation_mapping)
  point_noise_m: 0.028          # URG-04LX range noise (libpointmatcher model)
  min_variance_m2: 9.0e-6
  max_variance_m2: 9.0e-4
  multi_height_noise_m2: 9.0e-6
  vertical_spread_m: 0.10       # Pfaff/MLS thickness tau
  vertical_std_m: 0.03          # point-height std above which a spread cell is a vertical structure
  interval_join_m: 0.10         # join height intervals closer than this
  overhang_margin_m: 0.03       # a gap taller than the URDF height + this is an overhang
  overhang_search_m: 0.10       # a floating cell this close to a proven overhang is one too
  ceiling_window_m: 0.15        # a low ceiling covers the floor between its samples up to 2x this apart
  max_step_m: 0.05              # climbable step (wheel radius 0.075 m)
  step_window_m: 0.15
  max_slope_rad: 0.35
  max_roughness_m: 0.03
  slope_window_m: 0.05
  unknown_value: -1             # traversability of cells without data (-1 unknown, or 0..100)
