# ackermann_path_customiser_node's answer to a goal it cannot serve (the success answer is a
# maneuver_preview). Published for every goal on /move_base_simple/goal that gets no maneuver.
std_msgs/Header header             # stamp: when refused; frame_id: the planning (grid) frame
geometry_msgs/PoseStamped goal     # the goal as received (its header identifies the request)
uint8 error_code                   # rover_turn_assist/PlanManeuver's codes (GOAL_UNKNOWN, GOAL_IN_OBSTACLE, NO_PATH, ...)
string error_name                  # the same as text ("GOAL_UNKNOWN", ...)
uint8 refused_by                   # which part refused:
uint8 INPUT=0                      #   the request itself (no map, no pose, goal outside the map, unknown method)
uint8 HOLONOMIC_PLANNER=1          #   no passage wide enough for the rover's disc
uint8 GOAL_FOOTPRINT=2             #   the rover does not fit at the goal (obstacle or unseen ground)
uint8 START_FOOTPRINT=3            #   the rover's footprint where it stands touches an obstacle
uint8 CUSTOMISER=4                 #   holonomic paths exist, no maneuver method drives one
string refused_by_name             # the same as text ("input", "holonomic_planner", "goal_footprint", ...)
string reason                      # one line in plain words, for the operator
string detail                      # the planners' own messages
float64 planning_time_s            # wall time from the goal's arrival to this answer [s]
