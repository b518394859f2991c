customiser:
  clearance_margin_m: 1.5
