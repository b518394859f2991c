#pragma once
/// @file cloud_assembler_node: tilted laser scans -> one sensor_msgs/PointCloud2 per tilt sweep.
#include <diagnostic_updater/diagnostic_updater.h>
#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/SweepInfo.h"
#include "rover_turn_assist/cloud/cloud_assembler_config.h"
#include "rover_turn_assist/cloud/scan_projection.h"
#include "rover_turn_assist/cloud/sweep_assembler.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::nodes
{
/// How to read the tilt angle from the tilt_base -> laser transform.
struct TiltReference
{
  std::string tilt_base_frame = "tilt_base";
  Eigen::Matrix3d R_origin = Eigen::Matrix3d::Identity();  ///< tilt_joint origin rotation
  Eigen::Vector3d axis = -Eigen::Vector3d::UnitY();        ///< tilt_joint axis (unit)
  Eigen::Matrix3d R_mount = Eigen::Matrix3d::Identity();   ///< laser_mount_joint rotation (mount correction included)

  /// From the robot description (VehicleGeometry::T_tilt_base_tilt0, tilt_axis, T_tilt_laser).
  static TiltReference fromGeometry(const common::VehicleGeometry& geometry);
  /// Tilt angle [rad] of a tilt_base -> laser rotation R = R_origin * AngleAxis(tilt, axis) * R_mount.
  double tiltOf(const Eigen::Matrix3d& R_tilt_base_laser) const;
};

/// Rays between two tf look-ups of a scan. tf interpolates linearly between joint states (50 Hz)
/// and odometry; a look-up every 16 rays (1.6 ms of the URG's 97.7 us per step) follows a servo
/// that starts, stops or steps between set-points at rates up to 0.25 rad/s within 0.2 mrad of a
/// look-up per ray, and costs
/// 86 look-ups per scan instead of 1364.
constexpr std::size_t KNOT_STRIDE_RAYS = 16;

/// Project one scan into fixed_frame, every ray at its own time (header.stamp + i * time_increment):
/// tf every KNOT_STRIDE_RAYS rays and at the last ray, rays in between interpolated, tilt from
/// tilt_base -> laser.
/// @param[in] tf transforms (fixed_frame <- scan frame, tilt_base <- scan frame over the scan's rays).
/// @param[out] out points appended, time_offset_s relative to header.stamp.
/// @param mixed_pixel_min_angle_rad rays dropped first as cloud::dropMixedPixels (0: none)
/// @param[out] mixed_pixels if given, the number of rays dropped so is added to it.
/// @return points appended.
/// @throw tf2::TransformException if a transform is not available (nothing is appended then).
std::size_t projectLaserScan(const sensor_msgs::LaserScan& scan, const tf2::BufferCore& tf,
                             const std::string& fixed_frame, const TiltReference& tilt,
                             std::vector<cloud::SweepPoint>& out, double mixed_pixel_min_angle_rad = 0.0,
                             std::uint64_t* mixed_pixels = nullptr);

/// PointCloud2 with float32 fields x, y, z [m, frame_id], tilt [rad], time_offset [s from header.stamp];
/// header.stamp = the sweep's start stamp; one row, dense.
sensor_msgs::PointCloud2 toPointCloud2(const cloud::AssembledSweep& sweep, const std::string& frame_id);

using cloud::CloudAssemblerConfig;

/// ROS wrapper of cloud::SweepAssembler. Subscribes `scan` (through a tf2 message filter) and
/// `sweep`; publishes `sweep_cloud` (latched) and diagnostics. Parameters: docs/cloud.md.
class CloudAssemblerNode
{
public:
  /// Reads and validates the parameters and robot_description, then subscribes.
  /// @throw ConfigError for an invalid parameter or robot description.
  CloudAssemblerNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  CloudAssemblerNode(const CloudAssemblerNode&) = delete;
  CloudAssemblerNode& operator=(const CloudAssemblerNode&) = delete;

private:
  void scanCallback(const sensor_msgs::LaserScanConstPtr& scan);
  void scanDropped(const sensor_msgs::LaserScanConstPtr& scan,
                   tf2_ros::filter_failure_reasons::FilterFailureReason reason);
  void sweepCallback(const rover_turn_assist::SweepInfoConstPtr& sweep);
  void poll(const ros::TimerEvent&);
  void publishReady();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string fixed_frame_;
  TiltReference tilt_;
  std::unique_ptr<cloud::SweepAssembler> assembler_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::LaserScan>> tf_filter_;
  ros::Subscriber sweep_sub_;
  ros::Publisher cloud_pub_;
  ros::Timer timer_;
  diagnostic_updater::Updater diagnostics_;
  std::uint64_t scans_received_ = 0;
  std::uint64_t scans_tf_dropped_ = 0;
  std::uint64_t mixed_pixels_ = 0;  ///< rays dropped as mixed pixels
  double mixed_pixel_min_angle_rad_ = 0.0;
  std::uint64_t scans_tf_dropped_reported_ = 0;
  std::uint64_t sweeps_published_ = 0;
  std::uint64_t bad_sweeps_ = 0;
  std::uint64_t empty_sweeps_ = 0;
  std::size_t last_cloud_points_ = 0;
};
}  // namespace rover_turn_assist::nodes
