#pragma once
/// @file ackermann_path_customiser_node: turns holonomic paths into Ackermann maneuvers and shows
/// them to the operator (topics, services and parameters in docs/maneuvers.md).
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/Marker.h>

#include <memory>
#include <optional>
#include <string>

#include "rover_turn_assist/CustomiserConfig.h"
#include "rover_turn_assist/Maneuver.h"
#include "rover_turn_assist/ManeuverRefusal.h"
#include "rover_turn_assist/PlanManeuver.h"
#include "rover_turn_assist/common/footprint_free_grid.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/maneuver_planner.h"
#include "rover_turn_assist/maneuvers/customiser_config.h"

namespace rover_turn_assist::nodes
{
using maneuvers::CustomiserNodeConfig;

class AckermannPathCustomiserNode
{
public:
  /// Reads and validates every parameter before subscribing.
  /// @param[in] nh   topics and services (relative names), `robot_description`
  /// @param[in] pnh  private parameters
  /// @throw ConfigError naming the bad parameter (or the unreadable robot_description)
  AckermannPathCustomiserNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  AckermannPathCustomiserNode(const AckermannPathCustomiserNode&) = delete;
  AckermannPathCustomiserNode& operator=(const AckermannPathCustomiserNode&) = delete;

private:
  struct Outcome
  {
    uint8_t error_code = PlanManeuver::Response::NO_PATH;
    std::string message;
    std::string holonomic_failure;  ///< why plan_holonomic gave no path (empty: it gave some or was not asked)
    std::optional<maneuvers::PlanError> planner_error;  ///< set when the maneuver planner ran
    Maneuver maneuver;
  };

  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  /// Withdraw the preview, plan with ~default_method, answer with a preview or a refusal.
  void planGoal(const geometry_msgs::PoseStamped& goal);
  /// dynamic_reconfigure (cfg/Customiser.cfg): validated as at start-up; a change re-plans the
  /// last topic goal, a refused one sets config back to the values in force.
  void onReconfigure(CustomiserConfig& config, uint32_t level);
  bool onPlanManeuver(PlanManeuver::Request& req, PlanManeuver::Response& res);
  /// Plan in the grid's frame and publish the preview; never throws.
  Outcome planAndPublish(const std::optional<geometry_msgs::PoseStamped>& start, const geometry_msgs::PoseStamped& goal,
                         const std::string& method_name);
  Outcome plan(const std::optional<geometry_msgs::PoseStamped>& start, const geometry_msgs::PoseStamped& goal,
               const std::string& method_name);
  std::vector<maneuvers::Waypoints> holonomicPaths(const maneuvers::Pose2& start, const maneuvers::Pose2& goal,
                                                   std::string& failure);
  void publish(const Maneuver& maneuver, const maneuvers::Path& path);
  /// A new goal: the previous preview's path and markers go, a "planning" note marks the goal.
  void withdrawPreview(const geometry_msgs::PoseStamped& goal);
  /// maneuver_refusal and the red marker at the goal with the reason.
  void publishRefusal(const geometry_msgs::PoseStamped& goal, const Outcome& outcome, double planning_time_s);
  /// Header for markers at the goal: its frame (the grid's for a goal without one), stamp 0.
  std_msgs::Header goalHeader(const geometry_msgs::PoseStamped& goal) const;
  /// A text above the goal (namespace goal_note).
  visualization_msgs::Marker goalText(const geometry_msgs::PoseStamped& goal, const std::string& text, float r, float g,
                                      float b) const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  /// The footprint at the rover's pose (grid frame) is free: mark it, and give the planner the
  /// marked grid if that changed it (a new grid is marked at the last pose when it arrives).
  void followRover(const maneuvers::Pose2& pose);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string base_frame_;
  std::string default_method_;
  int alternatives_ = 3;
  double tf_timeout_s_ = 0.5;
  double holonomic_timeout_s_ = 5.0;
  double marker_step_m_ = 1.0;
  common::VehicleGeometry geometry_;
  maneuvers::VehicleLimits limits_;
  maneuvers::ManeuverPlannerConfig planner_config_;
  std::unique_ptr<maneuvers::ManeuverPlanner> planner_;
  std::unique_ptr<common::FootprintFreeGrid> grid_;
  int footprint_cells_freed_ = 0;  ///< by the latest marking at the rover's pose
  std::string grid_frame_;
  uint32_t next_id_ = 1;
  unsigned failures_ = 0;  ///< requests without a maneuver (bad input, no path, internal errors)
  unsigned bad_grids_ = 0;
  std::optional<geometry_msgs::PoseStamped> pending_goal_;  ///< a topic goal that came before any map
  std::optional<geometry_msgs::PoseStamped> last_goal_;     ///< the latest topic goal (re-planned on reconfigure)
  std::string last_error_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber grid_sub_;
  ros::Subscriber goal_sub_;
  ros::Publisher preview_pub_;
  ros::Publisher path_pub_;
  ros::Publisher markers_pub_;
  ros::Publisher refusal_pub_;
  ros::ServiceServer plan_srv_;
  ros::ServiceClient holonomic_client_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<CustomiserConfig>> reconfigure_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
};
}  // namespace rover_turn_assist::nodes
