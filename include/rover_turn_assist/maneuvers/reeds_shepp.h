#pragma once
/// @file Reeds-Shepp curves from OMPL's ReedsSheppStateSpace, as Path segments.
#include "rover_turn_assist/maneuvers/path.h"
#include "rover_turn_assist/maneuvers/vehicle_model.h"

namespace rover_turn_assist::maneuvers
{
/// Length of the shortest Reeds-Shepp path between two poses at turning radius radius_m [m].
double reedsSheppDistance(const Pose2& from, const Pose2& to, double radius_m);
/// Shortest Reeds-Shepp path as segments (end pose equals `to` to ~1e-9 m).
/// @param[in] radius_m  turning radius, >= vehicle.min_radius_m [m]
/// @throw std::invalid_argument if radius_m < vehicle.min_radius_m
Path reedsSheppPath(const VehicleModel& vehicle, const Pose2& from, const Pose2& to, double radius_m);
}  // namespace rover_turn_assist::maneuvers
