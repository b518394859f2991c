tilt_joint: 3
