customiser:
  maneuver_speed_mps: 0.15
  cusp_penalty_m: 1.0         # method auto: one direction change costs as much as this much path [m]
  clearance_margin_m: 0.0     # footprint grown by this on every side for collision checks [m]
