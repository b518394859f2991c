rover: {start_pose: [0, 0, 10]}
ground: {type: flat, z_m: 0.01}
boxes:
  - {name: b, center: [1.5, 0], size: [0.2, 0.3, 0.4], yaw_deg: 15, z_base_m: 0.05}
cylinders:
  - {center: [1.0, 1.0], radius_m: 0.1, height_m: 0.2}
ramps:
  - {center: [2.0, -1.0], size: [1.0, 0.5, 0.2], yaw_deg: -30}
walls:
  - {from: [-1, -1], to: [3, -1], thickness_m: 0.05, height_m: 0.5}
