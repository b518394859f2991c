# range_calibration_tool: true = range_gain * measured + range_offset, 38 distances, 380 samples, residual RMS 0.00149482951 m
urg_tilt_scan:
  range_gain: 0.985074581
  range_offset: 0.0124805209          # [m]
