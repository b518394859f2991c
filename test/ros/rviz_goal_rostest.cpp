// The operator's first step in a real rviz: 2D Nav Goal on rviz/operator.rviz publishes a
// geometry_msgs/PoseStamped on /move_base_simple/goal in the fixed frame (map). With ~with_preview
// the customiser and planner run too: the test publishes a free traversability grid and checks
// that the goal from rviz comes back as a maneuver preview ending at that goal. With ~with_refusal
// the ground beyond x = 1.3 m is unknown: a first goal (sent by the test) gets a preview, the rviz
// goal on the unknown ground is refused, and the screenshots show the red refusal at the goal and
// the first preview gone.
#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/PlanManeuver.h"
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/package.h>
#include <ros/ros.h>

#include <opencv2/imgcodecs.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
std::string g_rviz_config;
std::string g_artefact_dir;

// A child process, killed (by its own pid) and reaped when the object goes away.
class Child
{
public:
  Child(const std::vector<std::string>& argv, const std::string& display, int keep_fd = -1)
  {
    pid_ = fork();
    if (pid_ == 0)
    {
      if (!display.empty())
        setenv("DISPLAY", display.c_str(), 1);
      std::vector<char*> args;
      for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      for (int fd = 3; fd < 256; ++fd)
        if (fd != keep_fd)
          close(fd);
      execvp(args[0], args.data());
      _exit(127);
    }
  }
  ~Child()
  {
    if (pid_ > 0)
    {
      kill(pid_, SIGTERM);
      int status = 0;
      for (int i = 0; i < 100 && waitpid(pid_, &status, WNOHANG) == 0; ++i)
        usleep(50000);
      if (waitpid(pid_, &status, WNOHANG) == 0)
      {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
      }
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool started() const { return pid_ > 0; }

private:
  pid_t pid_ = -1;
};

// Runs a shell command on the given display; @return its exit status.
int onDisplay(const std::string& display, const std::string& command)
{
  return std::system(("DISPLAY=" + display + " " + command).c_str());
}

// Pixels of a screenshot within the rectangle whose colour passes the test.
template <typename Colour>
int countPixels(const std::string& png, int x0, int y0, int x1, int y1, Colour colour)
{
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.rows, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.cols, x1); ++x)
    {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      n += colour(bgr[2], bgr[1], bgr[0]);
    }
  return n;
}

template <typename Pred>
bool spinUntil(Pred pred, double bound_s)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(bound_s);
  while (ros::ok() && !pred() && std::chrono::steady_clock::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  return pred();
}
}  // namespace

TEST(RvizGoal, NavGoalToolPublishesAPoseInTheMapFrame)
{
  // -displayfd lets Xvfb choose a free display number, so parallel tests never collide.
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  Child xvfb({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"}, "",
             fds[1]);
  close(fds[1]);
  ASSERT_TRUE(xvfb.started());
  std::string number;
  char c = 0;
  while (read(fds[0], &c, 1) == 1 && c != '\n')
    number += c;
  close(fds[0]);
  ASSERT_FALSE(number.empty()) << "Xvfb did not report a display";
  const std::string display = ":" + number;

  ros::NodeHandle nh;
  const bool with_refusal = ros::NodeHandle("~").param("with_refusal", false);
  const bool with_preview = with_refusal || ros::NodeHandle("~").param("with_preview", false);
  ros::Publisher grid_pub = nh.advertise<nav_msgs::OccupancyGrid>("traversability", 1, true);
  if (with_preview)
  {
    // 6 m x 4 m of free ground around the rover (at the origin of map), 5 cm cells.
    nav_msgs::OccupancyGrid grid;
    grid.header.frame_id = "map";
    grid.header.stamp = ros::Time::now();
    grid.info.resolution = 0.05;
    grid.info.width = 120;
    grid.info.height = 80;
    grid.info.origin.position.x = -2.0;
    grid.info.origin.position.y = -2.0;
    grid.info.origin.orientation.w = 1.0;
    grid.data.assign(grid.info.width * grid.info.height, 0);
    if (with_refusal)
      for (std::uint32_t cy = 0; cy < grid.info.height; ++cy)
        for (std::uint32_t cx = 66; cx < grid.info.width; ++cx)  // x >= 1.3 m: never seen
          grid.data[cy * grid.info.width + cx] = -1;
    grid_pub.publish(grid);
  }
  std::vector<rover_turn_assist::Maneuver> previews;
  auto preview_sub = nh.subscribe<rover_turn_assist::Maneuver>(
      "maneuver_preview", 10, [&](const rover_turn_assist::ManeuverConstPtr& m) { previews.push_back(*m); });
  std::vector<rover_turn_assist::ManeuverRefusal> refusals;
  auto refusal_sub = nh.subscribe<rover_turn_assist::ManeuverRefusal>(
      "maneuver_refusal", 10, [&](const rover_turn_assist::ManeuverRefusalConstPtr& m) { refusals.push_back(*m); });
  std::vector<geometry_msgs::PoseStamped> goals;
  auto sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "/move_base_simple/goal", 10, [&](const geometry_msgs::PoseStampedConstPtr& m) { goals.push_back(*m); });

  Child rviz({"rviz", "-d", g_rviz_config, "__name:=rviz_under_test"}, display);
  ASSERT_TRUE(rviz.started());
  ASSERT_EQ(onDisplay(display, "timeout 60 xdotool search --sync --onlyvisible --name 'RViz' > /dev/null"), 0)
      << "no rviz window appeared";
  // The SetGoal tool advertises its topic when rviz has loaded the configuration.
  ASSERT_TRUE(spinUntil([&] { return sub.getNumPublishers() > 0; }, 60.0)) << "rviz never advertised the goal topic";
  const std::string before_png = g_artefact_dir + "/rviz_before_refusal.png";
  if (with_refusal)
  {
    // The operator's previous goal, 20 cm ahead on seen ground: its preview is on screen.
    ros::Publisher goal_pub = nh.advertise<geometry_msgs::PoseStamped>("/move_base_simple/goal", 1);
    // A goal is not latched: send it once the customiser (besides this test) listens.
    ASSERT_TRUE(spinUntil([&] { return goal_pub.getNumSubscribers() >= 2; }, 30.0));
    geometry_msgs::PoseStamped first;
    first.header.frame_id = "map";
    first.header.stamp = ros::Time::now();
    first.pose.position.x = 0.5;
    first.pose.orientation.w = 1.0;
    goal_pub.publish(first);
    ASSERT_TRUE(spinUntil([&] { return !previews.empty(); }, 60.0)) << "no preview for the first goal";
    spinUntil([] { return false; }, 2.0);
    onDisplay(display, "import -window root '" + before_png + "'");
    goals.clear();
  }

  // Without a window manager the window sits at (0, 0); the render view fills the area right of
  // the Displays dock, and its centre looks at the view's focal point on the ground plane.
  const int x = 820;
  const int y = 500;
  // A click gives the render view keyboard focus; 'g' is rviz's shortcut for 2D Nav Goal.
  ASSERT_EQ(onDisplay(display, "xdotool mousemove " + std::to_string(x) + " " + std::to_string(y) +
                                   " click 1 sleep 0.5 key g sleep 0.5"),
            0);
  std::string drag = "xdotool mousemove " + std::to_string(x) + " " + std::to_string(y) + " mousedown 1";
  for (int step = 1; step <= 10; ++step)
    drag += " sleep 0.05 mousemove " + std::to_string(x + 8 * step) + " " + std::to_string(y - 4 * step);
  ASSERT_EQ(onDisplay(display, drag), 0);
  // While the button is held rviz draws the goal arrow: that is the screenshot worth keeping.
  onDisplay(display, "import -window root '" + g_artefact_dir + "/rviz_goal.png'");
  ASSERT_EQ(onDisplay(display, "xdotool mouseup 1"), 0);

  ASSERT_TRUE(spinUntil([&] { return !goals.empty(); }, 20.0)) << "no goal on /move_base_simple/goal";
  const auto& goal = goals.front();
  EXPECT_EQ(goal.header.frame_id, "map");
  const auto& q = goal.pose.orientation;
  EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-6);
  EXPECT_NEAR(q.x, 0.0, 1e-9) << "a 2D goal turns about z only";
  EXPECT_NEAR(q.y, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(goal.pose.position.z, 0.0);
  EXPECT_TRUE(std::isfinite(goal.pose.position.x) && std::isfinite(goal.pose.position.y));
  if (!with_preview)
    return;
  if (with_refusal)
  {
    ASSERT_TRUE(
        spinUntil([&] { return !refusals.empty() && refusals.back().goal.header.stamp == goal.header.stamp; }, 60.0))
        << "no maneuver_refusal for the rviz goal on unknown ground";
    EXPECT_EQ(refusals.back().error_code, rover_turn_assist::PlanManeuver::Response::GOAL_UNKNOWN)
        << refusals.back().reason;
    spinUntil([] { return false; }, 2.0);
    const std::string after_png = g_artefact_dir + "/rviz_refusal.png";
    onDisplay(display, "import -window root '" + after_png + "'");
    // The refusal's red (1.0, 0.1, 0.1) text and outline around the goal's screen position (the
    // drag started there; the text stands 0.6 m above it).
    const auto red = [](int r, int g, int b) { return r > 200 && g < 80 && b < 80; };
    const int red_before = countPixels(before_png, x - 300, y - 250, x + 300, y + 100, red);
    const int red_after = countPixels(after_png, x - 300, y - 250, x + 300, y + 100, red);
    EXPECT_GT(red_after, red_before + 200)
        << "no red refusal at the goal (" << red_before << " -> " << red_after << ")";
    // The previous preview's thick yellow goal outline is withdrawn (its path lies under the
    // rover's body). The render view only: the Displays dock on the left has coloured icons.
    const auto yellow = [](int r, int g, int b) { return r > 200 && g > 170 && b < 90; };
    const int view_x0 = 380, view_y0 = 70, view_x1 = 1270, view_y1 = 920;
    const int yellow_before = countPixels(before_png, view_x0, view_y0, view_x1, view_y1, yellow);
    const int yellow_after = countPixels(after_png, view_x0, view_y0, view_x1, view_y1, yellow);
    EXPECT_GT(yellow_before, 50) << "the first preview was not on screen";
    EXPECT_LT(yellow_after, 10) << "the first preview's goal outline is still shown (" << yellow_before << " -> "
                                << yellow_after << ")";
    return;
  }

  ASSERT_TRUE(spinUntil([&] { return !previews.empty(); }, 60.0)) << "no maneuver_preview for the rviz goal";
  const auto& preview = previews.back();
  const double goal_yaw = 2.0 * std::atan2(q.z, q.w);
  EXPECT_NEAR(preview.goal.x, goal.pose.position.x, 0.01);
  EXPECT_NEAR(preview.goal.y, goal.pose.position.y, 0.01);
  EXPECT_NEAR(std::remainder(preview.goal.theta - goal_yaw, 2.0 * M_PI), 0.0, 0.5 * M_PI / 180.0);
  EXPECT_FALSE(preview.segments.empty());
  // Give rviz a moment to draw the preview's path and markers before the screenshot.
  spinUntil([] { return false; }, 2.0);
  onDisplay(display, "import -window root '" + g_artefact_dir + "/rviz_preview.png'");
}

int main(int argc, char** argv)
{
  // rostest passes --gtest_output=xml:PATH; the screenshot goes next to that result file.
  g_artefact_dir = ".";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const std::string prefix = "--gtest_output=xml:";
    if (arg.rfind(prefix, 0) == 0)
    {
      const std::string path = arg.substr(prefix.size());
      const auto slash = path.find_last_of('/');
      if (slash != std::string::npos)
        g_artefact_dir = path.substr(0, slash);
    }
  }
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "rviz_goal_rostest");
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: rviz_goal_rostest RVIZ_CONFIG\n");
    return 2;
  }
  g_rviz_config = argv[1];
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
