#pragma once
/// @file Where the package's shared files (config, urdf, scenes) are, without a compiled-in path.
#include <string>

namespace rover_turn_assist::common
{
/// The folder of the package `name` on ROS_PACKAGE_PATH, as `rospack find` sees a catkin
/// workspace: an entry that is the package (holds its package.xml) or holds it as a direct
/// subfolder (devel space: <ws>/src/<name>; install space: <prefix>/share/<name>). The first
/// entry wins. @throw ConfigError if ROS_PACKAGE_PATH is unset or no entry holds the package.
std::string findPackageDirectory(const std::string& name = "rover_turn_assist");

/// findPackageDirectory() + "/" + relative: a shipped file such as "urdf/outdoor_merlin.urdf".
/// @throw ConfigError as findPackageDirectory().
std::string packageFile(const std::string& relative);

/// Where ROS keeps per-user state: $ROS_HOME, else $HOME/.ros. @throw ConfigError if neither is set.
std::string rosHomeDirectory();
}  // namespace rover_turn_assist::common
