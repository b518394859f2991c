#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"

namespace fs = std::filesystem;
using rover_turn_assist::ConfigError;
using rover_turn_assist::common::findPackageDirectory;
using rover_turn_assist::common::packageFile;
using rover_turn_assist::common::rosHomeDirectory;

namespace
{
// A ROS_PACKAGE_PATH of temporary folders, restored afterwards.
class PackagePath : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const char* old = std::getenv("ROS_PACKAGE_PATH");
    had_old_ = old != nullptr;
    old_ = had_old_ ? old : "";
    root_ = fs::temp_directory_path() / ("rta_package_path_" + std::to_string(::getpid()));
    fs::create_directories(root_);
  }
  void TearDown() override
  {
    if (had_old_)
      ::setenv("ROS_PACKAGE_PATH", old_.c_str(), 1);
    else
      ::unsetenv("ROS_PACKAGE_PATH");
    fs::remove_all(root_);
  }
  std::string package(const std::string& dir, const std::string& name)
  {
    fs::create_directories(root_ / dir);
    std::ofstream(root_ / dir / "package.xml") << "<package format=\"2\">\n  <name>" << name << "</name>\n</package>\n";
    return (root_ / dir).string();
  }
  fs::path root_;
  bool had_old_ = false;
  std::string old_;
};
}  // namespace

TEST_F(PackagePath, FindsAnEntryThatIsThePackageOrHoldsIt)
{
  const std::string devel = package("src/rover_turn_assist", "rover_turn_assist");
  ::setenv("ROS_PACKAGE_PATH", ((root_ / "src").string() + "/").c_str(), 1);
  EXPECT_EQ(findPackageDirectory(), devel);
  ::setenv("ROS_PACKAGE_PATH", (std::string("/nonexistent:") + devel).c_str(), 1);
  EXPECT_EQ(findPackageDirectory(), devel);
}

TEST_F(PackagePath, TheFirstEntryWinsAndAnotherPackageOfTheSameFolderNameDoesNot)
{
  package("a/rover_turn_assist", "something_else");
  const std::string share = package("share/rover_turn_assist", "rover_turn_assist");
  package("later/rover_turn_assist", "rover_turn_assist");
  ::setenv("ROS_PACKAGE_PATH",
           ((root_ / "a").string() + ":" + (root_ / "share").string() + ":" + (root_ / "later").string()).c_str(), 1);
  EXPECT_EQ(findPackageDirectory(), share);
}

TEST_F(PackagePath, UnsetOrMissingIsAConfigError)
{
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_THROW(findPackageDirectory(), ConfigError);
  ::setenv("ROS_PACKAGE_PATH", root_.string().c_str(), 1);
  EXPECT_THROW(findPackageDirectory(), ConfigError);
}

TEST_F(PackagePath, PackageFileIsRelativeToThePackage)
{
  const std::string share = package("share/rover_turn_assist", "rover_turn_assist");
  ::setenv("ROS_PACKAGE_PATH", (root_ / "share").string().c_str(), 1);
  EXPECT_EQ(packageFile("config/scenes"), share + "/config/scenes");
}

TEST(RosHome, RosHomeFirstThenHomeDotRos)
{
  const std::string ros_home = std::getenv("ROS_HOME") ? std::getenv("ROS_HOME") : "";
  ::setenv("ROS_HOME", "/var/rover", 1);
  EXPECT_EQ(rosHomeDirectory(), "/var/rover");
  ::unsetenv("ROS_HOME");
  ::setenv("HOME", "/tmp/rover_user", 1);
  EXPECT_EQ(rosHomeDirectory(), "/tmp/rover_user/.ros");
  if (!ros_home.empty())
    ::setenv("ROS_HOME", ros_home.c_str(), 1);
}
