elevation_mapper:
  resolution_m: 0.01            # thesis 3.2: 1 cm cells
  length_x_m: 8.0               # node: map extent around the rover
  length_y_m: 8.0
  fuse_sweeps: true             # sweeps from every pose fuse in odom and are remembered (false: each replaces the map, thesis)
  max_remembered_sigma_m: 0.10  # forget a remembered / driven-over cell once the odometry's growth since puts it this far off (1 sigma)
  mark_driven_over: true        # the footprint along the driven path is known free (docs/elevation.md)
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
  # Laser shadows (docs/elevation.md): hidden ground lies below the ray that passed over it; a
  # shadow shorter than the gap the wheels bridge (URDF wheel radius, sinking <= max_step_m:
  # 0.14 m) whose bound rises <= max_step_m is traversable by bound at bounded_cost.
  shadow_bounds: true
  shadow_min_height_m: 0.01     # a run is a shadow if the horizon passes this far above the far ground
  bounded_cost: 30              # below the planner's and customiser's lethal_threshold (100)
  # The tilting laser never sees the ground under the rover nor the strip ahead of its nose up
  # to where its lowest rays meet the ground; their unknown cells count as free (docs/elevation.md).
  assume_footprint_free: true
  assume_blind_zone_free: true
  assumed_free_margin_m: 0.06   # both areas grown by this; >= planner radius_margin_m, so the
                                # planner's disc at the footprint centre starts on known cells
