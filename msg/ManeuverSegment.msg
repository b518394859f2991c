# One primitive of an Ackermann maneuver: an arc or a straight, driven forward or in reverse.
uint8 ARC=0
uint8 STRAIGHT=1
int8 FORWARD=1
int8 REVERSE=-1

uint8 type                      # ARC or STRAIGHT
int8 direction                  # FORWARD or REVERSE
float64 steering_rad            # virtual centre-wheel steering angle [rad], positive = left
float64 curvature_1pm           # signed path curvature [1/m] = tan(steering) / wheelbase
float64 length_m                # path length of the rear-axle midpoint [m], >= 0
geometry_msgs/Pose2D start_pose # pose of base_link at the segment start, in the maneuver frame
