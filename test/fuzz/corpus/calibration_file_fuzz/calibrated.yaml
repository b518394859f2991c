laser_mount_joint: {roll_rad: 0.01, pitch_rad: -0.002, yaw_rad: 0.02}
tilt_joint: {z_offset_m: 0.003}
