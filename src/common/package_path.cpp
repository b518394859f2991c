#include "rover_turn_assist/common/package_path.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::common
{
namespace
{
// A package.xml whose <name> is the package's (a folder of the same name may hold another).
bool holdsPackage(const std::string& dir, const std::string& name)
{
  std::ifstream in(dir + "/package.xml");
  if (!in)
    return false;
  std::stringstream text;
  text << in.rdbuf();
  return text.str().find("<name>" + name + "</name>") != std::string::npos;
}
}  // namespace

std::string findPackageDirectory(const std::string& name)
{
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (env == nullptr || *env == '\0')
    throw ConfigError("ROS_PACKAGE_PATH is not set: source the workspace's setup.bash to find " + name);
  std::stringstream entries(env);
  for (std::string entry; std::getline(entries, entry, ':');)
  {
    while (entry.size() > 1 && entry.back() == '/')
      entry.pop_back();
    if (entry.empty())
      continue;
    if (holdsPackage(entry, name))
      return entry;
    if (holdsPackage(entry + "/" + name, name))
      return entry + "/" + name;
  }
  throw ConfigError(name + " is not on ROS_PACKAGE_PATH (" + std::string(env) + ")");
}

std::string packageFile(const std::string& relative) { return findPackageDirectory() + "/" + relative; }

std::string rosHomeDirectory()
{
  if (const char* ros_home = std::getenv("ROS_HOME"); ros_home != nullptr && *ros_home != '\0')
    return ros_home;
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::string(home) + "/.ros";
  throw ConfigError("neither ROS_HOME nor HOME is set");
}
}  // namespace rover_turn_assist::common
