#include "rover_turn_assist/nodes/elevation_mapper_node.h"

#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2/utils.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/bind/bind.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/map_io.h"
#include "rover_turn_assist/nodes/params.h"
#include "rover_turn_assist/ros_io/elevation.h"
#include "rover_turn_assist/ros_io/occupancy_grid.h"

namespace rover_turn_assist::nodes
{
namespace
{
using elevation::ParamMap;

const std::vector<std::string> NODE_KEYS{"fixed_frame", "robot_frame",       "follow_robot",   "mesh_cell_stride",
                                         "map_layers",  "elevation_filters", "tf_cache_time_s"};

ElevationMapperNodeConfig readConfig(const ros::NodeHandle& pnh)
{
  std::vector<std::string> known = elevation::mapperConfigKeys();
  known.insert(known.end(), NODE_KEYS.begin(), NODE_KEYS.end());
  // dynamic_reconfigure keeps its values in the private namespace, where a respawned node finds them.
  for (const auto& d : ElevationMapperConfig::__getParamDescriptions__())
    known.push_back(d->name);
  rejectUnknownParams(pnh, known);
  ElevationMapperNodeConfig c;
  readParam(pnh, "fixed_frame", c.fixed_frame);
  readParam(pnh, "robot_frame", c.robot_frame);
  readParam(pnh, "follow_robot", c.follow_robot);
  readParam(pnh, "mesh_cell_stride", c.mesh_cell_stride);
  readParam(pnh, "map_layers", c.map_layers);
  readParam(pnh, "tf_cache_time_s", c.tf_cache_time_s);
  c.validate();
  return c;
}
}  // namespace

ElevationMapperNode::ElevationMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    diagnostics_(nh, pnh)
{
  vehicle_ = vehicleFromParamServer(nh_);
  const ElevationMapperNodeConfig config = readConfig(pnh_);
  fixed_frame_ = config.fixed_frame;
  robot_frame_ = config.robot_frame;
  follow_robot_ = config.follow_robot;
  mesh_cell_stride_ = config.mesh_cell_stride;
  map_layers_ = config.map_layers;
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(config.tf_cache_time_s));
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);

  settings_ = readSettings();
  mapper_ = std::make_unique<elevation::Mapper>(settings_.mapper, elevation::FilterChain(settings_.filters), 0.0, 0.0);

  // Latched, so an rviz or tool started after a sweep still gets the last map (the publisher keeps
  // the one serialized copy it has anyway).
  map_pub_ = nh_.advertise<rover_turn_assist::ElevationMap>("elevation_map", 1, true);
  trav_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("traversability", 1, true);
  knowledge_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("ground_knowledge", 1, true);
  const auto late_subscriber = [this](const ros::SingleSubscriberPublisher&) { publishViews(); };
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("elevation_cloud", 1, late_subscriber,
                                                       ros::SubscriberStatusCallback(), ros::VoidConstPtr(), true);
  mesh_pub_ = nh_.advertise<visualization_msgs::Marker>("elevation_mesh", 1, late_subscriber,
                                                        ros::SubscriberStatusCallback(), ros::VoidConstPtr(), true);
  save_srv_ = nh_.advertiseService("save_map", &ElevationMapperNode::saveMap, this);
  reload_srv_ = pnh_.advertiseService("reload_config", &ElevationMapperNode::reloadConfig, this);
  // The server starts from the parameter server: the thresholds are there, the filter
  // parameters are put there from the chain in force.
  mirrorFilterParams();
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ElevationMapperConfig>>(reconfigure_mutex_, pnh_);
  reconfigure_->setCallback(
      boost::bind(&ElevationMapperNode::onReconfigure, this, boost::placeholders::_1, boost::placeholders::_2));
  diagnostics_.setHardwareID("elevation_mapper");
  diagnostics_.add("elevation map", this, &ElevationMapperNode::diagnose);
  diagnostics_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });
  cloud_sub_ = nh_.subscribe("sweep_cloud", 2, &ElevationMapperNode::cloudCallback, this);
  odom_sub_ = nh_.subscribe("odom", 10, &ElevationMapperNode::odomCallback, this);
  ROS_INFO("elevation_mapper: %d x %d cells at %.3f m in %s, %zu filters", mapper_->grid().geometry().width,
           mapper_->grid().geometry().height, settings_.mapper.grid.resolution_m, fixed_frame_.c_str(),
           settings_.filters.size());
}

ElevationMapperNode::Settings ElevationMapperNode::readSettings() const
{
  Settings s;
  ParamMap& p = s.params;
  p.setContext("elevation_mapper");
  for (const auto& key : elevation::mapperConfigKeys())
  {
    XmlRpc::XmlRpcValue v;
    if (!pnh_.getParam(key, v))
      continue;
    XmlRpc::XmlRpcValue one;
    one[key] = v;
    const ParamMap single = ros_io::toParamMap(one, "elevation_mapper");
    p.set(key, single.values().at(key));
  }
  s.mapper = elevation::mapperConfigFromParams(p, vehicle_);
  XmlRpc::XmlRpcValue filters;
  if (pnh_.getParam("elevation_filters", filters))
    s.filters = ros_io::toFilterSpecs(filters);
  else
    s.filters = elevation::loadFilterChainFile(common::packageFile("config/elevation_filters.yaml"));
  // Build once so that a bad chain is reported here, naming the filter.
  elevation::FilterChain check(s.filters);
  return s;
}

namespace
{
// dynamic_reconfigure <-> settings.
using ReconfigureParam = ElevationMapperConfig::AbstractParamDescription;

bool isMapperKey(const std::string& name)
{
  const auto& keys = elevation::mapperConfigKeys();
  return std::find(keys.begin(), keys.end(), name) != keys.end();
}

/// A reconfigure name "<filter name>_<param>" -> the chain's filter (the longest name that fits)
/// and its parameter; nullptr if no filter of the chain fits.
elevation::FilterSpec* filterOf(std::vector<elevation::FilterSpec>& specs, const std::string& name, std::string& param)
{
  elevation::FilterSpec* best = nullptr;
  for (auto& s : specs)
    if (name.size() > s.name.size() + 1 && name.compare(0, s.name.size() + 1, s.name + "_") == 0 &&
        (!best || s.name.size() > best->name.size()))
      best = &s;
  if (best)
    param = name.substr(best->name.size() + 1);
  return best;
}

ParamMap::Value valueOf(const ReconfigureParam& d, const ElevationMapperConfig& config)
{
  boost::any v;
  d.getValue(config, v);
  if (d.type == "double")
    return boost::any_cast<double>(v);
  if (d.type == "int")
    return static_cast<long>(boost::any_cast<int>(v));
  if (d.type == "bool")
    return boost::any_cast<bool>(v);
  return boost::any_cast<std::string>(v);
}

}  // namespace

void ElevationMapperNode::applySettings(Settings s)
{
  const bool grid_kept = elevation::keepsGrid(settings_.mapper.grid, s.mapper.grid);
  mapper_->reconfigure(s.mapper, elevation::FilterChain(s.filters));
  Settings previous = std::exchange(settings_, std::move(s));
  if (last_ && !grid_kept)
    last_.reset();  // nothing to re-run: the next sweep maps
  if (last_)
  {
    std::optional<elevation::Mapper::Output> out;
    try
    {
      out = mapper_->compute(fixed_frame_, last_robot_, last_laser_);
    }
    catch (const std::exception&)
    {
      mapper_->reconfigure(previous.mapper, elevation::FilterChain(previous.filters));
      settings_ = std::move(previous);
      throw;
    }
    publishOutput(std::move(*out), last_stamp_);
  }
  ++reloads_;
}

void ElevationMapperNode::onReconfigure(ElevationMapperConfig& config, uint32_t)
{
  if (!reconfigured_)
  {
    reconfigured_ = config;  // setCallback's call with the initial values: already in force
    return;
  }
  try
  {
    Settings s = settings_;
    bool filters_changed = false;
    for (const auto& d : ElevationMapperConfig::__getParamDescriptions__())
    {
      const ParamMap::Value value = valueOf(*d, config);
      if (value == valueOf(*d, *reconfigured_))
        continue;
      std::string param;
      if (isMapperKey(d->name))
        s.params.set(d->name, value);
      else if (elevation::FilterSpec* f = filterOf(s.filters, d->name, param))
      {
        f->params.set(param, value);
        filters_changed = true;
      }
      else
        throw ConfigError(d->name + ": the filter chain has no filter of that name");
    }
    s.mapper = elevation::mapperConfigFromParams(s.params, vehicle_);
    applySettings(std::move(s));
    // reload_config and a respawned node read the chain from here.
    if (filters_changed)
      pnh_.setParam("elevation_filters", ros_io::toXmlRpc(settings_.filters));
    reconfigured_ = config;
    ROS_INFO("elevation_mapper: reconfigured%s", last_ ? ", the last sweep re-published" : "");
  }
  catch (const std::exception& e)
  {
    config = *reconfigured_;
    // Not throttled: one line for every refused request (an operator's, never a flood).
    ++faults_;
    last_error_ = std::string("reconfigure refused, previous configuration kept: ") + e.what();
    ROS_ERROR("elevation_mapper: %s", last_error_.c_str());
  }
}

void ElevationMapperNode::mirrorFilterParams()
{
  for (const auto& d : ElevationMapperConfig::__getParamDescriptions__())
  {
    std::string param;
    const elevation::FilterSpec* f = isMapperKey(d->name) ? nullptr : filterOf(settings_.filters, d->name, param);
    if (f && f->params.has(param))
      pnh_.setParam(d->name, ros_io::toXmlRpc(f->params.values().at(param)));
  }
}

void ElevationMapperNode::showSettings()
{
  mirrorFilterParams();
  ElevationMapperConfig config = ElevationMapperConfig::__getDefault__();
  config.__fromServer__(pnh_);
  reconfigured_ = config;
  reconfigure_->updateConfig(config);
}

void ElevationMapperNode::fault(const std::string& what)
{
  ++faults_;
  last_error_ = what;
  ROS_ERROR_THROTTLE(5.0, "elevation_mapper: %s", what.c_str());
}

void ElevationMapperNode::cloudCallback(const sensor_msgs::PointCloud2ConstPtr& msg)
{
  ++clouds_;
  try
  {
    processCloud(*msg);
  }
  catch (const std::exception& e)
  {
    fault(std::string("cloud dropped, last map kept: ") + e.what());
  }
  diagnostics_.update();
}

void ElevationMapperNode::processCloud(const sensor_msgs::PointCloud2& msg)
{
  const auto t0 = std::chrono::steady_clock::now();
  bool has_x = false, has_y = false, has_z = false;
  for (const auto& f : msg.fields)
  {
    const bool f32 = f.datatype == sensor_msgs::PointField::FLOAT32 && f.count == 1;
    has_x |= f.name == "x" && f32;
    has_y |= f.name == "y" && f32;
    has_z |= f.name == "z" && f32;
  }
  if (!has_x || !has_y || !has_z)
    throw DataError("sweep_cloud needs float32 fields x, y and z");
  const std::size_t n = static_cast<std::size_t>(msg.width) * msg.height;
  if (n == 0)
    throw DataError("empty sweep_cloud");
  if (msg.data.size() < n * msg.point_step)
    throw DataError("sweep_cloud data is shorter than width x height x point_step");

  Eigen::Isometry3f T_fixed_cloud = Eigen::Isometry3f::Identity();
  if (!msg.header.frame_id.empty() && msg.header.frame_id != fixed_frame_)
  {
    // lookupTransform throws tf2::TransformException (a std::exception): caught by the callback.
    const auto tf =
        tf_buffer_->lookupTransform(fixed_frame_, msg.header.frame_id, msg.header.stamp, ros::Duration(0.2));
    const auto& r = tf.transform.rotation;
    const auto& t = tf.transform.translation;
    T_fixed_cloud = Eigen::Translation3f(t.x, t.y, t.z) * Eigen::Quaternionf(r.w, r.x, r.y, r.z);
  }
  std::vector<elevation::Point3f> pts;
  pts.reserve(n);
  sensor_msgs::PointCloud2ConstIterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z");
  for (std::size_t i = 0; i < n; ++i, ++x, ++y, ++z)
  {
    const Eigen::Vector3f p = T_fixed_cloud * Eigen::Vector3f(*x, *y, *z);
    pts.push_back({p.x(), p.y(), p.z()});
  }

  // Where the rover stands now: the map follows it and its footprint and blind zone are placed there.
  const std::optional<elevation::RobotPose> robot = robotPose();
  if (follow_robot_ && robot)
    mapper_->moveTo(robot->x_m, robot->y_m);
  // Where the laser stood during the sweep (the rover stands still while it sweeps): the shadows
  // are cast from there, at the cloud's stamp or, if tf no longer (or not yet) holds that time,
  // the latest pose. Without either, unknown cells stay unknown.
  std::optional<Eigen::Vector3d> laser;
  for (const ros::Time& when : {msg.header.stamp, ros::Time(0)})
  {
    try
    {
      const auto tf = tf_buffer_->lookupTransform(fixed_frame_, robot_frame_, when, ros::Duration(0.1));
      const auto& r = tf.transform.rotation;
      const auto& t = tf.transform.translation;
      const Eigen::Isometry3d T_map_base(Eigen::Translation3d(t.x, t.y, t.z) * Eigen::Quaterniond(r.w, r.x, r.y, r.z));
      laser = elevation::boundingLaserOrigin(vehicle_, T_map_base);
      break;
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN_THROTTLE(10.0, "elevation_mapper: no %s -> %s at %s for the shadows: %s", fixed_frame_.c_str(),
                        robot_frame_.c_str(), when.isZero() ? "the latest time" : "the sweep's stamp", e.what());
    }
  }
  if (!laser)
    ++shadow_skips_;
  // A cloud without a single point in the map would wipe it (replace mode): refuse it first.
  const auto g = mapper_->grid().geometry();
  std::size_t inside = 0, finite = 0;
  for (const auto& p : pts)
  {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    ++finite;
    int cx, cy;
    g.worldToCell(p.x, p.y, cx, cy);
    inside += g.inside(cx, cy);
  }
  if (inside == 0)
    throw DataError("none of the " + std::to_string(n) + " points (" + std::to_string(finite) +
                    " finite) lies inside the map");
  last_stats_ = mapper_->integrate(pts);
  elevation::Mapper::Output out = mapper_->compute(fixed_frame_, robot, laser);
  last_update_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_robot_ = robot;
  last_laser_ = laser;
  publishOutput(std::move(out), msg.header.stamp);
}

void ElevationMapperNode::publishOutput(elevation::Mapper::Output out, const ros::Time& stamp)
{
  map_pub_.publish(ros_io::toMsg(out.map, map_layers_, stamp));
  trav_pub_.publish(ros_io::toMsg(out.traversability, stamp));
  knowledge_pub_.publish(ros_io::toMsg(out.knowledge, stamp));
  last_ = std::move(out);
  last_stamp_ = stamp;
  cloud_current_ = mesh_current_ = false;
  publishViews();
}

void ElevationMapperNode::publishViews()
{
  if (!last_)
    return;
  const std::string height =
      last_->map.has(elevation::layer::FILTERED) ? elevation::layer::FILTERED : elevation::layer::ELEVATION;
  try
  {
    if (!cloud_current_ && cloud_pub_.getNumSubscribers() > 0)
    {
      cloud_pub_.publish(ros_io::toCloud(last_->map, height, last_stamp_));
      cloud_current_ = true;
    }
    if (!mesh_current_ && mesh_pub_.getNumSubscribers() > 0)
    {
      mesh_pub_.publish(ros_io::toMesh(last_->map, height, mesh_cell_stride_, last_stamp_));
      mesh_current_ = true;
    }
  }
  catch (const std::exception& e)
  {
    fault(std::string("3-D view: ") + e.what());
  }
}

std::optional<elevation::RobotPose> ElevationMapperNode::robotPose()
{
  try
  {
    const auto tf = tf_buffer_->lookupTransform(fixed_frame_, robot_frame_, ros::Time(0));
    return elevation::RobotPose{tf.transform.translation.x, tf.transform.translation.y,
                                tf2::getYaw(tf.transform.rotation)};
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_THROTTLE(10.0, "elevation_mapper: map not moved, no assumed-free or driven-over areas, no %s -> %s: %s",
                      fixed_frame_.c_str(), robot_frame_.c_str(), e.what());
    return std::nullopt;
  }
}

void ElevationMapperNode::odomCallback(const nav_msgs::OdometryConstPtr& msg)
{
  ++odometry_;
  try
  {
    // The odometry's own pose when it is in the map frame, else the robot's pose from tf.
    std::optional<elevation::RobotPose> pose;
    if (msg->header.frame_id == fixed_frame_)
      pose = elevation::RobotPose{msg->pose.pose.position.x, msg->pose.pose.position.y,
                                  tf2::getYaw(msg->pose.pose.orientation)};
    else
      pose = robotPose();
    if (!pose)
      return;
    const auto& cov = msg->pose.covariance;
    elevation::OdometrySample sample{pose->x_m, pose->y_m, pose->yaw_rad, std::max(cov[0], cov[7]), cov[35]};
    if (follow_robot_)
      mapper_->moveTo(sample.x_m, sample.y_m);
    if (!mapper_->updateOdometry(sample))
      fault("odom ignored: non-finite pose or covariance");
    odometry_sigma_m_ = std::sqrt(std::max(0.0, sample.position_var_m2));
  }
  catch (const std::exception& e)
  {
    fault(std::string("odom: ") + e.what());
  }
}

bool ElevationMapperNode::saveMap(rover_turn_assist::SaveMap::Request& req, rover_turn_assist::SaveMap::Response& res)
{
  if (!last_)
  {
    res.success = false;
    res.message = "no map yet (no sweep_cloud received)";
    return true;
  }
  if (req.directory.empty())
  {
    res.success = false;
    res.message = "directory is empty";
    return true;
  }
  try
  {
    elevation::writeMapDirectory(req.directory, last_->map, last_->traversability);
    res.success = true;
    res.message = "wrote " + req.directory;
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
    fault(std::string("save_map: ") + e.what());
  }
  return true;
}

bool ElevationMapperNode::reloadConfig(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  try
  {
    applySettings(readSettings());
    showSettings();
    res.success = true;
    res.message = "reloaded: " + std::to_string(settings_.filters.size()) + " filters" +
                  (last_ ? ", the last sweep re-published" : "");
    ROS_INFO("elevation_mapper: %s", res.message.c_str());
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = std::string("kept the previous configuration: ") + e.what();
    fault(res.message);
  }
  return true;
}

void ElevationMapperNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  if (!last_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no map yet");
  else if (faults_ > 0)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "running; last fault: " + last_error_);
  else
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "mapping");
  stat.add("clouds", clouds_);
  stat.add("faults", faults_);
  stat.add("reloads", reloads_);
  stat.add("points accepted", last_stats_.accepted);
  stat.add("points non-finite", last_stats_.non_finite);
  stat.add("points outside", last_stats_.outside);
  stat.add("cells rejected by the gate", last_stats_.cells_rejected);
  stat.add("cells overridden by a higher sweep", last_stats_.cells_overridden);
  stat.add("odometry messages", odometry_);
  stat.add("odometry position sigma [m]", odometry_sigma_m_);
  stat.add("update time [s]", last_update_s_);
  stat.add("sweeps without shadow bounds", shadow_skips_);
  if (last_)
  {
    stat.add("shadowed cells", last_->shadows.shadowed);
    stat.add("bounded cells", last_->shadows.bounded);
  }
}
}  // namespace rover_turn_assist::nodes
