#include "rover_turn_assist/nodes/ackermann_path_customiser_node.h"

#include <geometry_msgs/Point.h>
#include <nav_msgs/Path.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/bind/bind.hpp>
#include <cmath>
#include <sstream>

#include "rover_turn_assist/PlanHolonomic.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/maneuvers/refusal.h"
#include "rover_turn_assist/nodes/params.h"
#include "rover_turn_assist/ros_io/geometry.h"
#include "rover_turn_assist/ros_io/maneuver_path.h"
#include "rover_turn_assist/ros_io/occupancy_grid.h"

namespace rover_turn_assist::nodes
{
namespace
{
namespace mv = maneuvers;
using Response = PlanManeuver::Response;

uint8_t toSrvCode(mv::PlanError e)
{
  switch (e)
  {
    case mv::PlanError::Ok: return Response::OK;
    case mv::PlanError::StartInvalid: return Response::START_INVALID;
    case mv::PlanError::GoalInvalid: return Response::GOAL_INVALID;
    case mv::PlanError::StartInObstacle: return Response::START_IN_OBSTACLE;
    case mv::PlanError::GoalInObstacle: return Response::GOAL_IN_OBSTACLE;
    case mv::PlanError::GoalUnknown: return Response::GOAL_UNKNOWN;
    case mv::PlanError::NoPath: return Response::NO_PATH;
    case mv::PlanError::NoMap: return Response::NO_MAP;
  }
  return Response::NO_PATH;
}

const char* codeName(uint8_t code)
{
  switch (code)
  {
    case Response::OK: return "OK";
    case Response::START_INVALID: return "START_INVALID";
    case Response::GOAL_INVALID: return "GOAL_INVALID";
    case Response::START_IN_OBSTACLE: return "START_IN_OBSTACLE";
    case Response::GOAL_IN_OBSTACLE: return "GOAL_IN_OBSTACLE";
    case Response::NO_PATH: return "NO_PATH";
    case Response::NO_MAP: return "NO_MAP";
    case Response::UNKNOWN_METHOD: return "UNKNOWN_METHOD";
    case Response::NO_POSE: return "NO_POSE";
    case Response::GOAL_UNKNOWN: return "GOAL_UNKNOWN";
    default: return "UNKNOWN";
  }
}

uint8_t refusedByCode(mv::RefusedBy part)
{
  switch (part)
  {
    case mv::RefusedBy::Input: return ManeuverRefusal::INPUT;
    case mv::RefusedBy::HolonomicPlanner: return ManeuverRefusal::HOLONOMIC_PLANNER;
    case mv::RefusedBy::GoalFootprint: return ManeuverRefusal::GOAL_FOOTPRINT;
    case mv::RefusedBy::StartFootprint: return ManeuverRefusal::START_FOOTPRINT;
    case mv::RefusedBy::Customiser: return ManeuverRefusal::CUSTOMISER;
  }
  return ManeuverRefusal::INPUT;
}

geometry_msgs::Pose toPoseMsg(const mv::Pose2& p)
{
  geometry_msgs::Pose m;
  m.position.x = p.x_m;
  m.position.y = p.y_m;
  m.orientation = ros_io::yawToQuaternionMsg(p.yaw_rad);
  return m;
}

geometry_msgs::PoseStamped toPoseStamped(const mv::Pose2& p, const std::string& frame)
{
  geometry_msgs::PoseStamped m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time::now();
  m.pose = toPoseMsg(p);
  return m;
}

geometry_msgs::Point point(double x, double y)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  return p;
}

/// DELETEALL in the frame of the markers that follow (rviz drops a marker without a frame).
visualization_msgs::Marker deleteAll(const std::string& frame)
{
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.action = visualization_msgs::Marker::DELETEALL;
  return m;
}

/// scale.x = width (lines), or the diameter of every sphere (sphere lists).
visualization_msgs::Marker marker(const std_msgs::Header& header, const std::string& ns, int type, double width,
                                  float r, float g, float b, float a)
{
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  if (type == visualization_msgs::Marker::SPHERE_LIST)
    m.scale.y = m.scale.z = width;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
  return m;
}

/// The rover's rectangle at a pose as four lines of a LINE_LIST.
void addFootprint(visualization_msgs::Marker& m, const mv::VehicleModel& v, const mv::Pose2& pose)
{
  const double c = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad), hw = v.footprint_half_width_m;
  const double lx[4] = {v.footprint_min_x_m, v.footprint_max_x_m, v.footprint_max_x_m, v.footprint_min_x_m};
  const double ly[4] = {-hw, -hw, hw, hw};
  for (int i = 0; i < 4; ++i)
    for (int j : {i, (i + 1) % 4})
      m.points.push_back(point(pose.x_m + lx[j] * c - ly[j] * sn, pose.y_m + lx[j] * sn + ly[j] * c));
}
}  // namespace

namespace
{
CustomiserNodeConfig readConfig(const ros::NodeHandle& pnh)
{
  rejectUnknownParams(pnh, {"maneuver_speed_mps", "cusp_penalty_m", "clearance_margin_m", "lethal_threshold",
                            "unknown_is_obstacle", "max_turn_pieces", "max_subdivision_depth", "base_frame",
                            "default_method", "alternatives", "tf_timeout_s", "holonomic_timeout_s", "marker_step_m"});
  CustomiserNodeConfig c;
  readParam(pnh, "maneuver_speed_mps", c.limits.maneuver_speed_mps);
  readParam(pnh, "cusp_penalty_m", c.limits.cusp_penalty_m);
  readParam(pnh, "clearance_margin_m", c.limits.clearance_margin_m);
  readParam(pnh, "lethal_threshold", c.planner.checker.lethal_threshold);
  readParam(pnh, "unknown_is_obstacle", c.planner.checker.unknown_is_obstacle);
  readParam(pnh, "max_turn_pieces", c.planner.max_turn_pieces);
  readParam(pnh, "max_subdivision_depth", c.planner.max_subdivision_depth);
  readParam(pnh, "base_frame", c.base_frame);
  readParam(pnh, "default_method", c.default_method);
  readParam(pnh, "alternatives", c.alternatives);
  readParam(pnh, "tf_timeout_s", c.tf_timeout_s);
  readParam(pnh, "holonomic_timeout_s", c.holonomic_timeout_s);
  readParam(pnh, "marker_step_m", c.marker_step_m);
  c.validate();
  return c;
}
}  // namespace

AckermannPathCustomiserNode::AckermannPathCustomiserNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    tf_listener_(tf_buffer_)
{
  const CustomiserNodeConfig config = readConfig(pnh_);
  limits_ = config.limits;
  planner_config_ = config.planner;
  base_frame_ = config.base_frame;
  default_method_ = config.default_method;
  alternatives_ = config.alternatives;
  tf_timeout_s_ = config.tf_timeout_s;
  holonomic_timeout_s_ = config.holonomic_timeout_s;
  marker_step_m_ = config.marker_step_m;

  geometry_ = vehicleFromParamServer(nh_);
  const mv::VehicleModel vehicle = mv::makeVehicleModel(geometry_, limits_);
  planner_ = std::make_unique<mv::ManeuverPlanner>(vehicle, planner_config_);
  grid_ = std::make_unique<common::FootprintFreeGrid>(
      common::BodyRect{vehicle.footprint_min_x_m, vehicle.footprint_max_x_m, -vehicle.footprint_half_width_m,
                       vehicle.footprint_half_width_m},
      0.0);

  preview_pub_ = nh_.advertise<Maneuver>("maneuver_preview", 1, true);
  path_pub_ = nh_.advertise<nav_msgs::Path>("ackermann_path", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("maneuver_markers", 1, true);
  refusal_pub_ = nh_.advertise<ManeuverRefusal>("maneuver_refusal", 1, true);
  holonomic_client_ = nh_.serviceClient<PlanHolonomic>("plan_holonomic");
  grid_sub_ = nh_.subscribe("traversability", 1, &AckermannPathCustomiserNode::onGrid, this);
  goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &AckermannPathCustomiserNode::onGoal, this);
  plan_srv_ = nh_.advertiseService("plan_maneuver", &AckermannPathCustomiserNode::onPlanManeuver, this);
  // The server starts from the values in force (set here when they came from the defaults).
  pnh_.setParam("default_method", default_method_);
  pnh_.setParam("cusp_penalty_m", limits_.cusp_penalty_m);
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<CustomiserConfig>>(reconfigure_mutex_, pnh_);
  reconfigure_->setCallback(
      boost::bind(&AckermannPathCustomiserNode::onReconfigure, this, boost::placeholders::_1, boost::placeholders::_2));
  diagnostics_.setHardwareID("none");
  diagnostics_.add("planning", this, &AckermannPathCustomiserNode::diagnose);
  diagnostics_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });
}

void AckermannPathCustomiserNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  if (!planner_->hasMap())
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no traversability grid yet");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "ready");
  status.add("maneuvers planned", next_id_ - 1);
  status.add("requests without a maneuver", failures_);
  status.add("grids rejected", bad_grids_);
  status.add("last error", last_error_);
  status.add("footprint cells marked free", footprint_cells_freed_);
}

void AckermannPathCustomiserNode::followRover(const mv::Pose2& pose)
{
  if (grid_->update(pose.x_m, pose.y_m, pose.yaw_rad))
  {
    planner_->setMap(grid_->grid());
    footprint_cells_freed_ = grid_->lastChanged();
  }
}

void AckermannPathCustomiserNode::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg)
{
  try
  {
    const common::OccupancyGrid grid = ros_io::fromMsg(*msg);
    grid_->setReceived(grid);
    planner_->setMap(grid_->grid());
    grid_frame_ = grid.frame_id;
  }
  catch (const std::exception& e)
  {
    ++bad_grids_;
    ROS_ERROR_THROTTLE(10.0, "traversability: %s; grid ignored", e.what());
    return;
  }
  // A goal sent as soon as the first map appeared can overtake that (much larger) map.
  if (pending_goal_)
  {
    const auto goal = *pending_goal_;
    pending_goal_.reset();
    ROS_INFO("planning the goal that arrived before the first map");
    onGoal(boost::make_shared<geometry_msgs::PoseStamped>(goal));
  }
}

void AckermannPathCustomiserNode::onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg)
{
  last_goal_ = *msg;
  planGoal(*msg);
}

void AckermannPathCustomiserNode::planGoal(const geometry_msgs::PoseStamped& goal)
{
  const ros::WallTime arrived = ros::WallTime::now();
  withdrawPreview(goal);
  const Outcome o = planAndPublish(std::nullopt, goal, default_method_);
  if (o.error_code == Response::NO_MAP)
  {
    pending_goal_ = goal;
    ROS_WARN("goal before the first traversability map: planned when the map arrives");
    return;
  }
  if (o.error_code == Response::OK)
  {
    ROS_INFO("maneuver %u (%s): %s", o.maneuver.id, o.maneuver.method.c_str(), o.message.c_str());
    return;
  }
  ROS_WARN_THROTTLE(1.0, "no maneuver to the goal: %s", o.message.c_str());
  try
  {
    publishRefusal(goal, o, (ros::WallTime::now() - arrived).toSec());
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_THROTTLE(1.0, "maneuver_refusal not published: %s", e.what());
  }
}

void AckermannPathCustomiserNode::onReconfigure(CustomiserConfig& config, uint32_t)
{
  if (config.default_method == default_method_ && config.cusp_penalty_m == limits_.cusp_penalty_m)
    return;  // setCallback's call with the values in force, or nothing changed
  try
  {
    mv::Method unused;
    if (!mv::parseMethod(config.default_method, unused))
      throw ConfigError("default_method '" + config.default_method + "' is not a method");
    if (config.cusp_penalty_m != limits_.cusp_penalty_m)
    {
      mv::VehicleLimits limits = limits_;
      limits.cusp_penalty_m = config.cusp_penalty_m;
      auto planner = std::make_unique<mv::ManeuverPlanner>(mv::makeVehicleModel(geometry_, limits), planner_config_);
      if (planner_->hasMap())
        planner->setMap(grid_->grid());
      planner_ = std::move(planner);
      limits_ = limits;
    }
    default_method_ = config.default_method;
  }
  catch (const std::exception& e)
  {
    config.default_method = default_method_;
    config.cusp_penalty_m = limits_.cusp_penalty_m;
    last_error_ = std::string("reconfigure refused, previous configuration kept: ") + e.what();
    ROS_ERROR("%s", last_error_.c_str());  // not throttled: one line for every refused request
    return;
  }
  ROS_INFO("reconfigured: default_method %s, cusp_penalty_m %g%s", default_method_.c_str(), limits_.cusp_penalty_m,
           last_goal_ ? "; re-planning the last goal" : "");
  if (last_goal_)
    planGoal(*last_goal_);
}

bool AckermannPathCustomiserNode::onPlanManeuver(PlanManeuver::Request& req, PlanManeuver::Response& res)
{
  const Outcome o = planAndPublish(req.use_start ? std::optional(req.start) : std::nullopt, req.goal, req.method);
  res.error_code = o.error_code;
  res.message = o.message;
  res.maneuver = o.maneuver;
  return true;
}

AckermannPathCustomiserNode::Outcome AckermannPathCustomiserNode::planAndPublish(
    const std::optional<geometry_msgs::PoseStamped>& start, const geometry_msgs::PoseStamped& goal,
    const std::string& method_name)
{
  try
  {
    Outcome o = plan(start, goal, method_name);
    if (o.error_code != Response::OK)
    {
      ++failures_;
      last_error_ = o.message;
    }
    return o;
  }
  catch (const std::exception& e)
  {
    ++failures_;
    Outcome o;
    o.message = std::string("internal error: ") + e.what();
    last_error_ = o.message;
    ROS_ERROR_THROTTLE(1.0, "%s", o.message.c_str());
    return o;
  }
}

AckermannPathCustomiserNode::Outcome AckermannPathCustomiserNode::plan(
    const std::optional<geometry_msgs::PoseStamped>& start_msg, const geometry_msgs::PoseStamped& goal_msg,
    const std::string& method_name)
{
  Outcome o;
  mv::Method method;
  if (!mv::parseMethod(method_name, method))
  {
    o.error_code = Response::UNKNOWN_METHOD;
    o.message = "unknown method '" + method_name + "'";
    return o;
  }
  if (!planner_->hasMap())
  {
    o.error_code = Response::NO_MAP;
    o.message = "no traversability grid received yet";
    return o;
  }
  const ros::Duration timeout(tf_timeout_s_);
  // Plan in the grid's frame: poses given in another frame are transformed into it.
  auto toGrid = [&](const geometry_msgs::PoseStamped& p, uint8_t code, const char* what, mv::Pose2& out) {
    const auto& q = p.pose.orientation;
    const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (!std::isfinite(p.pose.position.x) || !std::isfinite(p.pose.position.y) || !std::isfinite(norm) || norm < 1e-6)
    {
      o.error_code = code;
      o.message = std::string(what) + " pose is not finite or has no valid orientation";
      return false;
    }
    geometry_msgs::PoseStamped in = p, t;
    if (in.header.frame_id.empty())
      in.header.frame_id = grid_frame_;
    in.header.stamp = ros::Time(0);  // latest transform: goals are static in the planning frame
    try
    {
      t = tf_buffer_.transform(in, grid_frame_, timeout);
    }
    catch (const tf2::TransformException& e)
    {
      o.error_code = code;
      o.message = std::string(what) + " pose: cannot transform from '" + in.header.frame_id + "' to '" + grid_frame_ +
                  "': " + e.what();
      return false;
    }
    out = {t.pose.position.x, t.pose.position.y, tf2::getYaw(t.pose.orientation)};
    return true;
  };
  mv::Pose2 start, goal;
  std::string pose_error;
  try
  {
    // Where the rover stands now: its footprint there is free whatever the age of the grid.
    // A given start does not wait for the pose.
    const auto T =
        tf_buffer_.lookupTransform(grid_frame_, base_frame_, ros::Time(0), start_msg ? ros::Duration(0) : timeout);
    start = {T.transform.translation.x, T.transform.translation.y, tf2::getYaw(T.transform.rotation)};
    followRover(start);
  }
  catch (const tf2::TransformException& e)
  {
    pose_error = "no current pose (" + grid_frame_ + " -> " + base_frame_ + "): " + e.what();
  }
  if (start_msg)
  {
    if (!toGrid(*start_msg, Response::START_INVALID, "start", start))
      return o;
  }
  else if (!pose_error.empty())
  {
    o.error_code = Response::NO_POSE;
    o.message = pose_error;
    return o;
  }
  if (!toGrid(goal_msg, Response::GOAL_INVALID, "goal", goal))
    return o;

  const bool uses_waypoints = method != mv::Method::Turn && method != mv::Method::Shift;
  const auto paths = uses_waypoints ? holonomicPaths(start, goal, o.holonomic_failure) : std::vector<mv::Waypoints>{};
  const mv::ManeuverResult r = planner_->plan(method, start, goal, paths);
  o.planner_error = r.error;
  o.error_code = toSrvCode(r.error);
  o.message = r.message + (o.holonomic_failure.empty() ? "" : " (" + o.holonomic_failure + ")");

  Maneuver& m = o.maneuver;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = grid_frame_;
  m.method = mv::toString(r.method);
  m.start = ros_io::toPose2DMsg(start);
  m.goal = ros_io::toPose2DMsg(goal);
  m.metrics.planning_time_s = r.metrics.planning_time_s;
  if (r.error != mv::PlanError::Ok)
    return o;
  m.id = next_id_++;
  for (const auto& s : r.path.segments)
    m.segments.push_back(ros_io::toMsg(s));
  m.metrics.length_m = r.metrics.length_m;
  m.metrics.cusps = static_cast<uint32_t>(r.metrics.cusps);
  m.metrics.max_curvature_1pm = r.metrics.max_curvature_1pm;
  m.metrics.min_clearance_m = r.metrics.min_clearance_m;
  m.metrics.duration_s = r.metrics.duration_s;
  publish(m, r.path);
  return o;
}

std::vector<maneuvers::Waypoints> AckermannPathCustomiserNode::holonomicPaths(const mv::Pose2& start,
                                                                              const mv::Pose2& goal,
                                                                              std::string& failure)
{
  std::vector<mv::Waypoints> out;
  PlanHolonomic srv;
  // The planner's disc stands for the rover's body: plan between the footprint centres.
  const auto& v = planner_->vehicle();
  const mv::Point2 hs = mv::holonomicPoint(v, start), hg = mv::holonomicPoint(v, goal);
  srv.request.start = toPoseStamped({hs.x_m, hs.y_m, start.yaw_rad}, grid_frame_);
  srv.request.goal = toPoseStamped({hg.x_m, hg.y_m, goal.yaw_rad}, grid_frame_);
  srv.request.alternatives = static_cast<uint32_t>(alternatives_);
  // Without a holonomic planner the direct methods (reeds_shepp) still work.
  if (!holonomic_client_.waitForExistence(ros::Duration(holonomic_timeout_s_)) || !holonomic_client_.call(srv))
  {
    failure = "plan_holonomic unavailable";
    return out;
  }
  // The planner may receive the same new map a moment after this node did.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(holonomic_timeout_s_);
  while (srv.response.error_code == PlanHolonomic::Response::NO_MAP && ros::WallTime::now() < give_up)
  {
    ros::WallDuration(0.1).sleep();
    if (!holonomic_client_.call(srv))
      break;
  }
  if (srv.response.error_code != PlanHolonomic::Response::OK)
  {
    failure = "plan_holonomic: " + srv.response.message;
    return out;
  }
  for (const auto& path : srv.response.paths)
  {
    mv::Waypoints w;
    for (const auto& p : path.poses)
      w.push_back({p.pose.position.x, p.pose.position.y});
    if (w.size() >= 2)
      out.push_back(mv::toBaseLinkWaypoints(w, start, goal));
  }
  return out;
}

void AckermannPathCustomiserNode::publish(const Maneuver& maneuver, const mv::Path& path)
{
  preview_pub_.publish(maneuver);

  nav_msgs::Path nav;
  nav.header = maneuver.header;
  for (const auto& s : mv::samplePath(path, 0.02))
  {
    geometry_msgs::PoseStamped p;
    p.header = maneuver.header;
    p.pose = toPoseMsg(s.pose);
    nav.poses.push_back(p);
  }
  path_pub_.publish(nav);

  // The operator must still see the map: the path as a line coloured by direction, a faint
  // footprint every ~marker_step_m, and outlines only where the rover's pose matters (cusps, goal).
  visualization_msgs::MarkerArray markers;
  markers.markers.push_back(deleteAll(maneuver.header.frame_id));
  // The "planning ..." note by name too: it must not outlive the answer even where a viewer
  // handles the DELETEALL late.
  auto planning_note =
      marker(maneuver.header, "goal_note", visualization_msgs::Marker::TEXT_VIEW_FACING, 0.0, 0.0f, 0.0f, 0.0f, 0.0f);
  planning_note.action = visualization_msgs::Marker::DELETE;
  markers.markers.push_back(planning_note);
  auto line = [&](const std::string& ns, double width, float r, float g, float b, float a) {
    return marker(maneuver.header, ns, visualization_msgs::Marker::LINE_LIST, width, r, g, b, a);
  };
  auto forward = line("path_forward", 0.02, 0.1f, 0.8f, 0.1f, 1.0f);
  auto reverse = line("path_reverse", 0.02, 0.9f, 0.1f, 0.1f, 1.0f);
  auto sparse = line("footprints", 0.006, 0.8f, 0.8f, 0.8f, 0.5f);
  auto at_cusps = line("footprint_cusps", 0.015, 1.0f, 0.2f, 1.0f, 1.0f);
  auto at_goal = line("footprint_goal", 0.03, 1.0f, 0.85f, 0.1f, 1.0f);
  const auto samples = mv::samplePath(path, 0.05);
  for (std::size_t i = 1; i < samples.size(); ++i)
  {
    auto& m = samples[i].direction > 0 ? forward : reverse;
    m.points.push_back(point(samples[i - 1].pose.x_m, samples[i - 1].pose.y_m));
    m.points.push_back(point(samples[i].pose.x_m, samples[i].pose.y_m));
  }
  const auto& v = planner_->vehicle();
  for (const auto& s : mv::samplePath(path, marker_step_m_))
    addFootprint(sparse, v, s.pose);
  auto cusps = marker(maneuver.header, "cusps", visualization_msgs::Marker::SPHERE_LIST, 0.08, 1.0f, 0.2f, 1.0f, 1.0f);
  for (std::size_t i = 1; i < path.segments.size(); ++i)
    if (path.segments[i].direction != path.segments[i - 1].direction)
    {
      cusps.points.push_back(point(path.segments[i].start.x_m, path.segments[i].start.y_m));
      addFootprint(at_cusps, v, path.segments[i].start);
    }
  addFootprint(at_goal, v, ros_io::toPose2(maneuver.goal));
  auto text =
      marker(maneuver.header, "summary", visualization_msgs::Marker::TEXT_VIEW_FACING, 0.15, 1.0f, 1.0f, 1.0f, 1.0f);
  text.pose.position.x = maneuver.goal.x;
  text.pose.position.y = maneuver.goal.y;
  text.scale.z = 0.15;
  text.pose.position.z = 0.5;
  std::ostringstream label;
  label.precision(3);
  label << maneuver.method << ": " << maneuver.metrics.length_m << " m, " << maneuver.metrics.cusps << " cusps";
  text.text = label.str();
  for (auto* m : {&forward, &reverse, &sparse, &at_cusps, &cusps, &at_goal})
    if (!m->points.empty())
      markers.markers.push_back(*m);
  markers.markers.push_back(text);
  markers_pub_.publish(markers);
}

void AckermannPathCustomiserNode::withdrawPreview(const geometry_msgs::PoseStamped& goal)
{
  nav_msgs::Path empty;
  empty.header.frame_id = grid_frame_.empty() ? goal.header.frame_id : grid_frame_;
  empty.header.stamp = ros::Time::now();
  path_pub_.publish(empty);
  visualization_msgs::MarkerArray markers;
  markers.markers.push_back(deleteAll(goalHeader(goal).frame_id));
  auto text = goalText(goal, "planning ...", 0.7f, 0.7f, 0.7f);
  markers.markers.push_back(text);
  markers_pub_.publish(markers);
}

void AckermannPathCustomiserNode::publishRefusal(const geometry_msgs::PoseStamped& goal, const Outcome& o,
                                                 double planning_time_s)
{
  const mv::Refusal why = o.planner_error ? mv::explainRefusal(*o.planner_error, o.message, o.holonomic_failure)
                                          : mv::Refusal{mv::RefusedBy::Input, o.message};
  ManeuverRefusal r;
  r.header.stamp = ros::Time::now();
  r.header.frame_id = grid_frame_;
  r.goal = goal;
  r.error_code = o.error_code;
  r.error_name = codeName(o.error_code);
  r.refused_by = refusedByCode(why.refused_by);
  r.refused_by_name = mv::toString(why.refused_by);
  r.reason = why.reason;
  r.detail = o.message;
  r.planning_time_s = planning_time_s;
  refusal_pub_.publish(r);

  // Drawn in the goal's own frame, so a goal that could not be transformed is still marked.
  visualization_msgs::MarkerArray markers;
  markers.markers.push_back(deleteAll(goalHeader(goal).frame_id));
  auto outline = marker(goalHeader(goal), "refusal_footprint", visualization_msgs::Marker::LINE_LIST, 0.03, 1.0f, 0.1f,
                        0.1f, 1.0f);
  const auto& q = goal.pose.orientation;
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::isfinite(goal.pose.position.x) && std::isfinite(goal.pose.position.y) && std::isfinite(norm) && norm > 1e-6)
  {
    addFootprint(outline, planner_->vehicle(), {goal.pose.position.x, goal.pose.position.y, tf2::getYaw(q)});
    markers.markers.push_back(outline);
    markers.markers.push_back(goalText(goal, "refused: " + why.reason, 1.0f, 0.1f, 0.1f));
  }
  markers_pub_.publish(markers);
}

std_msgs::Header AckermannPathCustomiserNode::goalHeader(const geometry_msgs::PoseStamped& goal) const
{
  std_msgs::Header h;  // stamp 0: drawn with the latest transform, like the goal itself
  h.frame_id = goal.header.frame_id.empty() ? grid_frame_ : goal.header.frame_id;
  return h;
}

visualization_msgs::Marker AckermannPathCustomiserNode::goalText(const geometry_msgs::PoseStamped& goal,
                                                                 const std::string& text, float r, float g,
                                                                 float b) const
{
  auto m = marker(goalHeader(goal), "goal_note", visualization_msgs::Marker::TEXT_VIEW_FACING, 0.0, r, g, b, 1.0f);
  m.scale.z = 0.15;
  m.pose.position.x = std::isfinite(goal.pose.position.x) ? goal.pose.position.x : 0.0;
  m.pose.position.y = std::isfinite(goal.pose.position.y) ? goal.pose.position.y : 0.0;
  m.pose.position.z = 0.6;
  // A reason on one line runs out of the operator's view (about 8 m wide at the default
  // camera distance): break it into lines of at most TEXT_LINE_CHARS at the spaces.
  constexpr std::size_t TEXT_LINE_CHARS = 28;
  std::string line;
  std::istringstream words(text);
  for (std::string word; words >> word;)
  {
    if (!line.empty() && line.size() + 1 + word.size() > TEXT_LINE_CHARS)
    {
      m.text += (m.text.empty() ? "" : "\n") + line;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  m.text += (m.text.empty() ? "" : "\n") + line;
  return m;
}
}  // namespace rover_turn_assist::nodes
