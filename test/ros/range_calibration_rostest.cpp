// range_calibration.test: the driver's ranges, corrected with the gain and offset fitted to emulator
// samples, against the exact geometry of the room; the emulator's raw values show the injected error.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "rover_turn_assist/common/vehicle_geometry.h"

namespace
{
// Inner faces of test/ros/range_calibration_room.yaml [m]; the rover stands at the origin.
constexpr double FRONT_X = 3.0, BACK_X = -1.0, LEFT_Y = 1.2, RIGHT_Y = -1.6;

// Distance along a horizontal ray from o to the first wall of the room [m].
double roomRange(const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  double best = std::numeric_limits<double>::infinity();
  auto wall = [&](double face, double origin, double direction) {
    if (std::abs(direction) > 1e-12 && (face - origin) / direction > 0.0)
      best = std::min(best, (face - origin) / direction);
  };
  wall(FRONT_X, o.x(), d.x());
  wall(BACK_X, o.x(), d.x());
  wall(LEFT_Y, o.y(), d.y());
  wall(RIGHT_Y, o.y(), d.y());
  return best;
}

// Mean signed range error per 0.25 m of true distance.
class ErrorByDistance
{
public:
  void add(double true_m, double measured_m)
  {
    auto& bin = bins_[static_cast<int>(std::floor(true_m / 0.25))];
    bin.first += measured_m - true_m;
    ++bin.second;
  }
  /// Largest |mean error| over the bins with at least min_count samples [m]; counts those bins.
  double worst(std::size_t min_count, std::size_t& bins) const
  {
    double w = 0.0;
    bins = 0;
    for (const auto& [k, bin] : bins_)
      if (bin.second >= min_count)
      {
        w = std::max(w, std::abs(bin.first / bin.second));
        ++bins;
      }
    return w;
  }

private:
  std::map<int, std::pair<double, std::size_t>> bins_;
};

double stepAngle(int step) { return (step - 384) * 2.0 * M_PI / 1024.0; }
}  // namespace

TEST(RangeCalibration, CorrectedRangesAgreeWithTheRoomTo2mm)
{
  ros::NodeHandle nh, pnh("~");
  // The snippet was loaded for the driver, and the fit inverted the injected error (1.015, -12 mm).
  double gain = 1.0, offset = 0.0;
  ASSERT_TRUE(nh.getParam("urg_tilt_scan/range_gain", gain));
  ASSERT_TRUE(nh.getParam("urg_tilt_scan/range_offset", offset));
  EXPECT_NEAR(gain, 1.0 / 1.015, 1e-3);
  EXPECT_NEAR(offset, 0.012 / 1.015, 1e-3);

  std::string urdf;
  ASSERT_TRUE(nh.getParam("robot_description", urdf));
  // The rover rests on the flat floor at the origin; nothing commands the servo, which stays at 0.
  const Eigen::Isometry3d T_room_laser = rover_turn_assist::common::vehicleGeometryFromUrdf(urdf).laserPose(0.0);
  auto truth = [&](double angle) {
    return roomRange(T_room_laser.translation(),
                     T_room_laser.linear() * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0));
  };

  std::mutex mutex;
  std::vector<sensor_msgs::LaserScanConstPtr> scans;
  ros::Subscriber sub = nh.subscribe<sensor_msgs::LaserScan>("scan", 100, [&](const sensor_msgs::LaserScanConstPtr& s) {
    std::lock_guard<std::mutex> lock(mutex);
    scans.push_back(s);
  });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  auto count = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return scans.size();
  };
  while (count() < 50 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.1).sleep();
  spinner.stop();
  ASSERT_GE(scans.size(), 50u);

  ErrorByDistance corrected;
  for (const auto& s : scans)
    for (std::size_t i = 0; i < s->ranges.size(); ++i)
      if (std::isfinite(s->ranges[i]))
        corrected.add(truth(s->angle_min + i * double(s->angle_increment)), s->ranges[i]);

  // The emulator's raw values (mm, codes below 20) of the same run.
  std::string truth_file;
  ASSERT_TRUE(pnh.getParam("truth_file", truth_file));
  std::ifstream in(truth_file);
  ErrorByDistance raw;
  std::string line;
  std::size_t raw_scans = 0;
  while (std::getline(in, line))
  {
    std::istringstream fields(line);
    std::uint64_t stamp_ms = 0;
    std::vector<std::uint32_t> values(769);
    fields >> stamp_ms;
    for (auto& v : values)
      fields >> v;
    if (!fields)
      continue;  // the line rover_sim is writing now
    ++raw_scans;
    for (int step = 44; step <= 725; ++step)
      if (values[step] >= 20)
        raw.add(truth(stepAngle(step)), values[step] * 0.001);
  }
  ASSERT_GE(raw_scans, 50u);

  std::size_t corrected_bins = 0, raw_bins = 0;
  const double corrected_worst = corrected.worst(500, corrected_bins);
  const double raw_worst = raw.worst(500, raw_bins);
  // The room spans 1.2 .. 3.0 m: at least seven bins of 0.25 m.
  EXPECT_GE(corrected_bins, 7u);
  EXPECT_GE(raw_bins, 7u);
  EXPECT_GT(raw_worst, 0.01) << "the injected range error is missing";
  EXPECT_LE(corrected_worst, 0.002);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "range_calibration_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
