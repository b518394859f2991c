# Direct teleoperation command for the C167 base (Ackermann steering).
std_msgs/Header header
float64 speed_mps          # signed rear-axle speed [m/s], positive forward (REP-103)
float64 steering_rad       # virtual centre-wheel steering angle [rad], positive turns left
