# Outdoor Merlin: what a URDF cannot hold (speed limits, thresholds, sensor settings).
# The rover's dimensions live only in urdf/outdoor_merlin.urdf.
# Each top-level section is loaded into the private namespace of the node named in its comment.

# urg_tilt_scan_node
urg_tilt_scan:
  range_gain: 0.9867          # thesis 3.3.2: true = gain * measured + offset
  range_offset: 0.002432      # [m]
  frame_id: laser
  cluster: 1
  tilt:
    enabled: true
    mode: continuous          # nodding at a constant rate while the URG streams (stop_and_scan: thesis)
    step: 0.0043633           # [rad] 0.25 deg between scan lines: 200 scans in 20 s, ground known to 3 m
                              # (the sweep action's spacing_rad 0.017453 is the 5 s quick look);
                              # min/max default to the URDF tilt_joint limits
    settle_time: 0.3          # [s] after joint_states reports the (start) angle
    tolerance_rad: 0.01
  sweep_on_start: false       # the operator asks for a map with the start_sweep service
  continuous_sweeps: false

# c167_bridge_node
c167_bridge:
  # port and the steering limit come from the launch file / the URDF (docs/base_protocol.md)
  baud: 115200
  max_speed_mps: 0.4
  max_reverse_speed_mps: 0.25
  maneuver_speed_mps: 0.15     # cruise speed of maneuver segments
  cmd_timeout_s: 0.5           # cmd_drive older than this: stop
  heartbeat_period_s: 0.1      # C167 watchdog is 0.3 s
  telemetry_timeout_s: 0.5     # no telemetry this long: link lost, abort, reconnect
  tilt_tolerance_rad: 0.005

# cloud_assembler_node (docs/cloud.md)
cloud_assembler:
  fixed_frame: odom             # frame of sweep_cloud (odom or base_link)
  tf_tolerance_s: 0.1           # wait for tf up to the scan's last ray (URG: 66 ms after the first)
  sweep_wait_s: 1.0             # longest wait for a sweep's scans after its sweep message

# mount_calibration_node (docs/cloud.md; the calibration file is a launch argument)
mount_calibration:
  max_range_m: 3.0              # floor points used, horizontally from the laser
  floor_threshold_m: 0.02       # RANSAC inlier distance
  max_residual_rms_m: 0.01      # larger: the floor is not planar

# elevation_mapper_node / elevation_map_tool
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

# cell_decomposition_planner_node
planner:
  radius_margin_m: 0.05         # robot radius = URDF footprint half width (0.22 m) + this margin
  unknown_is_obstacle: true     # unknown cells (-1) and the outside of the map block the path
  lethal_threshold: 100         # traversability cost >= this is an obstacle (1..100); the mapper's
                                # cost is below 100 exactly where the rover drives (its limits above)
  transform_timeout_s: 0.2      # tf wait when start/goal are not in the map frame

# ackermann_path_customiser_node / plan_tool
customiser:
  maneuver_speed_mps: 0.15
  cusp_penalty_m: 1.0         # method auto: one direction change costs as much as this much path [m]
  clearance_margin_m: 0.0     # footprint grown by this on every side for collision checks [m]
  lethal_threshold: 100       # as the planner's
