#pragma once
/// @file Scene description of the simulated world (config/scenes/<name>.yaml, format in docs/sim.md).
/// Plain data plus the YAML loader; the geometry queries live in sim::World.
#include <string>
#include <vector>

#include "rover_turn_assist/sim/terrain.h"

namespace rover_turn_assist::sim
{
/// The ground under the primitives: a horizontal plane or a heightmap image.
struct GroundSpec
{
  enum class Type
  {
    Flat,
    Heightmap
  };
  Type type = Type::Flat;
  double z_m = 0.0;  ///< Flat: height of the plane. Heightmap: height of grey level 0 [m, world z]
  /// Heightmap only: absolute path of the image (8- or 16-bit greyscale), row 0 = highest y.
  std::string image_path;
  double resolution_m = 0.05;   ///< Heightmap only: pixel size [m], 0.001 .. 100
  double height_scale_m = 1.0;  ///< Heightmap only: height of the brightest grey level above z_m [m]
  double origin_x_m = 0.0;      ///< Heightmap only: world x of the image's lower-left corner [m]
  double origin_y_m = 0.0;      ///< Heightmap only: world y of the image's lower-left corner [m]
};

/// A box standing upright, rotated by yaw about world z. Covers
/// z in [z_base_m, z_base_m + size_z_m]; a z_base_m above the ground makes it float (a bar, a table top).
struct BoxSpec
{
  std::string name;
  double center_x_m = 0.0;
  double center_y_m = 0.0;
  double size_x_m = 0.0;  ///< along the box's own x axis (before yaw)
  double size_y_m = 0.0;
  double size_z_m = 0.0;
  double yaw_rad = 0.0;
  double z_base_m = 0.0;  ///< world z of the bottom face
};

/// A vertical cylinder covering z in [z_base_m, z_base_m + height_m].
struct CylinderSpec
{
  std::string name;
  double center_x_m = 0.0;
  double center_y_m = 0.0;
  double radius_m = 0.0;
  double height_m = 0.0;
  double z_base_m = 0.0;
};

/// A wedge the rover can drive on: footprint length x width centred at (center_x, center_y), rotated
/// by yaw; its top rises linearly from z_base_m at local x = -length/2 to z_base_m + height_m at
/// local x = +length/2. Ramps are support surfaces (they raise the wheels), never obstacles.
struct RampSpec
{
  std::string name;
  double center_x_m = 0.0;
  double center_y_m = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
  double yaw_rad = 0.0;
  double z_base_m = 0.0;
};

/// A complete scene. Walls of the YAML file are stored as boxes (a wall is a thin box from one
/// end point to the other).
struct Scene
{
  std::string name;         ///< from the file (defaults to the file's stem)
  std::string description;  ///< free text of the file
  std::string source;       ///< path the scene was read from (for messages)
  GroundSpec ground;
  std::vector<BoxSpec> boxes;
  std::vector<CylinderSpec> cylinders;
  std::vector<RampSpec> ramps;
  Pose2 start_pose;  ///< initial rover pose (base_link) in the world frame
};

/// Directory of the shipped scenes: <source dir>/config/scenes.
std::string defaultSceneDirectory();

/// Resolve a scene argument: a value containing '/' or ending in ".yaml" is a path, anything else
/// is the name of a file <defaultSceneDirectory()>/<name>.yaml. @return the path (not checked).
std::string resolveScenePath(const std::string& name_or_path);

/// Parse scene YAML text. Every key is checked: an unknown or missing key, a wrong type or a
/// non-positive size is rejected.
/// @param yaml_text the document
/// @param source name used in messages (the file path)
/// @param base_dir directory against which a relative heightmap image path is resolved
/// @throw ConfigError one line naming source and the offending key (e.g. "boxes[2].size")
Scene parseScene(const std::string& yaml_text, const std::string& source, const std::string& base_dir);

/// Read and parse a scene file by name or path (see resolveScenePath).
/// @throw ConfigError if the file cannot be read or is malformed (one line, naming file and key)
Scene loadScene(const std::string& name_or_path);
}  // namespace rover_turn_assist::sim
