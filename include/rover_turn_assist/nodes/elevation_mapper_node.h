#pragma once
/// @file elevation_mapper_node: sweep clouds -> elevation map, traversability grid, 3-D view.
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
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
#include "rover_turn_assist/ElevationMapperConfig.h"
#include "rover_turn_assist/SaveMap.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/elevation/mapper.h"
#include "rover_turn_assist/elevation/mapper_node_config.h"

namespace rover_turn_assist::nodes
{
using elevation::ElevationMapperNodeConfig;

/// Subscribes `sweep_cloud` and `odom` (ages the fused map, marks the driven path); publishes `elevation_map`, `traversability` (latched),
/// `elevation_cloud`, `elevation_mesh`; services `save_map`, `~reload_config`; dynamic_reconfigure
/// (cfg/ElevationMapper.cfg). Parameters: docs/elevation.md. Single-threaded: every callback
/// runs on the global queue.
class ElevationMapperNode
{
public:
  /// Reads and validates every parameter before subscribing. @throw ConfigError
  ElevationMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  struct Settings
  {
    elevation::ParamMap params;  ///< the elevation_mapper keys set on the parameter server
    elevation::MapperConfig mapper;
    std::vector<elevation::FilterSpec> filters;
  };
  /// Filter chain and thresholds from the parameter server. @throw ConfigError
  Settings readSettings() const;
  /// Swap in new settings and re-publish the last sweep's map under them (reload_config and
  /// dynamic_reconfigure). @throw ConfigError or DataError, with the previous settings in force.
  void applySettings(Settings s);
  /// dynamic_reconfigure: the changed values on top of the settings in force; a refused change
  /// sets config back to the values in force.
  void onReconfigure(ElevationMapperConfig& config, uint32_t level);
  /// dynamic_reconfigure shows the settings in force (after reload_config): the filter
  /// parameters are mirrored onto the parameter server, where the thresholds are already.
  void mirrorFilterParams();
  void showSettings();
  void publishOutput(elevation::Mapper::Output out, const ros::Time& stamp);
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
  Settings settings_;
  std::optional<elevation::Mapper::Output> last_;
  ros::Time last_stamp_;
  /// Where the rover and the laser stood for the last sweep: a re-run places the assumed-free
  /// areas and casts the shadows from there again.
  std::optional<elevation::RobotPose> last_robot_;
  std::optional<Eigen::Vector3d> last_laser_;
  bool cloud_current_ = false, mesh_current_ = false;  ///< the latched view shows last_
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;         ///< sized by ~tf_cache_time_s, hence made after readConfig
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber cloud_sub_, odom_sub_;
  ros::Publisher map_pub_, trav_pub_, knowledge_pub_, cloud_pub_, mesh_pub_;
  ros::ServiceServer save_srv_, reload_srv_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ElevationMapperConfig>> reconfigure_;
  std::optional<ElevationMapperConfig> reconfigured_;  ///< the values in force (after the first callback)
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
