// delay_relay_node against its contract: content, order, type and latching are preserved and no
// message arrives before its delay has passed. Parameter validation is tested in-process.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <chrono>
#include <mutex>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/delay_relay_node.h"

namespace
{
using Clock = std::chrono::steady_clock;

// Spins until pred() holds or the bound passes; the bound only stops a broken run from hanging.
template <typename Pred>
bool spinUntil(Pred pred, double bound_s = 20.0)
{
  const auto end = Clock::now() + std::chrono::duration<double>(bound_s);
  while (ros::ok() && !pred() && Clock::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return pred();
}

template <typename Pub>
void waitForSubscribers(const Pub& pub)
{
  ASSERT_TRUE(spinUntil([&] { return pub.getNumSubscribers() > 0; })) << pub.getTopic();
}
}  // namespace

TEST(DelayRelay, DelayedTopicKeepsOrderAndContentAndIsNeverEarly)
{
  ros::NodeHandle nh;
  std::vector<std::pair<std::string, Clock::time_point>> received;
  auto sub = nh.subscribe<std_msgs::String>("relay_out/chatter", 100, [&](const std_msgs::StringConstPtr& m) {
    received.emplace_back(m->data, Clock::now());
  });
  auto pub = nh.advertise<std_msgs::String>("relay_in/chatter", 100);
  waitForSubscribers(pub);
  // No probing: the relay holds its first messages until our subscription has connected.
  std::vector<Clock::time_point> sent;
  for (int i = 0; i < 5; ++i)
  {
    std_msgs::String m;
    m.data = "message " + std::to_string(i);
    sent.push_back(Clock::now());
    pub.publish(m);
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(spinUntil([&] { return received.size() >= 5; }));
  ASSERT_EQ(received.size(), 5u);
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(received[i].first, "message " + std::to_string(i));
    const double after_s = std::chrono::duration<double>(received[i].second - sent[i]).count();
    EXPECT_GE(after_s, 1.0) << "message " << i << " arrived before its 1 s delay";
  }
}

TEST(DelayRelay, UndelayedTopicKeepsItsType)
{
  ros::NodeHandle nh;
  std::vector<geometry_msgs::PoseStamped> received;
  auto sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "relay_out/pose", 10, [&](const geometry_msgs::PoseStampedConstPtr& m) { received.push_back(*m); });
  auto pub = nh.advertise<geometry_msgs::PoseStamped>("relay_in/pose", 10);
  waitForSubscribers(pub);
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = "map";
  pose.pose.position.x = 1.25;
  pose.pose.position.y = -0.5;
  pose.pose.orientation.z = 1.0;
  // Published once: the first message makes the relay advertise its output and is held until
  // this subscriber is connected, so it is not lost.
  pub.publish(pose);
  ASSERT_TRUE(spinUntil([&] { return !received.empty(); }));
  EXPECT_EQ(received.size(), 1u);
  EXPECT_EQ(received.front().header.frame_id, "map");
  EXPECT_DOUBLE_EQ(received.front().pose.position.x, 1.25);
  EXPECT_DOUBLE_EQ(received.front().pose.position.y, -0.5);
  EXPECT_DOUBLE_EQ(received.front().pose.orientation.z, 1.0);
}

TEST(DelayRelay, LatchedInputGivesALatchedOutput)
{
  ros::NodeHandle nh;
  auto pub = nh.advertise<std_msgs::String>("relay_in/latched", 1, true);
  std_msgs::String m;
  m.data = "kept for late subscribers";
  pub.publish(m);
  waitForSubscribers(pub);
  // Wait until the relay has advertised its output (after the delay), then subscribe late.
  ASSERT_TRUE(spinUntil([] {
    ros::master::V_TopicInfo topics;
    ros::master::getTopics(topics);
    for (const auto& t : topics)
      if (t.name == "/relay_out/latched")
        return true;
    return false;
  }));
  ros::WallDuration(0.2).sleep();
  std::vector<std::string> received;
  auto sub = nh.subscribe<std_msgs::String>("relay_out/latched", 1,
                                            [&](const std_msgs::StringConstPtr& r) { received.push_back(r->data); });
  ASSERT_TRUE(spinUntil([&] { return !received.empty(); }));
  EXPECT_EQ(received.front(), "kept for late subscribers");
}

TEST(DelayRelay, InvalidParametersAreRejectedBeforeSubscribing)
{
  using rover_turn_assist::ConfigError;
  using rover_turn_assist::nodes::DelayRelayNode;
  ros::NodeHandle nh;
  const auto attempt = [&](const std::string& ns) { DelayRelayNode node(nh, ros::NodeHandle("~" + ns)); };

  ros::NodeHandle("~negative").setParam("delay_s", -1.0);
  ros::NodeHandle("~negative").setParam("operator_ns", "operator");
  ros::NodeHandle("~negative").setParam("uplink", std::vector<std::string>{"goal"});
  EXPECT_THROW(attempt("negative"), ConfigError);

  EXPECT_THROW(attempt("empty"), ConfigError);

  ros::NodeHandle("~loop").setParam("operator_ns", "/");
  ros::NodeHandle("~loop").setParam("uplink", std::vector<std::string>{"goal"});
  EXPECT_THROW(attempt("loop"), ConfigError);

  ros::NodeHandle("~no_ns").setParam("uplink", std::vector<std::string>{"goal"});
  EXPECT_THROW(attempt("no_ns"), ConfigError);

  XmlRpc::XmlRpcValue topics;
  topics[0]["input"] = "a";
  topics[0]["output"] = "b";
  topics[0]["dely_s"] = 1.0;
  ros::NodeHandle("~typo").setParam("topics", topics);
  EXPECT_THROW(attempt("typo"), ConfigError);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "teleop_delay_relay_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
