#pragma once
/// @file plan_tool's outputs: the result as JSON (schema in docs/maneuvers.md) and as a PNG picture.
#include <string>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"

namespace rover_turn_assist::maneuvers
{
/// Spacing of the "poses" samples in the JSON [m] (the contract says <= 2 cm).
constexpr double REPORT_POSE_STEP_M = 0.02;

/// The JSON document: success, error (code name), message, method, holonomic_waypoints, segments,
/// poses (every <= REPORT_POSE_STEP_M, [x, y, yaw, dir]), metrics. Lengths in m, angles in rad.
/// @param[in] error_code  code name written as "error" (e.g. toString(result.error), or
///                        "BAD_INPUT" / "UNKNOWN_METHOD" when planning never ran)
/// @param[in] method_name written as "method" (the requested one when planning never ran)
std::string reportJson(const ManeuverResult& result, const std::string& error_code, const std::string& method_name);

/// Picture of the map (free white, obstacles black, unknown grey; +y up), the holonomic path
/// (blue), footprints along the maneuver (green forward, red reverse) and cusps (magenta).
/// @throw IoError if the file cannot be written.
void writeReportPng(const std::string& path, const common::OccupancyGrid& grid, const VehicleModel& vehicle,
                    const ManeuverResult& result);
}  // namespace rover_turn_assist::maneuvers
