#pragma once
/// @file sensor_msgs/LaserScan -> the cloud area's rays.
#include <sensor_msgs/LaserScan.h>

#include "rover_turn_assist/cloud/scan_projection.h"

namespace rover_turn_assist::ros_io
{
/// The scan's rays in core form (ranges copied as they are: REP-117 values keep their meaning).
cloud::ScanRays toScanRays(const sensor_msgs::LaserScan& scan);
}  // namespace rover_turn_assist::ros_io
