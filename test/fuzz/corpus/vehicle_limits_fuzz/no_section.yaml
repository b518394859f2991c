planner:
  lethal_threshold: 50
