tilt_joint:
  yaw_rad: [1, 2]
