customiser: {maneuver_speed_mps: 0.3, cusp_penalty_m: 0, clearance_margin_m: 0.05}
