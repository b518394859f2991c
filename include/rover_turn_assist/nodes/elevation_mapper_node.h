#pragma once
/// @file elevation_mapper_node: sweep clouds -> elevation map, traversability grid, 3-D view.
#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/Marker.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rover_turn_assist/ElevationMap.h"
#include "rover_turn_assist/SaveMap.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/mapper.h"

namespace rover_turn_assist::nodes
{
/// Subscribes `sweep_cloud` and `odom` (ages the fused map, marks the driven path); publishes `elevation_map`, `traversability` (latched),
/// `elevation_cloud`, `elevation_mesh`; services `save_map`, `~reload_config`. Parameters:
/// docs/elevation.md. Single-threaded: every callback runs on the global queue.
class ElevationMapperNode
{
public:
  /// Reads and validates every parameter before subscribing. @throw ConfigError
  ElevationMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  struct Settings
  {
    elevation::MapperConfig mapper;
    std::vector<elevation::FilterSpec> filters;
  };
  /// Filter chain and thresholds from the parameter server. @throw ConfigError
  Settings readSettings() const;
  void cloudCallback(const sensor_msgs::PointCloud2ConstPtr& msg);
  void processCloud(const sensor_msgs::PointCloud2& msg);
  void odomCallback(const nav_msgs::OdometryConstPtr& msg);
  /// Latest robot_frame pose in fixed_frame from tf, nothing (throttled warning) without one.
  std::optional<elevation::RobotPose> robotPose();
  bool saveMap(rover_turn_assist::SaveMap::Request& req, rover_turn_assist::SaveMap::Response& res);
  bool reloadConfig(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void fault(const std::string& what);
  /// The 3-D views are made only for subscribers; one that connects after a sweep gets the views
  /// of the last map at once (latched from then on).
  void publishViews();

  ros::NodeHandle nh_, pnh_;
  common::VehicleGeometry vehicle_;
  std::string fixed_frame_ = "odom";
  std::string robot_frame_ = "base_link";
  bool follow_robot_ = true;
  int mesh_cell_stride_ = 4;
  std::vector<std::string> map_layers_;
  std::unique_ptr<elevation::Mapper> mapper_;
  std::optional<elevation::Mapper::Output> last_;
  ros::Time last_stamp_;
  bool cloud_current_ = false, mesh_current_ = false;  ///< the latched view shows last_
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber cloud_sub_, odom_sub_;
  ros::Publisher map_pub_, trav_pub_, knowledge_pub_, cloud_pub_, mesh_pub_;
  ros::ServiceServer save_srv_, reload_srv_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
  std::size_t clouds_ = 0, faults_ = 0, reloads_ = 0, odometry_ = 0;
  double odometry_sigma_m_ = 0.0;  ///< the latest odometry's position standard deviation
  elevation::BinningStats last_stats_;
  double last_update_s_ = 0.0;
  std::string last_error_;
  std::size_t shadow_skips_ = 0;  ///< sweeps without the laser origin (no shadow bounds)
};
}  // namespace rover_turn_assist::nodes
