# Laser mount correction, applied to tilt_joint's origin by scripts/calibrated_urdf:
# rotation Rz(yaw_rad) * Rx(roll_rad) before the URDF's origin rotation, z_offset_m added to its z.
# Shipped uncalibrated; mount_calibration_node (launch/calibrate.launch) rewrites this file.
tilt_joint:
  roll_rad: 0.0
  yaw_rad: 0.0
  z_offset_m: 0.0
