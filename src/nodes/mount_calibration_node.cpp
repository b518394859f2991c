#include "rover_turn_assist/nodes/mount_calibration_node.h"

#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rover_turn_assist/cloud/calibration_file.h"
#include "rover_turn_assist/cloud/tilt_geometry.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/package_path.h"
#include "rover_turn_assist/nodes/params.h"

namespace rover_turn_assist::nodes
{
std::vector<cloud::TiltedPoint> cloudPoints(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& T)
{
  for (const char* name : {"x", "y", "z", "tilt"})
  {
    bool found = false;
    for (const auto& f : cloud.fields)
      found = found || (f.name == name && f.datatype == sensor_msgs::PointField::FLOAT32 && f.count == 1);
    if (!found)
      throw DataError(std::string("cloud has no float32 field '") + name + "'");
  }
  std::vector<cloud::TiltedPoint> out;
  out.reserve(static_cast<std::size_t>(cloud.width) * cloud.height);
  sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), tilt(cloud, "tilt");
  for (; x != x.end(); ++x, ++y, ++z, ++tilt)
    out.push_back({T * Eigen::Vector3d(*x, *y, *z), *tilt});
  return out;
}

namespace
{
/// ~name, a count (>= 0). @throw ConfigError if it is negative or has the wrong type.
std::size_t countParam(const ros::NodeHandle& pnh, const std::string& name, std::size_t fallback)
{
  const int v = param(pnh, name, static_cast<int>(fallback));
  if (v < 0)
    throw ConfigError("parameter ~" + name + " must be >= 0");
  return static_cast<std::size_t>(v);
}

MountCalibrationNodeConfig readConfig(const ros::NodeHandle& pnh)
{
  rejectUnknownParams(pnh, {"calibration_file", "base_frame", "calibrate_on_start", "write_file", "sweep_timeout_s",
                            "max_range_m", "floor_search_height_m", "floor_threshold_m", "max_floor_tilt_rad",
                            "min_floor_points", "floor_band_m", "min_floor_fraction", "max_residual_rms_m",
                            "max_angle_std_rad", "max_iterations"});
  MountCalibrationNodeConfig config;
  readParam(pnh, "calibration_file", config.calibration_file);
  readParam(pnh, "base_frame", config.base_frame);
  readParam(pnh, "calibrate_on_start", config.calibrate_on_start);
  readParam(pnh, "write_file", config.write_file);
  readParam(pnh, "sweep_timeout_s", config.sweep_timeout_s);
  cloud::MountCalibrationConfig& c = config.calibration;
  readParam(pnh, "max_range_m", c.max_range_m);
  readParam(pnh, "floor_search_height_m", c.floor_search_height_m);
  readParam(pnh, "floor_threshold_m", c.floor_threshold_m);
  readParam(pnh, "max_floor_tilt_rad", c.max_floor_tilt_rad);
  c.min_floor_points = countParam(pnh, "min_floor_points", c.min_floor_points);
  readParam(pnh, "floor_band_m", c.floor_band_m);
  readParam(pnh, "min_floor_fraction", c.min_floor_fraction);
  readParam(pnh, "max_residual_rms_m", c.max_residual_rms_m);
  readParam(pnh, "max_angle_std_rad", c.max_angle_std_rad);
  c.max_iterations = static_cast<int>(countParam(pnh, "max_iterations", static_cast<std::size_t>(c.max_iterations)));
  config.validate();
  return config;
}
}  // namespace

MountCalibrationNode::MountCalibrationNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    tf_buffer_(ros::Duration(300.0)),
    tf_listener_(tf_buffer_)
{
  const MountCalibrationNodeConfig config = readConfig(pnh_);
  config_ = config.calibration;
  base_frame_ = config.base_frame;
  sweep_timeout_s_ = config.sweep_timeout_s;
  calibration_file_ = config.calibration_file;
  previous_file_ = calibration_file_;
  if (calibration_file_.empty())
  {
    // camera_info_manager's convention: calibrations live in ROS_HOME, the package ships a default.
    // Until one is written there, robot_description was built from the default (calibrated_urdf).
    calibration_file_ = common::rosHomeDirectory() + "/rover_turn_assist/calibration.yaml";
    previous_file_ =
        std::ifstream(calibration_file_).good() ? calibration_file_ : common::packageFile("config/calibration.yaml");
  }
  // A malformed file is a configuration error now, not after a calibration; a missing one is a
  // first calibration (zero correction).
  if (std::ifstream(previous_file_).good())
    cloud::readMountCorrection(previous_file_);

  geometry_ = vehicleFromParamServer(nh_);

  ros::SubscribeOptions options = ros::SubscribeOptions::create<sensor_msgs::PointCloud2>(
      "sweep_cloud", 2, [this](const sensor_msgs::PointCloud2ConstPtr& c) { cloudCallback(c); }, ros::VoidPtr(),
      &cloud_queue_);
  cloud_sub_ = nh_.subscribe(options);
  cloud_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &cloud_queue_);
  cloud_spinner_->start();
  service_ = nh_.advertiseService("calibrate_mount", &MountCalibrationNode::calibrate, this);
  if (config.calibrate_on_start)
    start_thread_ = std::thread([this, write_file = config.write_file] {
      rover_turn_assist::CalibrateMount::Request request;
      rover_turn_assist::CalibrateMount::Response response;
      request.write_file = write_file;
      calibrate(request, response);
    });
}

MountCalibrationNode::~MountCalibrationNode()
{
  if (start_thread_.joinable())
    start_thread_.join();
  cloud_spinner_->stop();
}

void MountCalibrationNode::cloudCallback(const sensor_msgs::PointCloud2ConstPtr& cloud)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = cloud;
    ++clouds_received_;
  }
  cloud_arrived_.notify_all();
}

bool MountCalibrationNode::calibrate(rover_turn_assist::CalibrateMount::Request& request,
                                     rover_turn_assist::CalibrateMount::Response& response)
{
  try
  {
    // One calibration at a time: the on-start run and service calls share the calibration file.
    std::lock_guard<std::mutex> lock(run_mutex_);
    run(request.write_file, response);
  }
  catch (const std::exception& e)
  {
    response.success = false;
    response.message = e.what();
  }
  if (response.success)
    ROS_INFO("calibrate_mount: %s", response.message.c_str());
  else
    ROS_WARN("calibrate_mount failed: %s", response.message.c_str());
  return true;
}

void MountCalibrationNode::run(bool write_file, rover_turn_assist::CalibrateMount::Response& response)
{
  response.success = false;
  // A sweep taken after the request: the one latched before may predate the rover standing still.
  sensor_msgs::PointCloud2ConstPtr cloud;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::uint64_t seen = clouds_received_;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(sweep_timeout_s_);
    // Short waits, so that a shutdown is noticed while waiting for a sweep.
    while (clouds_received_ == seen && ros::ok() && std::chrono::steady_clock::now() < deadline)
      cloud_arrived_.wait_for(lock, std::chrono::milliseconds(200));
    if (clouds_received_ == seen)
    {
      response.message = "no sweep_cloud within " + std::to_string(sweep_timeout_s_) + " s";
      return;
    }
    cloud = latest_;
  }
  std::string error;
  if (!tf_buffer_.canTransform(base_frame_, cloud->header.frame_id, cloud->header.stamp, ros::Duration(1.0), &error))
  {
    response.message = "no transform " + base_frame_ + " <- " + cloud->header.frame_id + ": " + error;
    return;
  }
  const Eigen::Isometry3d T =
      tf2::transformToEigen(tf_buffer_.lookupTransform(base_frame_, cloud->header.frame_id, cloud->header.stamp));
  const auto result = cloud::calibrateMount(cloudPoints(*cloud, T), geometry_, config_);
  response.roll_rad = result.roll_rad;
  response.pitch_rad = result.pitch_rad;
  response.yaw_rad = result.yaw_rad;
  response.height_error_m = result.height_error_m;
  response.residual_rms_m = result.residual_rms_m;
  response.inlier_count = static_cast<std::uint32_t>(result.inlier_count);
  response.message = result.message;
  if (!result.success)
    return;
  if (write_file)
  {
    // The running robot_description already contains the file's correction: compose, not replace.
    const auto previous =
        std::ifstream(previous_file_).good() ? cloud::readMountCorrection(previous_file_) : cloud::MountCorrection{};
    const auto next = cloud::composeCorrection(previous, result.correction());
    std::filesystem::create_directories(std::filesystem::path(calibration_file_).parent_path());
    cloud::writeMountCorrection(calibration_file_, next, "mount_calibration_node: " + result.message);
    response.message += "; wrote " + calibration_file_ + " (restart robot_state_publisher's launch to apply)";
  }
  response.success = true;
}
}  // namespace rover_turn_assist::nodes
