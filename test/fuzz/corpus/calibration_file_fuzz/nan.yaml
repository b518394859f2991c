tilt_joint:
  roll_rad: .nan
