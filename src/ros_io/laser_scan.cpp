#include "rover_turn_assist/ros_io/laser_scan.h"

namespace rover_turn_assist::ros_io
{
cloud::ScanRays toScanRays(const sensor_msgs::LaserScan& scan)
{
  cloud::ScanRays r;
  r.angle_min_rad = scan.angle_min;
  r.angle_increment_rad = scan.angle_increment;
  r.time_increment_s = scan.time_increment;
  r.range_min_m = scan.range_min;
  r.range_max_m = scan.range_max;
  r.ranges_m = scan.ranges;
  return r;
}
}  // namespace rover_turn_assist::ros_io
