# Laser mount correction (docs/cloud.md), applied by scripts/calibrated_urdf: the rotation
# Rz(yaw_rad) * Ry(pitch_rad) * Rx(roll_rad) after laser_mount_joint's origin rotation, and
# z_offset_m added to tilt_joint's origin z.
# Shipped uncalibrated; mount_calibration_node (launch/calibrate.launch) rewrites this file.
laser_mount_joint:
  roll_rad: 0.0
  pitch_rad: 0.0
  yaw_rad: 0.0
tilt_joint:
  z_offset_m: 0.0
