# A drivable maneuver proposed by ackermann_path_customiser_node.
std_msgs/Header header            # frame_id = the frame of every pose below (usually map or odom)
uint32 id                         # unique per customiser run; confirmations refer to it
string method                     # turn, shift, six_atomic, seven_atomic, smooth, lattice, reeds_shepp
geometry_msgs/Pose2D start        # start pose of base_link
geometry_msgs/Pose2D goal         # goal pose of base_link
ManeuverSegment[] segments
ManeuverMetrics metrics
