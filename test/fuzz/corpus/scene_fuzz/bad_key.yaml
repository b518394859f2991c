rover: {start_pose: [0, 0, 0]}
boxes:
  - {center: [1, 0], size: [1, 1], colour: red}
