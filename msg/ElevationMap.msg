# A local elevation map (all layers share the geometry below).
std_msgs/Header header
float64 resolution_m       # cell edge [m]
uint32 width               # cells along x
uint32 height              # cells along y
geometry_msgs/Pose origin  # lower-left corner of cell (0,0) in header.frame_id, identity rotation
ElevationLayer[] layers
