# Published once per completed tilt sweep by urg_tilt_scan_node.
std_msgs/Header header     # stamp = end of the sweep, frame_id = laser frame
uint32 sweep_id            # increments by one per sweep since the node started
time start_stamp           # header.stamp of the first scan of the sweep
time end_stamp             # header.stamp of the last scan plus its scan time
float64 tilt_min_rad       # lowest tilt angle commanded in the sweep
float64 tilt_max_rad       # highest tilt angle commanded in the sweep
uint32 scan_count          # scans published in the sweep
