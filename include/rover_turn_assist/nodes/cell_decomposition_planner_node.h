#pragma once
/// @file ROS layer of the cell decomposition planner (docs/planning.md has the node reference).
#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <string>

#include "rover_turn_assist/PlanHolonomic.h"
#include "rover_turn_assist/common/footprint_free_grid.h"
#include "rover_turn_assist/planning/cell_decomposition_planner.h"
#include "rover_turn_assist/planning/planner_node_config.h"

namespace rover_turn_assist::nodes
{
using planning::PlannerNodeConfig;

/// Read and validate the private parameters; unknown private keys are rejected.
/// @throw ConfigError naming the key.
PlannerNodeConfig readConfig(const ros::NodeHandle& pnh);

/// Subscribes `traversability`, serves `plan_holonomic`, publishes `holonomic_path` and `decomposition`.
class CellDecompositionPlannerNode
{
public:
  /// Validates the parameters and `robot_description` before subscribing.
  /// @param nh topics and `robot_description` (relative), @param pnh private parameters.
  /// @throw ConfigError on a bad parameter or a missing/invalid robot_description.
  CellDecompositionPlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  CellDecompositionPlannerNode(const CellDecompositionPlannerNode&) = delete;
  CellDecompositionPlannerNode& operator=(const CellDecompositionPlannerNode&) = delete;

  /// Robot radius used for the configuration space [m].
  double robotRadiusM() const { return planner_->config().robot_radius_m; }

private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  bool onPlan(PlanHolonomic::Request& req, PlanHolonomic::Response& res);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  void publishMarkers(const planning::HolonomicPath* path);
  bool toMapFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out, std::string& error);
  /// Mark the footprint free at the rover's latest pose (tf) and rebuild the decomposition if that
  /// or a new map changed the grid; without a pose the footprint stays where it was last marked.
  void followRover(bool new_map);

  ros::NodeHandle nh_, pnh_;
  PlannerNodeConfig config_;
  std::unique_ptr<planning::CellDecompositionPlanner> planner_;
  std::unique_ptr<common::FootprintFreeGrid> map_;
  std::string map_frame_;
  std::string map_problem_ = "nothing received on traversability yet";
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber map_sub_;
  ros::ServiceServer plan_srv_;
  ros::Publisher path_pub_, marker_pub_;
  visualization_msgs::MarkerArray decomposition_markers_;  // cells and graph of the current map
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
  int footprint_cells_freed_ = 0;  ///< by the latest marking at the rover's pose
  unsigned maps_accepted_ = 0, maps_rejected_ = 0, plans_ok_ = 0, plans_failed_ = 0, callback_errors_ = 0;
};
}  // namespace rover_turn_assist::nodes
