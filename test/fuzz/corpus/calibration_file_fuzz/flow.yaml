tilt_joint: {roll_rad: 0.0349, yaw_rad: -0.0262, z_offset_m: 0.004}
