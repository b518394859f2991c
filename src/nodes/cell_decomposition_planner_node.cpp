#include "rover_turn_assist/nodes/cell_decomposition_planner_node.h"

#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/nodes/params.h"
#include "rover_turn_assist/ros_io/geometry.h"
#include "rover_turn_assist/ros_io/occupancy_grid.h"

namespace rover_turn_assist::nodes
{
namespace
{
std::uint8_t toSrvCode(planning::PlanError e)
{
  switch (e)
  {
    case planning::PlanError::Ok: return PlanHolonomic::Response::OK;
    case planning::PlanError::StartInvalid: return PlanHolonomic::Response::START_INVALID;
    case planning::PlanError::GoalInvalid: return PlanHolonomic::Response::GOAL_INVALID;
    case planning::PlanError::StartInObstacle: return PlanHolonomic::Response::START_IN_OBSTACLE;
    case planning::PlanError::GoalInObstacle:
    // The holonomic planner never tells unseen ground apart (its unknown cells are obstacles).
    case planning::PlanError::GoalUnknown: return PlanHolonomic::Response::GOAL_IN_OBSTACLE;
    case planning::PlanError::NoPath: return PlanHolonomic::Response::NO_PATH;
    case planning::PlanError::NoMap: return PlanHolonomic::Response::NO_MAP;
  }
  return PlanHolonomic::Response::NO_MAP;
}

geometry_msgs::Point point(double x, double y, double z = 0.0)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker lineMarker(const std::string& ns, int type, double width, float r, float g, float b)
{
  visualization_msgs::Marker m;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 1.0f;
  return m;
}
}  // namespace

PlannerNodeConfig readConfig(const ros::NodeHandle& pnh)
{
  rejectUnknownParams(
      pnh, {"radius_margin_m", "unknown_is_obstacle", "lethal_threshold", "transform_timeout_s", "base_frame"});
  PlannerNodeConfig c;
  readParam(pnh, "radius_margin_m", c.radius_margin_m);
  readParam(pnh, "unknown_is_obstacle", c.unknown_is_obstacle);
  readParam(pnh, "lethal_threshold", c.lethal_threshold);
  readParam(pnh, "transform_timeout_s", c.transform_timeout_s);
  readParam(pnh, "base_frame", c.base_frame);
  c.validate();
  return c;
}

CellDecompositionPlannerNode::CellDecompositionPlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    config_(readConfig(pnh)),
    tf_listener_(tf_buffer_)
{
  const common::VehicleGeometry geometry = vehicleFromParamServer(nh_);
  planning::PlannerConfig pc;
  // The Ackermann customiser checks the full footprint itself; the holonomic plan only has to keep
  // the rover's half width (plus the margin) from obstacles so that narrow gaps are excluded.
  pc.robot_radius_m = geometry.footprint_half_width_m + config_.radius_margin_m;
  pc.unknown_is_obstacle = config_.unknown_is_obstacle;
  pc.lethal_threshold = config_.lethal_threshold;
  planner_ = std::make_unique<planning::CellDecompositionPlanner>(pc);
  // The disc at the footprint centre pokes out of the footprint's sides by the radius margin:
  // unknown cells there are marked free too.
  map_ = std::make_unique<common::FootprintFreeGrid>(
      common::BodyRect{geometry.footprint_min_x_m, geometry.footprint_max_x_m, -geometry.footprint_half_width_m,
                       geometry.footprint_half_width_m},
      config_.radius_margin_m);

  path_pub_ = nh_.advertise<nav_msgs::Path>("holonomic_path", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("decomposition", 1, true);
  diagnostics_.setHardwareID("none");
  diagnostics_.add("planner", this, &CellDecompositionPlannerNode::diagnose);
  diagnostics_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });
  map_sub_ = nh_.subscribe("traversability", 1, &CellDecompositionPlannerNode::onMap, this);
  plan_srv_ = nh_.advertiseService("plan_holonomic", &CellDecompositionPlannerNode::onPlan, this);
  ROS_INFO("cell_decomposition_planner: robot radius %.3f m (half width %.3f + margin %.3f)", pc.robot_radius_m,
           geometry.footprint_half_width_m, config_.radius_margin_m);
}

void CellDecompositionPlannerNode::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg)
{
  try
  {
    const common::OccupancyGrid grid = ros_io::fromMsg(*msg);
    map_frame_ = grid.frame_id;
    map_->setReceived(grid);
    followRover(true);
    ++maps_accepted_;
    map_problem_.clear();
    publishMarkers(nullptr);
  }
  catch (const std::exception& e)
  {
    // A rejected map replaces the old one: planning on a stale map would be worse than refusing.
    planner_ = std::make_unique<planning::CellDecompositionPlanner>(planner_->config());
    ++maps_rejected_;
    map_problem_ = std::string("the last map on traversability was rejected: ") + e.what();
    ROS_WARN_THROTTLE(5.0, "cell_decomposition_planner: %s", map_problem_.c_str());
  }
}

void CellDecompositionPlannerNode::followRover(bool new_map)
{
  bool changed = new_map;
  try
  {
    const auto T = tf_buffer_.lookupTransform(map_frame_, config_.base_frame, ros::Time(0));
    changed |= map_->update(T.transform.translation.x, T.transform.translation.y, tf2::getYaw(T.transform.rotation));
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_THROTTLE(10.0,
                      "cell_decomposition_planner: footprint not marked free at the current pose, no %s -> %s: %s",
                      map_frame_.c_str(), config_.base_frame.c_str(), e.what());
  }
  if (!changed)
    return;
  planner_->setMap(map_->grid());
  footprint_cells_freed_ = map_->lastChanged();
}

bool CellDecompositionPlannerNode::toMapFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out,
                                              std::string& error)
{
  if (in.header.frame_id.empty() || in.header.frame_id == map_frame_)
  {
    out = in;
    return true;
  }
  try
  {
    out = tf_buffer_.transform(in, map_frame_, ros::Duration(config_.transform_timeout_s));
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    error = "cannot transform it from frame '" + in.header.frame_id + "' to the map frame '" + map_frame_ +
            "': " + e.what();
    return false;
  }
}

bool CellDecompositionPlannerNode::onPlan(PlanHolonomic::Request& req, PlanHolonomic::Response& res)
{
  try
  {
    res.paths.clear();
    if (!planner_->hasMap())
    {
      res.error_code = PlanHolonomic::Response::NO_MAP;
      res.message = "no map: " + map_problem_;
    }
    else
    {
      followRover(false);
      geometry_msgs::PoseStamped start, goal;
      std::string error;
      if (!toMapFrame(req.start, start, error))
      {
        res.error_code = PlanHolonomic::Response::START_INVALID;
        res.message = "start: " + error;
      }
      else if (!toMapFrame(req.goal, goal, error))
      {
        res.error_code = PlanHolonomic::Response::GOAL_INVALID;
        res.message = "goal: " + error;
      }
      else
      {
        const int alternatives =
            static_cast<int>(std::min<std::uint32_t>(req.alternatives, planning::MAX_ALTERNATIVES));
        const auto result = planner_->plan({start.pose.position.x, start.pose.position.y},
                                           {goal.pose.position.x, goal.pose.position.y}, alternatives);
        res.error_code = toSrvCode(result.error);
        res.message = result.message;
        if (req.alternatives > static_cast<std::uint32_t>(planning::MAX_ALTERNATIVES))
          res.message += " (alternatives capped at " + std::to_string(planning::MAX_ALTERNATIVES) + ")";
        const ros::Time now = ros::Time::now();
        for (const auto& hp : result.paths)
        {
          nav_msgs::Path path;
          path.header.frame_id = map_frame_;
          path.header.stamp = now;
          for (std::size_t i = 0; i < hp.waypoints.size(); ++i)
          {
            geometry_msgs::PoseStamped pose;
            pose.header = path.header;
            pose.pose.position = point(hp.waypoints[i].x_m, hp.waypoints[i].y_m);
            if (i + 1 < hp.waypoints.size())
            {
              // Heading of each waypoint: the direction of the next leg (what the customiser aligns to).
              pose.pose.orientation = ros_io::yawToQuaternionMsg(std::atan2(
                  hp.waypoints[i + 1].y_m - hp.waypoints[i].y_m, hp.waypoints[i + 1].x_m - hp.waypoints[i].x_m));
            }
            else
              pose.pose.orientation = goal.pose.orientation;
            path.poses.push_back(pose);
          }
          res.paths.push_back(path);
        }
        if (!res.paths.empty())
        {
          path_pub_.publish(res.paths.front());
          publishMarkers(&result.paths.front());
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    ++callback_errors_;
    res.paths.clear();
    res.error_code = PlanHolonomic::Response::NO_PATH;
    res.message = std::string("internal error while planning: ") + e.what();
    ROS_ERROR_THROTTLE(5.0, "cell_decomposition_planner: %s", res.message.c_str());
  }
  if (res.error_code == PlanHolonomic::Response::OK)
    ++plans_ok_;
  else
  {
    ++plans_failed_;
    ROS_WARN_THROTTLE(1.0, "cell_decomposition_planner: plan failed: %s", res.message.c_str());
  }
  return true;
}

void CellDecompositionPlannerNode::publishMarkers(const planning::HolonomicPath* path)
{
  const ros::Time now = ros::Time::now();
  if (path == nullptr)
  {
    // New map: rebuild the cell outlines and the roadmap (cell centres to shared-boundary midpoints).
    decomposition_markers_.markers.clear();
    auto cells = lineMarker("cells", visualization_msgs::Marker::LINE_LIST, 0.01, 0.2f, 0.6f, 1.0f);
    auto graph = lineMarker("graph", visualization_msgs::Marker::LINE_LIST, 0.01, 1.0f, 0.6f, 0.0f);
    const auto& g = planner_->configurationSpace();
    for (const auto& c : planner_->cells())
    {
      const double x0 = g.origin_x_m + c.min_cx * g.resolution_m, x1 = g.origin_x_m + (c.max_cx + 1) * g.resolution_m;
      const double y0 = g.origin_y_m + c.min_cy * g.resolution_m, y1 = g.origin_y_m + (c.max_cy + 1) * g.resolution_m;
      for (const auto& [a, b] : {std::pair{point(x0, y0), point(x1, y0)},
                                 {point(x1, y0), point(x1, y1)},
                                 {point(x1, y1), point(x0, y1)},
                                 {point(x0, y1), point(x0, y0)}})
      {
        cells.points.push_back(a);
        cells.points.push_back(b);
      }
    }
    for (const auto& p : planner_->portals())
    {
      const auto m = p.midpoint();
      for (const int c : {p.below, p.above})
      {
        const auto centre = planner_->cellCentre(c);
        graph.points.push_back(point(centre.x_m, centre.y_m, 0.01));
        graph.points.push_back(point(m.x_m, m.y_m, 0.01));
      }
    }
    decomposition_markers_.markers = {cells, graph};
  }
  auto chosen = lineMarker("path", visualization_msgs::Marker::LINE_STRIP, 0.04, 0.1f, 0.9f, 0.1f);
  if (path != nullptr)
    for (const auto& w : path->waypoints)
      chosen.points.push_back(point(w.x_m, w.y_m, 0.02));
  else
    chosen.action = visualization_msgs::Marker::DELETE;
  visualization_msgs::MarkerArray out = decomposition_markers_;
  out.markers.push_back(chosen);
  for (auto& m : out.markers)
  {
    m.header.frame_id = map_frame_;
    m.header.stamp = now;
  }
  marker_pub_.publish(out);
}

void CellDecompositionPlannerNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  if (planner_->hasMap())
    status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   "map with " + std::to_string(planner_->cells().size()) + " cells");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no map: " + map_problem_);
  status.add("robot radius [m]", planner_->config().robot_radius_m);
  status.add("maps accepted", maps_accepted_);
  status.add("maps rejected", maps_rejected_);
  status.add("plans ok", plans_ok_);
  status.add("plans failed", plans_failed_);
  status.add("internal errors", callback_errors_);
  status.add("footprint cells marked free", footprint_cells_freed_);
}
}  // namespace rover_turn_assist::nodes
