#pragma once
/// @file Writing an elevation map to a directory (the CLI and the save_map service): grid.json,
/// one float32 TIFF per layer, traversability.pgm + .yaml (map_server), preview.png.
#include <string>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/elevation/elevation_map.h"

namespace rover_turn_assist::elevation
{
/// Write every layer of map and the traversability grid into directory (created if missing).
/// Images have row 0 at the highest y and column 0 at the lowest x, as map_server's.
/// traversability.pgm: 0 = lethal, 254 = below lethal, 205 = unknown (trinary, negate 0).
/// @throw IoError naming the path if a directory or file cannot be written.
/// @throw DataError if the grid's geometry differs from the map's.
void writeMapDirectory(const std::string& directory, const ElevationMap& map,
                       const common::OccupancyGrid& traversability);

/// A colour-mapped hillshade of a height layer (BGR, 8 bit, row 0 = highest y); unknown cells
/// are dark grey. Display only: heights are never read back from it.
/// @throw DataError if the layer is missing.
void renderPreview(const ElevationMap& map, const std::string& layer_name, const std::string& png_path);

/// Read a float32 TIFF written by writeMapDirectory back into a row-major layer (row 0 =
/// lowest y). @throw IoError if unreadable, DataError if not float32 single-channel.
std::vector<float> readLayerTiff(const std::string& path, int& width, int& height);
}  // namespace rover_turn_assist::elevation
