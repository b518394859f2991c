// The planner node end to end: NO_MAP before a map, then every error code, a path around a block,
// the holonomic_path and decomposition topics, and a rejected map that replaces the good one.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <limits>

#include "rover_turn_assist/PlanHolonomic.h"

using rover_turn_assist::PlanHolonomic;

namespace
{
// 6 m x 4 m at 0.05 m, a 2 m x 2 m block in the middle; frame "map".
nav_msgs::OccupancyGrid blockMap()
{
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.resolution = 0.05f;
  m.info.width = 120;
  m.info.height = 80;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(m.info.width * m.info.height, 0);
  for (int y = 20; y < 60; ++y)
    for (int x = 40; x < 80; ++x)
      m.data[y * m.info.width + x] = 100;
  return m;
}

geometry_msgs::PoseStamped pose(double x, double y, const std::string& frame = "map")
{
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.orientation.w = 1.0;
  return p;
}

class PlannerNode : public ::testing::Test
{
protected:
  void SetUp() override
  {
    client_ = nh_.serviceClient<PlanHolonomic>("plan_holonomic");
    ASSERT_TRUE(client_.waitForExistence(ros::Duration(20.0)));
    path_sub_ = nh_.subscribe<nav_msgs::Path>("holonomic_path", 1, [this](const nav_msgs::Path::ConstPtr& p) {
      path_ = *p;
      ++paths_;
    });
    marker_sub_ = nh_.subscribe<visualization_msgs::MarkerArray>(
        "decomposition", 1, [this](const visualization_msgs::MarkerArray::ConstPtr& m) {
          markers_ = *m;
          ++marker_msgs_;
        });
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("traversability", 1, true);
  }

  PlanHolonomic::Response call(const geometry_msgs::PoseStamped& s, const geometry_msgs::PoseStamped& g,
                               unsigned alt = 0)
  {
    PlanHolonomic srv;
    srv.request.start = s;
    srv.request.goal = g;
    srv.request.alternatives = alt;
    EXPECT_TRUE(client_.call(srv));
    return srv.response;
  }

  // Publish a map and wait (bounded) until the node answers with something other than NO_MAP.
  bool publishAndWait(const nav_msgs::OccupancyGrid& map)
  {
    map_pub_.publish(map);
    for (int i = 0; i < 100; ++i)
    {
      ros::spinOnce();
      if (call(pose(0.5, 0.5), pose(5.5, 3.5)).error_code != PlanHolonomic::Response::NO_MAP)
        return true;
      ros::Duration(0.05).sleep();
    }
    return false;
  }

  template <typename Pred>
  bool spinUntil(Pred pred)
  {
    for (int i = 0; i < 200 && !pred(); ++i)
    {
      ros::spinOnce();
      ros::Duration(0.02).sleep();
    }
    return pred();
  }

  ros::NodeHandle nh_;
  ros::ServiceClient client_;
  ros::Subscriber path_sub_, marker_sub_;
  ros::Publisher map_pub_;
  nav_msgs::Path path_;
  visualization_msgs::MarkerArray markers_;
  int paths_ = 0, marker_msgs_ = 0;
};
}  // namespace

TEST_F(PlannerNode, ServesEveryErrorCodeAndPaths)
{
  const auto before = call(pose(0.5, 0.5), pose(5.5, 3.5));
  EXPECT_EQ(before.error_code, PlanHolonomic::Response::NO_MAP);
  EXPECT_FALSE(before.message.empty());

  ASSERT_TRUE(publishAndWait(blockMap()));
  ASSERT_TRUE(spinUntil([&] { return marker_msgs_ > 0; }));
  bool has_cells = false, has_graph = false;
  for (const auto& m : markers_.markers)
  {
    has_cells = has_cells || (m.ns == "cells" && !m.points.empty());
    has_graph = has_graph || (m.ns == "graph" && !m.points.empty());
    EXPECT_EQ(m.header.frame_id, "map");
  }
  EXPECT_TRUE(has_cells);
  EXPECT_TRUE(has_graph);

  const auto ok = call(pose(0.5, 2.0), pose(5.5, 2.0), 1);
  ASSERT_EQ(ok.error_code, PlanHolonomic::Response::OK) << ok.message;
  ASSERT_EQ(ok.paths.size(), 2u);  // below and above the block
  for (const auto& p : ok.paths)
  {
    ASSERT_GE(p.poses.size(), 3u);
    EXPECT_EQ(p.header.frame_id, "map");
    EXPECT_DOUBLE_EQ(p.poses.front().pose.position.x, 0.5);
    EXPECT_DOUBLE_EQ(p.poses.back().pose.position.x, 5.5);
    // The path leaves the block's rows: it passes below y = 1 or above y = 3.
    bool detours = false;
    for (const auto& q : p.poses)
      detours = detours || q.pose.position.y < 1.0 || q.pose.position.y > 3.0;
    EXPECT_TRUE(detours);
  }
  // Earlier OK answers (while waiting for the map) were published too: wait for this request's path.
  ASSERT_TRUE(spinUntil([&] {
    return paths_ > 0 && path_.poses.size() == ok.paths[0].poses.size() && path_.poses.front().pose.position.y == 2.0 &&
           path_.poses.back().pose.position.y == 2.0;
  }));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(call(pose(-1.0, 2.0), pose(5.5, 2.0)).error_code, PlanHolonomic::Response::START_INVALID);
  EXPECT_EQ(call(pose(nan, 2.0), pose(5.5, 2.0)).error_code, PlanHolonomic::Response::START_INVALID);
  EXPECT_EQ(call(pose(0.5, 2.0), pose(5.5, 9.0)).error_code, PlanHolonomic::Response::GOAL_INVALID);
  EXPECT_EQ(call(pose(0.5, 2.0), pose(5.5, nan)).error_code, PlanHolonomic::Response::GOAL_INVALID);
  const auto in_block = call(pose(3.0, 2.0), pose(5.5, 2.0));
  EXPECT_EQ(in_block.error_code, PlanHolonomic::Response::START_IN_OBSTACLE);
  EXPECT_NE(in_block.message.find("obstacle"), std::string::npos) << in_block.message;
  // 0.1 m from the block: closer than the robot radius (half width 0.22 m + 0.05 m margin).
  EXPECT_EQ(call(pose(0.5, 2.0), pose(1.9, 2.0)).error_code, PlanHolonomic::Response::GOAL_IN_OBSTACLE);
  const auto no_tf = call(pose(0.5, 2.0, "nowhere"), pose(5.5, 2.0));
  EXPECT_EQ(no_tf.error_code, PlanHolonomic::Response::START_INVALID);
  EXPECT_NE(no_tf.message.find("nowhere"), std::string::npos) << no_tf.message;

  // A wall across the map: NO_PATH.
  auto walled = blockMap();
  for (int y = 0; y < 80; ++y)
    walled.data[y * 120 + 100] = 100;
  map_pub_.publish(walled);
  ASSERT_TRUE(
      spinUntil([&] { return call(pose(0.5, 2.0), pose(5.5, 2.0)).error_code == PlanHolonomic::Response::NO_PATH; }));

  // An inconsistent map replaces the good one: NO_MAP naming the problem, and the node keeps serving.
  auto broken = blockMap();
  broken.data.resize(17);
  map_pub_.publish(broken);
  ASSERT_TRUE(
      spinUntil([&] { return call(pose(0.5, 2.0), pose(5.5, 2.0)).error_code == PlanHolonomic::Response::NO_MAP; }));
  EXPECT_NE(call(pose(0.5, 2.0), pose(5.5, 2.0)).message.find("rejected"), std::string::npos);
  auto empty = blockMap();
  empty.info.width = 0;
  empty.data.clear();
  map_pub_.publish(empty);
  ros::Duration(0.3).sleep();
  EXPECT_EQ(call(pose(0.5, 2.0), pose(5.5, 2.0)).error_code, PlanHolonomic::Response::NO_MAP);
  ASSERT_TRUE(publishAndWait(blockMap()));
  EXPECT_EQ(call(pose(0.5, 2.0), pose(5.5, 2.0)).error_code, PlanHolonomic::Response::OK);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_rostest");
  return RUN_ALL_TESTS();
}
