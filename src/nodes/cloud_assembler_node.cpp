#include "rover_turn_assist/nodes/cloud_assembler_node.h"

#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <cstring>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/params.h"
#include "rover_turn_assist/ros_io/laser_scan.h"

namespace rover_turn_assist::nodes
{
static_assert(sizeof(cloud::SweepPoint) == 5 * sizeof(float), "SweepPoint must be five packed floats");

TiltReference TiltReference::fromGeometry(const common::VehicleGeometry& geometry)
{
  TiltReference t;
  t.R_origin = geometry.T_tilt_base_tilt0.linear();
  t.axis = geometry.tilt_axis.normalized();
  t.R_mount = geometry.T_tilt_laser.linear();
  return t;
}

double TiltReference::tiltOf(const Eigen::Matrix3d& R_tilt_base_laser) const
{
  // R_joint = AngleAxis(tilt, axis): its skew part is sin(tilt) [axis]x, its trace 1 + 2 cos(tilt).
  const Eigen::Matrix3d R = R_origin.transpose() * R_tilt_base_laser * R_mount.transpose();
  const Eigen::Vector3d s(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * s.dot(axis), 0.5 * (R.trace() - 1.0));
}

std::size_t projectLaserScan(const sensor_msgs::LaserScan& scan, const tf2::BufferCore& tf,
                             const std::string& fixed_frame, const TiltReference& tilt,
                             std::vector<cloud::SweepPoint>& out, double mixed_pixel_min_angle_rad,
                             std::uint64_t* mixed_pixels)
{
  if (scan.ranges.empty())
    return 0;
  const std::string& laser = scan.header.frame_id;
  std::vector<cloud::PoseKnot> knots;
  for (const std::size_t ray : cloud::knotRays(scan.ranges.size(), KNOT_STRIDE_RAYS))
  {
    const ros::Time t = scan.header.stamp + ros::Duration(static_cast<double>(ray) * scan.time_increment);
    cloud::PoseKnot k;
    k.ray = ray;
    k.T_fixed_laser = tf2::transformToEigen(tf.lookupTransform(fixed_frame, laser, t));
    k.tilt_rad = tilt.tiltOf(tf2::transformToEigen(tf.lookupTransform(tilt.tilt_base_frame, laser, t)).linear());
    knots.push_back(k);
  }
  cloud::ScanRays rays = ros_io::toScanRays(scan);
  const std::size_t dropped = cloud::dropMixedPixels(rays, mixed_pixel_min_angle_rad);
  if (mixed_pixels)
    *mixed_pixels += dropped;
  return cloud::projectScan(rays, knots, out);
}

sensor_msgs::PointCloud2 toPointCloud2(const cloud::AssembledSweep& sweep, const std::string& frame_id)
{
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp.fromNSec(sweep.spec.start_ns);
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2Fields(5, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32, "tilt", 1, sensor_msgs::PointField::FLOAT32,
                                "time_offset", 1, sensor_msgs::PointField::FLOAT32);
  modifier.resize(sweep.points.size());
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(sweep.points.size());
  msg.is_dense = true;
  // The field layout above is exactly SweepPoint's (five packed floats, host byte order).
  if (!sweep.points.empty())
    std::memcpy(msg.data.data(), sweep.points.data(), sweep.points.size() * sizeof(cloud::SweepPoint));
  return msg;
}

namespace
{
CloudAssemblerConfig readConfig(const ros::NodeHandle& pnh)
{
  rejectUnknownParams(pnh, {"fixed_frame", "tf_tolerance_s", "mixed_pixel_min_angle_rad", "sweep_wait_s",
                            "max_buffered_scans", "queue_size"});
  CloudAssemblerConfig c;
  readParam(pnh, "fixed_frame", c.fixed_frame);
  readParam(pnh, "tf_tolerance_s", c.tf_tolerance_s);
  readParam(pnh, "mixed_pixel_min_angle_rad", c.mixed_pixel_min_angle_rad);
  readParam(pnh, "sweep_wait_s", c.sweep.sweep_wait_s);
  int max_buffered = static_cast<int>(c.sweep.max_buffered_scans);
  readParam(pnh, "max_buffered_scans", max_buffered);
  if (max_buffered <= 0)
    throw ConfigError("parameter ~max_buffered_scans must be > 0");
  c.sweep.max_buffered_scans = static_cast<std::size_t>(max_buffered);
  readParam(pnh, "queue_size", c.queue_size);
  c.validate();
  return c;
}
}  // namespace

CloudAssemblerNode::CloudAssemblerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    tf_listener_(tf_buffer_),
    diagnostics_(nh, pnh)
{
  const CloudAssemblerConfig config = readConfig(pnh_);
  fixed_frame_ = config.fixed_frame;
  mixed_pixel_min_angle_rad_ = config.mixed_pixel_min_angle_rad;
  const int queue_size = config.queue_size;
  const double tf_tolerance_s = config.tf_tolerance_s;
  assembler_ = std::make_unique<cloud::SweepAssembler>(config.sweep);

  tilt_ = TiltReference::fromGeometry(vehicleFromParamServer(nh_));

  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("sweep_cloud", 2, true);
  scan_sub_.subscribe(nh_, "scan", queue_size);
  tf_filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::LaserScan>>(
      scan_sub_, tf_buffer_, fixed_frame_, static_cast<std::uint32_t>(queue_size), nh_);
  tf_filter_->setTargetFrames({fixed_frame_, tilt_.tilt_base_frame});
  // The filter also waits for the transform at stamp + tolerance, i.e. up to the scan's last ray.
  tf_filter_->setTolerance(ros::Duration(tf_tolerance_s));
  tf_filter_->registerCallback(&CloudAssemblerNode::scanCallback, this);
  tf_filter_->registerFailureCallback(
      [this](const sensor_msgs::LaserScanConstPtr& scan, tf2_ros::filter_failure_reasons::FilterFailureReason reason) {
        scanDropped(scan, reason);
      });
  sweep_sub_ = nh_.subscribe("sweep", 20, &CloudAssemblerNode::sweepCallback, this);
  timer_ = nh_.createTimer(ros::Duration(0.05), &CloudAssemblerNode::poll, this);

  diagnostics_.setHardwareID("cloud_assembler");
  diagnostics_.add("sweep assembly", this, &CloudAssemblerNode::diagnose);
}

void CloudAssemblerNode::scanCallback(const sensor_msgs::LaserScanConstPtr& scan)
{
  ++scans_received_;
  try
  {
    std::vector<cloud::SweepPoint> points;
    projectLaserScan(*scan, tf_buffer_, fixed_frame_, tilt_, points, mixed_pixel_min_angle_rad_, &mixed_pixels_);
    assembler_->addScan(scan->header.stamp.toNSec(), std::move(points));
    publishReady();
  }
  catch (const tf2::TransformException& e)
  {
    ++scans_tf_dropped_;
    ROS_WARN_THROTTLE(5.0, "cloud_assembler: scan dropped, transform unavailable: %s", e.what());
  }
}

void CloudAssemblerNode::scanDropped(const sensor_msgs::LaserScanConstPtr& scan,
                                     tf2_ros::filter_failure_reasons::FilterFailureReason reason)
{
  ++scans_received_;
  ++scans_tf_dropped_;
  ROS_WARN_THROTTLE(5.0, "cloud_assembler: scan from '%s' at %.3f dropped: no transform to %s (%s)",
                    scan->header.frame_id.c_str(), scan->header.stamp.toSec(), fixed_frame_.c_str(),
                    reason == tf2_ros::filter_failure_reasons::OutTheBack     ? "older than the tf buffer"
                    : reason == tf2_ros::filter_failure_reasons::EmptyFrameID ? "empty frame_id"
                                                                              : "timed out or queue full");
}

void CloudAssemblerNode::sweepCallback(const rover_turn_assist::SweepInfoConstPtr& sweep)
{
  cloud::SweepSpec spec;
  spec.sweep_id = sweep->sweep_id;
  spec.start_ns = sweep->start_stamp.toNSec();
  spec.end_ns = sweep->end_stamp.toNSec();
  spec.scan_count = sweep->scan_count;
  try
  {
    assembler_->addSweep(spec, ros::Time::now().toNSec());
    publishReady();
  }
  catch (const DataError& e)
  {
    ++bad_sweeps_;
    ROS_WARN_THROTTLE(5.0, "cloud_assembler: %s", e.what());
  }
}

void CloudAssemblerNode::poll(const ros::TimerEvent&)
{
  publishReady();
  diagnostics_.update();
}

void CloudAssemblerNode::publishReady()
{
  for (const auto& sweep : assembler_->poll(ros::Time::now().toNSec()))
  {
    if (sweep.scans_used == 0)
    {
      // e.g. the driver's latched sweep message from before this node started
      ++empty_sweeps_;
      ROS_WARN_THROTTLE(5.0, "cloud_assembler: sweep %u has none of its scans, not published", sweep.spec.sweep_id);
      continue;
    }
    if (sweep.scans_used < sweep.spec.scan_count)
      ROS_WARN_THROTTLE(5.0, "cloud_assembler: sweep %u published with %u of %u scans", sweep.spec.sweep_id,
                        sweep.scans_used, sweep.spec.scan_count);
    cloud_pub_.publish(toPointCloud2(sweep, fixed_frame_));
    ++sweeps_published_;
    last_cloud_points_ = sweep.points.size();
  }
}

void CloudAssemblerNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  const auto& c = assembler_->counters();
  if (scans_tf_dropped_ > scans_tf_dropped_reported_)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "scans dropped for missing transforms");
  else if (c.sweeps_incomplete > 0 && c.sweeps_complete == 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "only incomplete sweeps so far");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "assembling");
  scans_tf_dropped_reported_ = scans_tf_dropped_;
  status.add("fixed frame", fixed_frame_);
  status.add("scans received", scans_received_);
  status.add("scans dropped (tf)", scans_tf_dropped_);
  status.add("rays dropped (mixed pixels)", mixed_pixels_);
  status.add("scans late", c.scans_late);
  status.add("scans discarded", c.scans_discarded);
  status.add("sweeps published", sweeps_published_);
  status.add("sweeps incomplete", c.sweeps_incomplete);
  status.add("bad sweep messages", bad_sweeps_);
  status.add("sweeps without scans", empty_sweeps_);
  status.add("points in last cloud", last_cloud_points_);
}
}  // namespace rover_turn_assist::nodes
