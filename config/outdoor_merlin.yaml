# Outdoor Merlin: what a URDF cannot hold (speed limits, thresholds, sensor settings).
# The rover's dimensions live only in urdf/outdoor_merlin.urdf.
# Each top-level section is loaded into the private namespace of the node named in its comment.

# urg_tilt_scan_node
urg_tilt_scan:
  range_gain: 0.9867          # thesis 3.3.2: true = gain * measured + offset
  range_offset: 0.002432      # [m]

# c167_bridge_node
c167_bridge:
  max_speed_mps: 0.4
  max_reverse_speed_mps: 0.25

# elevation_mapper_node / elevation_map_tool
elevation_mapper: {}

# cell_decomposition_planner_node
planner: {}

# ackermann_path_customiser_node / plan_tool
customiser:
  maneuver_speed_mps: 0.15
