#pragma once
/// @file Map loaders: ROS map_server maps (YAML + PGM/PNG) and Moving AI grid benchmarks (.map, .scen).
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "rover_turn_assist/common/occupancy_grid.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"

namespace rover_turn_assist::planning
{
/// The keys of a map_server YAML file (wiki.ros.org/map_server), with map_server's defaults.
struct MapServerInfo
{
  std::string image;          ///< image path as written in the YAML (relative: to the YAML's folder)
  double resolution_m = 0.0;  ///< [m/cell], > 0
  double origin_x_m = 0.0;    ///< lower-left corner of the lower-left pixel, map frame
  double origin_y_m = 0.0;
  double origin_yaw_rad = 0.0;  ///< must be 0: common::OccupancyGrid is axis-aligned
  bool negate = false;
  double occupied_thresh = 0.65;  ///< [0, 1]
  double free_thresh = 0.196;     ///< [0, 1], < occupied_thresh
  std::string mode = "trinary";   ///< trinary, scale or raw
};

/// Parse a map_server YAML document. @p name names the document in error messages.
/// @throw DataError naming the missing or bad key.
MapServerInfo parseMapServerYaml(const std::string& yaml_text, const std::string& name);

/// Decode an encoded image (PGM, PNG, anything OpenCV reads; 8 bit, 1-4 channels) into a grid with
/// map_server's rules: p = (255 - mean colour) / 255 (value / 255 if negate); trinary: p > occupied
/// -> 100, p < free -> 0, else -1; scale: between the thresholds 1..99 linearly, transparent -> -1;
/// raw: the mean colour value itself (> 100 -> -1). Image row 0 is the highest y.
/// @throw DataError naming @p name if the bytes are not a decodable 8-bit image.
common::OccupancyGrid decodeMapServerImage(const MapServerInfo& info, const std::vector<std::uint8_t>& encoded,
                                           const std::string& name);

/// Load a map_server map (the frame is "map").
/// @throw DataError naming the YAML key or the file that cannot be read or decoded.
common::OccupancyGrid loadMapServerMap(const std::string& yaml_path);

/// Parse a Moving AI .map document: '.', 'G', 'S' are free (0), every other terrain is lethal (100).
/// Text row 0 is the top row (highest y); the origin is (0, 0), frame "map".
/// @throw DataError naming @p name and the bad header line or row.
common::OccupancyGrid parseMovingAiMap(std::istream& in, double resolution_m, const std::string& name);
/// @throw DataError if the file cannot be read or is malformed.
common::OccupancyGrid loadMovingAiMap(const std::string& path, double resolution_m);

/// One line of a Moving AI .scen file. Coordinates are (column, row) from the top-left.
struct MovingAiScenario
{
  int bucket = 0;
  std::string map;
  int map_width = 0;
  int map_height = 0;
  int start_col = 0;
  int start_row = 0;
  int goal_col = 0;
  int goal_row = 0;
  double optimal_length = 0.0;  ///< 8-connected optimum in cells (sqrt 2 diagonals, no corner cutting)
};

/// @throw DataError naming @p name and the line number of a malformed line.
std::vector<MovingAiScenario> parseMovingAiScenarios(std::istream& in, const std::string& name);
/// @throw DataError if the file cannot be read or is malformed.
std::vector<MovingAiScenario> loadMovingAiScenarios(const std::string& path);

/// Centre of the Moving AI cell (column, row-from-top) in the frame of a grid from parseMovingAiMap().
Point2 movingAiCellCentre(const common::OccupancyGrid& grid, int col, int row);
}  // namespace rover_turn_assist::planning
