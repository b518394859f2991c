// Checks elevation_mapper_node end to end on synthetic clouds (see elevation_mapper.test).
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_srvs/Trigger.h>
#include <unistd.h>
#include <visualization_msgs/Marker.h>

#include <cmath>
#include <filesystem>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/SaveMap.h"
#include "rover_turn_assist/elevation/knowledge.h"

namespace
{
/// Floor over [0.5, 2.5] x [-1, 1] every 5 mm with a box of height box_m over [1.3, 1.7] x [-0.2, 0.2].
sensor_msgs::PointCloud2 boxCloud(double box_m, bool all_nan = false)
{
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = "odom";
  c.header.stamp = ros::Time::now();
  sensor_msgs::PointCloud2Modifier mod(c);
  mod.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z",
                           1, sensor_msgs::PointField::FLOAT32);
  mod.resize(400 * 400);
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 400; ++j, ++x, ++y, ++z)
    {
      const float px = 0.5025f + 0.005f * i, py = -0.9975f + 0.005f * j;
      const bool box = px > 1.3f && px < 1.7f && py > -0.2f && py < 0.2f;
      *x = px;
      *y = py;
      *z = all_nan ? NAN : (box ? static_cast<float>(box_m) : 0.0f);
    }
  return c;
}

class ElevationMapperTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("sweep_cloud", 1);
    trav_sub_ =
        nh_.subscribe<nav_msgs::OccupancyGrid>("traversability", 1, [this](const nav_msgs::OccupancyGridConstPtr& m) {
          trav_ = m;
          ++trav_count_;
        });
    knowledge_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(
        "ground_knowledge", 1, [this](const nav_msgs::OccupancyGridConstPtr& m) { knowledge_ = m; });
    map_sub_ = nh_.subscribe<rover_turn_assist::ElevationMap>(
        "elevation_map", 1, [this](const rover_turn_assist::ElevationMapConstPtr& m) { map_ = m; });
    mesh_sub_ = nh_.subscribe<visualization_msgs::Marker>(
        "elevation_mesh", 1, [this](const visualization_msgs::MarkerConstPtr& m) { mesh_ = m; });
    ASSERT_TRUE(ros::service::waitForService("save_map", 20000));
    ASSERT_TRUE(waitFor([&] { return cloud_pub_.getNumSubscribers() > 0 && mesh_sub_.getNumPublishers() > 0; }));
  }

  template <class Pred>
  bool waitFor(Pred pred, double timeout_s = 20.0)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      ros::spinOnce();
      if (pred())
        return true;
      ros::WallDuration(0.02).sleep();
    }
    return false;
  }

  /// Publish and wait for the traversability grid it produces.
  bool publishAndWait(const sensor_msgs::PointCloud2& c)
  {
    const int before = trav_count_;
    cloud_pub_.publish(c);
    return waitFor([&] { return trav_count_ > before; });
  }

  static std::int8_t cellOf(const nav_msgs::OccupancyGrid& g, double x, double y)
  {
    const int cx = static_cast<int>(std::floor((x - g.info.origin.position.x) / g.info.resolution));
    const int cy = static_cast<int>(std::floor((y - g.info.origin.position.y) / g.info.resolution));
    return g.data[static_cast<std::size_t>(cy) * g.info.width + cx];
  }
  std::int8_t cell(double x, double y) const { return cellOf(*trav_, x, y); }

  bool reload()
  {
    std_srvs::Trigger t;
    EXPECT_TRUE(ros::service::call("elevation_mapper/reload_config", t));
    reload_message_ = t.response.message;
    return t.response.success;
  }

  ros::NodeHandle nh_;
  ros::Publisher cloud_pub_;
  ros::Subscriber trav_sub_, knowledge_sub_, map_sub_, mesh_sub_;
  nav_msgs::OccupancyGridConstPtr trav_, knowledge_;
  rover_turn_assist::ElevationMapConstPtr map_;
  visualization_msgs::MarkerConstPtr mesh_;
  int trav_count_ = 0;
  std::string reload_message_;
};
}  // namespace

TEST_F(ElevationMapperTest, MapsABoxKeepsRunningOnBadInputAndReloads)
{
  ASSERT_TRUE(publishAndWait(boxCloud(0.2)));
  EXPECT_EQ(trav_->header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(trav_->info.origin.orientation.w, 1.0);
  EXPECT_EQ(cell(1.5, 0.0), 100);   // box
  EXPECT_EQ(cell(2.2, 0.6), 0);     // floor
  EXPECT_EQ(cell(-2.0, -2.0), -1);  // never seen
  // ground_knowledge on the same grid: measured where points fell, never seen elsewhere.
  ASSERT_TRUE(waitFor([&] { return knowledge_ && knowledge_->header.stamp == trav_->header.stamp; }));
  EXPECT_EQ(knowledge_->info.width, trav_->info.width);
  EXPECT_EQ(knowledge_->info.origin.position.x, trav_->info.origin.position.x);
  namespace el = rover_turn_assist::elevation;
  EXPECT_EQ(cellOf(*knowledge_, 1.5, 0.0), el::knowledgeValue(el::Knowledge::MEASURED));
  EXPECT_EQ(cellOf(*knowledge_, -2.0, -2.0), el::knowledgeValue(el::Knowledge::NEVER_SEEN));
  ASSERT_TRUE(waitFor([&] { return map_ && mesh_; }));
  EXPECT_EQ(map_->layers.size(), 7u);
  for (const auto& l : map_->layers)
    EXPECT_EQ(l.data.size(), static_cast<std::size_t>(map_->width) * map_->height) << l.name;
  ASSERT_GT(mesh_->points.size(), 0u);
  EXPECT_EQ(mesh_->points.size() % 3, 0u);
  EXPECT_EQ(mesh_->colors.size(), mesh_->points.size());
  for (const auto& p : mesh_->points)
    ASSERT_TRUE(std::isfinite(p.z));

  // save_map writes the files.
  const std::string dir = "/tmp/rta_elevation_rostest_" + std::to_string(::getpid());
  rover_turn_assist::SaveMap save;
  save.request.directory = dir;
  ASSERT_TRUE(ros::service::call("save_map", save));
  EXPECT_TRUE(save.response.success) << save.response.message;
  for (const char* f : {"grid.json", "filtered.tiff", "traversability.pgm", "traversability.yaml", "preview.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  std::filesystem::remove_all(dir);

  // Bad clouds publish nothing; the node keeps its map and runs on.
  const int before = trav_count_;
  sensor_msgs::PointCloud2 empty = boxCloud(0.2);
  empty.width = 0;
  empty.data.clear();
  cloud_pub_.publish(empty);
  cloud_pub_.publish(boxCloud(0.2, true));
  ros::WallDuration(1.0).sleep();
  ros::spinOnce();
  EXPECT_EQ(trav_count_, before);
  save.request.directory = "/proc/forbidden/x";
  ASSERT_TRUE(ros::service::call("save_map", save));
  EXPECT_FALSE(save.response.success);

  // A bad chain is refused naming the filter; the previous one stays.
  XmlRpc::XmlRpcValue chain;
  chain[0]["name"] = "smooth";
  chain[0]["type"] = "gaussian";
  ros::param::set("elevation_mapper/elevation_filters", chain);
  EXPECT_FALSE(reload());
  EXPECT_NE(reload_message_.find("gaussian"), std::string::npos) << reload_message_;
  chain[0]["type"] = "median";
  ros::param::set("elevation_mapper/elevation_filters", chain);
  EXPECT_TRUE(reload()) << reload_message_;

  // A higher step threshold makes the 0.2 m box climbable: its top is no longer a plateau;
  // the rim stays lethal (its slope). The reload re-runs the last sweep at once (its stamp, no
  // new cloud); the next sweep maps under it too.
  ASSERT_TRUE(waitFor([&] { return trav_count_ > before; }));  // the median chain's re-run
  const ros::Time last_sweep = trav_->header.stamp;
  const int reloaded = trav_count_;
  ros::param::set("elevation_mapper/max_step_m", 0.5);
  ASSERT_TRUE(reload()) << reload_message_;
  ASSERT_TRUE(waitFor([&] { return trav_count_ > reloaded && cell(1.5, 0.0) < 100; }));
  EXPECT_EQ(trav_->header.stamp, last_sweep);
  EXPECT_EQ(cell(1.302, 0.0), 100);
  ASSERT_TRUE(publishAndWait(boxCloud(0.2)));
  EXPECT_LT(cell(1.5, 0.0), 100);
  EXPECT_EQ(cell(1.302, 0.0), 100);
  ros::param::set("elevation_mapper/max_step_m", -1.0);
  EXPECT_FALSE(reload());
  EXPECT_NE(reload_message_.find("max_step_m"), std::string::npos) << reload_message_;
}

TEST_F(ElevationMapperTest, ASubscriberThatComesAfterTheSweepGetsTheMapAndItsViews)
{
  ASSERT_TRUE(publishAndWait(boxCloud(0.2)));
  // rviz opened after the sweep: no new cloud comes, the map and both 3-D views must arrive.
  rover_turn_assist::ElevationMapConstPtr map;
  sensor_msgs::PointCloud2ConstPtr cloud;
  visualization_msgs::MarkerConstPtr mesh;
  ros::NodeHandle late;
  auto map_sub = late.subscribe<rover_turn_assist::ElevationMap>(
      "elevation_map", 1, [&](const rover_turn_assist::ElevationMapConstPtr& m) { map = m; });
  auto cloud_sub = late.subscribe<sensor_msgs::PointCloud2>(
      "elevation_cloud", 1, [&](const sensor_msgs::PointCloud2ConstPtr& m) { cloud = m; });
  auto mesh_sub = late.subscribe<visualization_msgs::Marker>(
      "elevation_mesh", 1, [&](const visualization_msgs::MarkerConstPtr& m) { mesh = m; });
  // The 18 MB map may still be on its way to this process when the small grid has arrived: an
  // older latched map can come first; the one of the last sweep must follow.
  const auto last = [&](const auto& m) { return m && m->header.stamp == trav_->header.stamp; };
  ASSERT_TRUE(waitFor([&] { return last(map) && last(cloud) && last(mesh); }))
      << "map " << !!map << " cloud " << !!cloud << " mesh " << !!mesh << " (of the last sweep: " << last(map)
      << last(cloud) << last(mesh) << ")";
  EXPECT_GT(cloud->width * cloud->height, 0u);
  EXPECT_GT(mesh->points.size(), 0u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "elevation_mapper_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
