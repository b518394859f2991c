// ackermann_path_customiser_node end to end: NO_MAP before a grid, the U-turn in rover_sim's
// corridor_turn by service (seven_atomic, smooth) and by an rviz goal, every published output,
// and the error codes for bad requests, after which the node still plans.
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>

#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/PlanHolonomic.h"
#include "rover_turn_assist/PlanManeuver.h"

using rover_turn_assist::Maneuver;
using rover_turn_assist::ManeuverSegment;
using rover_turn_assist::PlanHolonomic;
using rover_turn_assist::PlanManeuver;

namespace
{
// corridor_turn at 0.05 m in odom: walls at |y| >= 0.65 m, closed end at x = 3.0 m, open end = border.
nav_msgs::OccupancyGrid corridor()
{
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "odom";
  m.info.resolution = 0.05f;
  m.info.width = 102;
  m.info.height = 30;
  m.info.origin.position.x = -2.0;
  m.info.origin.position.y = -0.75;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(m.info.width * m.info.height, 0);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 102; ++x)
      if (y < 2 || y >= 28 || x >= 100)
        m.data[y * 102 + x] = 100;
  return m;
}

geometry_msgs::PoseStamped pose(double x, double y, double yaw, const std::string& frame = "map")
{
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.pose.position.x = x;
  p.pose.position.y = y;
  tf2::Quaternion q;
  q.setRPY(0, 0, yaw);
  p.pose.orientation.x = q.x();
  p.pose.orientation.y = q.y();
  p.pose.orientation.z = q.z();
  p.pose.orientation.w = q.w();
  return p;
}

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

// What the C167 bridge does: drive each segment from the maneuver's start, in closed form.
void expectExecutesToGoal(const Maneuver& m)
{
  double x = m.start.x, y = m.start.y, th = m.start.theta;
  for (const auto& s : m.segments)
  {
    EXPECT_NEAR(s.start_pose.x, x, 1e-6);
    EXPECT_NEAR(s.start_pose.y, y, 1e-6);
    EXPECT_NEAR(wrap(s.start_pose.theta - th), 0.0, 1e-6);
    EXPECT_GE(s.length_m, 0.0);
    EXPECT_NEAR(std::tan(s.steering_rad) / 0.40, s.curvature_1pm, 1e-9);  // URDF wheelbase
    EXPECT_LE(std::abs(s.steering_rad), 0.45 + 1e-9);                     // URDF steering limit
    const double d = s.direction * s.length_m;
    if (s.type == ManeuverSegment::STRAIGHT)
    {
      EXPECT_EQ(s.curvature_1pm, 0.0);
      x += d * std::cos(th);
      y += d * std::sin(th);
    }
    else
    {
      const double k = s.curvature_1pm, th1 = th + k * d;
      x += (std::sin(th1) - std::sin(th)) / k;
      y -= (std::cos(th1) - std::cos(th)) / k;
      th = th1;
    }
  }
  EXPECT_NEAR(x, m.goal.x, 0.01);
  EXPECT_NEAR(y, m.goal.y, 0.01);
  EXPECT_NEAR(wrap(th - m.goal.theta), 0.0, 0.5 * M_PI / 180);
}

class CustomiserNode : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    nh_ = new ros::NodeHandle;
    holonomic_ = nh_->advertiseService("plan_holonomic", &CustomiserNode::fakeHolonomic);
    grid_pub_ = nh_->advertise<nav_msgs::OccupancyGrid>("traversability", 1, true);
    goal_pub_ = nh_->advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1);
    preview_sub_ = nh_->subscribe("maneuver_preview", 10, &CustomiserNode::onPreview);
    path_sub_ = nh_->subscribe("ackermann_path", 10, &CustomiserNode::onPath);
    markers_sub_ = nh_->subscribe("maneuver_markers", 10, &CustomiserNode::onMarkers);
    tf_ = new tf2_ros::StaticTransformBroadcaster;
    geometry_msgs::TransformStamped T;
    T.header.stamp = ros::Time::now();
    T.header.frame_id = "odom";
    T.child_frame_id = "base_link";
    T.transform.translation.x = 1.0;  // corridor_turn's start pose
    T.transform.rotation.w = 1.0;
    geometry_msgs::TransformStamped map_odom;  // what the launch files' static_transform_publisher sends
    map_odom.header.stamp = T.header.stamp;
    map_odom.header.frame_id = "map";
    map_odom.child_frame_id = "odom";
    map_odom.transform.rotation.w = 1.0;
    tf_->sendTransform(std::vector<geometry_msgs::TransformStamped>{map_odom, T});
    spinner_ = new ros::AsyncSpinner(2);
    spinner_->start();
  }

  // Static handles would otherwise be destroyed after roscpp's own statics at exit (ASan:
  // heap-use-after-free in ~Subscriber); release them while roscpp is alive.
  static void TearDownTestSuite()
  {
    spinner_->stop();
    delete spinner_;
    preview_sub_ = path_sub_ = markers_sub_ = ros::Subscriber();
    grid_pub_ = goal_pub_ = ros::Publisher();
    holonomic_ = ros::ServiceServer();
    delete tf_;
    delete nh_;
  }

  // The spinner threads write these while the test reads copies under the lock.
  static void onPreview(const Maneuver::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    preview_ = *m;
  }
  static void onPath(const nav_msgs::Path::ConstPtr& p)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    path_ = *p;
  }
  static void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    markers_ = *m;
  }
  static Maneuver preview()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return preview_;
  }
  static nav_msgs::Path path()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return path_;
  }
  static visualization_msgs::MarkerArray markers()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return markers_;
  }

  // A straight holonomic path; goals beyond x = 2.9 m are unreachable for it.
  static bool fakeHolonomic(PlanHolonomic::Request& req, PlanHolonomic::Response& res)
  {
    ++holonomic_calls_;
    if (req.goal.pose.position.x > 2.9)
    {
      res.error_code = PlanHolonomic::Response::NO_PATH;
      res.message = "stand-in: no path";
      return true;
    }
    nav_msgs::Path p;
    p.header = req.start.header;
    p.poses = {req.start, req.goal};
    res.paths.push_back(p);
    res.error_code = PlanHolonomic::Response::OK;
    return true;
  }

  static PlanManeuver::Response call(const PlanManeuver::Request& req)
  {
    ros::ServiceClient c = nh_->serviceClient<PlanManeuver>("plan_maneuver");
    EXPECT_TRUE(c.waitForExistence(ros::Duration(20.0)));
    PlanManeuver srv;
    srv.request = req;
    EXPECT_TRUE(c.call(srv));
    return srv.response;
  }

  static PlanManeuver::Request uTurn(const std::string& method)
  {
    PlanManeuver::Request req;
    req.use_start = false;
    req.goal = pose(1.0, 0.0, M_PI);
    req.method = method;
    return req;
  }

  static bool waitFor(const std::function<bool()>& done)
  {
    for (int i = 0; i < 200 && ros::ok(); ++i)
    {
      if (done())
        return true;
      ros::Duration(0.05).sleep();
    }
    return false;
  }

  static ros::NodeHandle* nh_;
  static ros::ServiceServer holonomic_;
  static ros::Publisher grid_pub_, goal_pub_;
  static ros::Subscriber preview_sub_, path_sub_, markers_sub_;
  static tf2_ros::StaticTransformBroadcaster* tf_;
  static ros::AsyncSpinner* spinner_;
  static std::mutex mutex_;
  static Maneuver preview_;
  static nav_msgs::Path path_;
  static visualization_msgs::MarkerArray markers_;
  static std::atomic<int> holonomic_calls_;
};
ros::NodeHandle* CustomiserNode::nh_;
ros::ServiceServer CustomiserNode::holonomic_;
ros::Publisher CustomiserNode::grid_pub_, CustomiserNode::goal_pub_;
ros::Subscriber CustomiserNode::preview_sub_, CustomiserNode::path_sub_, CustomiserNode::markers_sub_;
tf2_ros::StaticTransformBroadcaster* CustomiserNode::tf_;
ros::AsyncSpinner* CustomiserNode::spinner_;
std::mutex CustomiserNode::mutex_;
Maneuver CustomiserNode::preview_;
nav_msgs::Path CustomiserNode::path_;
visualization_msgs::MarkerArray CustomiserNode::markers_;
std::atomic<int> CustomiserNode::holonomic_calls_{0};
}  // namespace

// Runs first: no grid has been published yet.
TEST_F(CustomiserNode, NoMapBeforeTheGrid)
{
  const auto res = call(uTurn("seven_atomic"));
  EXPECT_EQ(res.error_code, PlanManeuver::Response::NO_MAP);
  EXPECT_FALSE(res.message.empty());
  // An rviz goal that overtakes the first map is kept and planned when the map arrives.
  ASSERT_TRUE(waitFor([] { return goal_pub_.getNumSubscribers() > 0; }));
  const uint32_t before = preview().id;
  goal_pub_.publish(pose(1.0, 0.0, M_PI));
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(preview().id, before);
  grid_pub_.publish(corridor());
  EXPECT_TRUE(waitFor([&] { return preview().id != before; })) << "the early goal was not planned";
  // The grid is latched; planning with it proves it arrived.
  EXPECT_TRUE(waitFor([] { return call(uTurn("turn")).error_code == PlanManeuver::Response::OK; }));
}

TEST_F(CustomiserNode, UTurnInTheCorridorBySevenAtomicAndSmooth)
{
  for (const char* method : {"seven_atomic", "smooth"})
  {
    const int calls = holonomic_calls_;
    const auto res = call(uTurn(method));
    ASSERT_EQ(res.error_code, PlanManeuver::Response::OK) << method << ": " << res.message;
    EXPECT_GT(holonomic_calls_, calls);
    const Maneuver& m = res.maneuver;
    EXPECT_EQ(m.method, method);
    EXPECT_EQ(m.header.frame_id, "odom");
    EXPECT_NEAR(m.start.x, 1.0, 1e-9);
    EXPECT_GT(m.metrics.cusps, 2u);
    EXPECT_LE(m.metrics.max_curvature_1pm, std::tan(0.45) / 0.40 + 1e-9);
    EXPECT_GE(m.metrics.length_m, M_PI * 0.40 / std::tan(0.45) - 1e-6);  // Reeds-Shepp lower bound rho * pi
    expectExecutesToGoal(m);

    ASSERT_TRUE(waitFor([&] { return preview().id == m.id; })) << method;
    // Latched and published before the service returns: the path and markers of this maneuver.
    ASSERT_TRUE(waitFor([&] {
      const auto p = path();
      return !p.poses.empty() && std::abs(p.poses.back().pose.orientation.z) > 0.99 && p.header.stamp == m.header.stamp;
    }));
    EXPECT_NEAR(path().poses.back().pose.position.x, 1.0, 0.01);
    ASSERT_TRUE(waitFor([&] {
      const auto mk = markers();
      return mk.markers.size() >= 4 && mk.markers.back().header.stamp == m.header.stamp;
    }));
    bool forward = false, reverse = false, cusps = false, text = false, goal = false;
    std::size_t cusp_outlines = 0;
    for (const auto& mk : markers().markers)
    {
      forward |= mk.ns == "path_forward" && !mk.points.empty();
      reverse |= mk.ns == "path_reverse" && !mk.points.empty();
      cusps |= mk.ns == "cusps" && mk.points.size() == m.metrics.cusps;
      if (mk.ns == "footprint_cusps")
        cusp_outlines = mk.points.size() / 8;  // four lines of two points per outline
      goal |= mk.ns == "footprint_goal" && mk.points.size() == 8;
      text |=
          mk.ns == "summary" && mk.text.find(method) != std::string::npos && mk.text.find("cusps") != std::string::npos;
    }
    EXPECT_TRUE(forward && reverse && cusps && text && goal) << method;
    EXPECT_EQ(cusp_outlines, m.metrics.cusps) << "an outline at every cusp, and only there";
  }
}

TEST_F(CustomiserNode, RvizGoalIsPlannedWithTheDefaultMethod)
{
  const uint32_t before = preview().id;
  ASSERT_TRUE(waitFor([&] {
    // Repeated until the node's subscription has connected (a goal is not latched).
    if (preview().id == before)
      goal_pub_.publish(pose(1.0, 0.0, M_PI));
    return preview().id != before;
  }));
  const Maneuver m = preview();
  EXPECT_NE(m.method, "auto");  // auto reports the method it picked
  expectExecutesToGoal(m);
}

TEST_F(CustomiserNode, BadRequestsNameTheReasonAndTheNodeKeepsRunning)
{
  auto req = uTurn("dubins");
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::UNKNOWN_METHOD);
  req = uTurn("auto");
  req.goal.pose.position.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::GOAL_INVALID);
  req = uTurn("auto");
  req.goal.pose.position.x = 7.0;
  const auto outside = call(req);
  EXPECT_EQ(outside.error_code, PlanManeuver::Response::GOAL_INVALID);
  EXPECT_NE(outside.message.find("outside"), std::string::npos);
  req = uTurn("auto");
  req.goal.pose.position.y = 0.6;
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::GOAL_IN_OBSTACLE);
  req = uTurn("auto");
  req.goal.header.frame_id = "nowhere";
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::GOAL_INVALID);
  req = uTurn("auto");
  req.use_start = true;
  req.start = pose(2.9, 0.0, 0.0, "odom");  // the front overhang is in the end wall
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::START_IN_OBSTACLE);
  req = uTurn("seven_atomic");
  req.goal = pose(2.0, 0.0, 0.0);
  req.use_start = true;
  req.start = pose(-1.0, 0.0, 0.0);
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::OK);  // an explicit start, straight ahead
  req.goal = pose(2.45, 0.0, 0.0);
  EXPECT_EQ(call(req).error_code, PlanManeuver::Response::OK);
  req.goal = pose(2.45, 0.0, M_PI);
  req.method = "turn";  // only changes the heading on the spot: the goal is elsewhere
  const auto blocked = call(req);
  EXPECT_EQ(blocked.error_code, PlanManeuver::Response::NO_PATH);
  EXPECT_FALSE(blocked.message.empty());
  EXPECT_EQ(call(uTurn("smooth")).error_code, PlanManeuver::Response::OK);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "customiser_rostest");
  return RUN_ALL_TESTS();
}
