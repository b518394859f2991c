#pragma once
/// @file Reading the x, y, z fields of PCL PCD files (v0.7 and v0.6 headers, DATA ascii or
/// binary). Written for untrusted input: every size is checked before it is used.
#include <string>
#include <vector>

#include "rover_turn_assist/elevation/elevation_grid.h"

namespace rover_turn_assist::elevation
{
/// Parse a PCD document held in memory. Non-finite points are kept (the grid counts them).
/// @param name used in error messages (the file path).
/// @throw DataError naming the item: a missing or malformed header line, no x/y/z field, an
/// unsupported DATA kind (binary_compressed), truncated data, a bad number.
std::vector<Point3f> parsePcd(const std::string& bytes, const std::string& name);

/// Read and parse a PCD file. @throw DataError if the file cannot be read or is malformed.
std::vector<Point3f> loadPcd(const std::string& path);
}  // namespace rover_turn_assist::elevation
