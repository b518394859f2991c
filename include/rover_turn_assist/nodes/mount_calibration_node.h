#pragma once
/// @file mount_calibration_node: service calibrate_mount, estimating the laser mount misalignment
/// from one sweep_cloud of a flat floor and writing the calibration file ($ROS_HOME/rover_turn_assist/calibration.yaml).
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Core>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rover_turn_assist/CalibrateMount.h"
#include "rover_turn_assist/cloud/mount_calibration.h"
#include "rover_turn_assist/cloud/mount_calibration_node_config.h"
#include "rover_turn_assist/common/vehicle_geometry.h"

namespace rover_turn_assist::nodes
{
/// The x, y, z fields of a cloud (any float32 layout) transformed by T [m], with each point's tilt field [rad].
/// @throw DataError if the cloud has no float32 x, y, z and tilt fields.
std::vector<cloud::TiltedPoint> cloudPoints(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& T);

using cloud::MountCalibrationNodeConfig;

/// Subscribes `sweep_cloud` on its own spinner thread so that the service can wait for a fresh
/// sweep; offers `calibrate_mount` (rover_turn_assist/CalibrateMount). With ~calibrate_on_start it
/// also runs one calibration (write_file = ~write_file) on a thread of its own, for launch files.
/// Parameters: docs/cloud.md.
class MountCalibrationNode
{
public:
  /// Reads and validates the parameters and robot_description, then subscribes and advertises.
  /// @throw ConfigError for an invalid parameter or robot description.
  MountCalibrationNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~MountCalibrationNode();
  MountCalibrationNode(const MountCalibrationNode&) = delete;
  MountCalibrationNode& operator=(const MountCalibrationNode&) = delete;

private:
  void cloudCallback(const sensor_msgs::PointCloud2ConstPtr& cloud);
  bool calibrate(rover_turn_assist::CalibrateMount::Request& request,
                 rover_turn_assist::CalibrateMount::Response& response);
  void run(bool write_file, rover_turn_assist::CalibrateMount::Response& response);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  common::VehicleGeometry geometry_;
  cloud::MountCalibrationConfig config_;
  std::string calibration_file_;  ///< written on success
  std::string previous_file_;     ///< the correction robot_description was built from
  std::string base_frame_;
  double sweep_timeout_s_ = 30.0;
  tf2_ros::Buffer tf_buffer_;  ///< long cache: a cloud is stamped at its sweep's start
  tf2_ros::TransformListener tf_listener_;
  ros::CallbackQueue cloud_queue_;
  std::unique_ptr<ros::AsyncSpinner> cloud_spinner_;
  ros::Subscriber cloud_sub_;
  ros::ServiceServer service_;
  std::mutex run_mutex_;  ///< serialises calibrations
  std::mutex mutex_;      ///< guards latest_ and clouds_received_
  std::condition_variable cloud_arrived_;
  sensor_msgs::PointCloud2ConstPtr latest_;
  std::uint64_t clouds_received_ = 0;
  std::thread start_thread_;  ///< the ~calibrate_on_start run
};
}  // namespace rover_turn_assist::nodes
