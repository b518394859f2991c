// rostests of urg_tilt_scan_node against the URG-04LX emulator on a pty (urg_*.test). Each .test
// file runs one of these tests (--gtest_filter) with private parameters truth_file / control_fifo.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <rover_turn_assist/SweepInfo.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "wait_for.h"

namespace
{
struct TruthScan
{
  std::uint32_t ts = 0;
  std::vector<std::uint32_t> raw;  // steps 0..768
};

std::vector<TruthScan> readTruth(const std::string& path)
{
  std::vector<TruthScan> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream ss(line);
    TruthScan t;
    ss >> t.ts;
    std::uint32_t v;
    while (ss >> v)
      t.raw.push_back(v);
    if (t.raw.size() == 769)
      out.push_back(t);
  }
  return out;
}

// Key of the valid ranges (mm) of steps 44..725, comparable between truth and published scans.
std::string truthKey(const TruthScan& t)
{
  std::string key;
  for (int s = 44; s <= 725; ++s)
    if (t.raw[s] >= 20)
      key += std::to_string(t.raw[s]) + ",";
  return key;
}

std::string scanKey(const sensor_msgs::LaserScan& scan)
{
  std::string key;
  for (const float r : scan.ranges)
    if (std::isfinite(r))
      key += std::to_string(static_cast<long>(std::lround(r * 1000.0))) + ",";
  return key;
}

class UrgRos : public ::testing::Test
{
protected:
  void SetUp() override
  {
    pnh_.getParam("truth_file", truth_file_);
    pnh_.getParam("control_fifo", control_fifo_);
    scan_sub_ = nh_.subscribe("scan", 100, &UrgRos::onScan, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 10, &UrgRos::onDiag, this);
    sweep_sub_ = nh_.subscribe("sweep", 10, &UrgRos::onSweep, this);
    joint_sub_ = nh_.subscribe("joint_states", 200, &UrgRos::onJoint, this);
    spinner_.start();
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scans_.push_back(*msg);
    receipts_.push_back(ros::WallTime::now());
  }
  void onSweep(const rover_turn_assist::SweepInfo::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sweeps_.push_back(*msg);
  }
  void onJoint(const sensor_msgs::JointState::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    joints_.push_back(*msg);
  }
  void onDiag(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg)
  {
    for (const auto& st : msg->status)
    {
      if (st.name.find("URG-04LX") == std::string::npos)
        continue;
      std::lock_guard<std::mutex> lock(mutex_);
      diag_level_ = st.level;
      for (const auto& kv : st.values)
        diag_[kv.key] = kv.value;
      ++diag_count_;
    }
  }

  template <typename Pred>
  bool waitFor(double timeout_s, Pred pred)
  {
    return rover_turn_assist::test::waitFor(mutex_, timeout_s, pred);
  }

  long diagValue(const std::string& key)
  {
    const auto it = diag_.find(key);
    return it == diag_.end() ? -1 : std::stol(it->second);
  }

  // Every published scan must equal its truth scan: ranges to 1 mm, code 0 -> +Inf, others NaN.
  // @return the index of the matching truth scan for each published scan.
  std::vector<long> matchAll(const std::vector<sensor_msgs::LaserScan>& scans, const std::vector<TruthScan>& truth)
  {
    std::map<std::string, long> index;
    for (std::size_t i = 0; i < truth.size(); ++i)
      index[truthKey(truth[i])] = static_cast<long>(i);
    std::vector<long> matched;
    for (const auto& scan : scans)
    {
      const auto it = index.find(scanKey(scan));
      EXPECT_NE(it, index.end()) << "a published scan matches no emulator scan";
      if (it == index.end())
        continue;
      const TruthScan& t = truth[it->second];
      EXPECT_EQ(scan.ranges.size(), 682u);
      for (std::size_t i = 0; i < scan.ranges.size(); ++i)
      {
        const std::uint32_t v = t.raw[44 + i];
        if (v >= 20)
          EXPECT_NEAR(scan.ranges[i], v / 1000.0, 0.001);
        else if (v == 0)
          EXPECT_TRUE(std::isinf(scan.ranges[i]) && scan.ranges[i] > 0) << i;
        else
          EXPECT_TRUE(std::isnan(scan.ranges[i])) << i;
      }
      matched.push_back(it->second);
    }
    return matched;
  }

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_{"~"};
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber scan_sub_, diag_sub_, sweep_sub_, joint_sub_;
  std::string truth_file_, control_fifo_;
  std::mutex mutex_;
  std::vector<sensor_msgs::LaserScan> scans_;
  std::vector<ros::WallTime> receipts_;
  std::vector<rover_turn_assist::SweepInfo> sweeps_;
  std::vector<sensor_msgs::JointState> joints_;
  std::map<std::string, std::string> diag_;
  int diag_level_ = -1;
  int diag_count_ = 0;
};

TEST_F(UrgRos, StreamingScansEqualTheEmulatorsTruthAt10Hz)
{
  ASSERT_TRUE(waitFor(30.0, [&] { return scans_.size() >= 30; })) << "fewer than 30 scans";
  std::vector<sensor_msgs::LaserScan> scans;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scans = scans_;
  }
  const auto& s0 = scans.front();
  EXPECT_EQ(s0.header.frame_id, "laser");
  EXPECT_NEAR(s0.angle_min, -2.08621, 1e-4);
  EXPECT_NEAR(s0.angle_increment, 0.0061359, 1e-6);
  EXPECT_NEAR(s0.angle_max, 2.09235, 1e-4);
  EXPECT_NEAR(s0.time_increment, 97.656e-6, 1e-8);
  EXPECT_NEAR(s0.scan_time, 0.1, 1e-6);
  EXPECT_NEAR(s0.range_min, 0.02, 1e-6);
  EXPECT_NEAR(s0.range_max, 5.6, 1e-6);
  const auto truth = readTruth(truth_file_);
  const auto idx = matchAll(scans, truth);
  ASSERT_EQ(idx.size(), scans.size());
  for (std::size_t i = 1; i < scans.size(); ++i)
  {
    EXPECT_EQ(idx[i], idx[i - 1] + 1) << "a scan was lost";
    // Stamps come from the sensor clock: their spacing is the emulator's timestamp spacing
    // (whatever the load did to the emulator's schedule), mapped with the estimated drift.
    const double dt = (scans[i].header.stamp - scans[i - 1].header.stamp).toSec();
    const double sensor_dt = (static_cast<double>(truth[static_cast<std::size_t>(idx[i])].ts) -
                              truth[static_cast<std::size_t>(idx[i - 1])].ts) /
                             1000.0;
    EXPECT_NEAR(dt, sensor_dt, 0.002) << i;
  }
  ASSERT_TRUE(waitFor(10.0, [&] { return diag_count_ > 0 && diagValue("scans published") > 0; }));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(diag_level_, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(diagValue("checksum errors"), 0);
  EXPECT_EQ(diag_.at("serial"), "H0614967");  // the classic profile, switched from SCIP 1.1
}

TEST_F(UrgRos, CorruptScansAreNeverPublishedAndAreCounted)
{
  ASSERT_TRUE(waitFor(40.0, [&] { return scans_.size() >= 40; }));
  long published = 0, dropped = 0;
  // A diagnostics snapshot, then every scan it counts as published must have arrived.
  const int seen = diag_count_;
  ASSERT_TRUE(waitFor(10.0, [&] { return diag_count_ > seen + 1; }));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    published = diagValue("scans published");
    dropped = diagValue("checksum errors");
  }
  // The snapshot counted P published and C dropped scans: the emulator's first P + C scans. So the
  // first P published scans all lie among them and the next published one lies beyond them.
  ASSERT_TRUE(waitFor(5.0, [&] { return static_cast<long>(scans_.size()) > published; }));
  std::vector<sensor_msgs::LaserScan> scans;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scans.assign(scans_.begin(), scans_.begin() + published + 1);
  }
  EXPECT_GT(dropped, 0);
  const auto truth = readTruth(truth_file_);
  ASSERT_GE(static_cast<long>(truth.size()), published + dropped);
  const auto idx = matchAll(scans, truth);  // no published scan differs from what was measured
  ASSERT_EQ(static_cast<long>(idx.size()), published + 1);
  for (std::size_t i = 1; i < idx.size(); ++i)
    EXPECT_GT(idx[i], idx[i - 1]);
  EXPECT_LE(idx[published - 1], published + dropped - 1);
  EXPECT_GE(idx[published], published + dropped);
}

TEST_F(UrgRos, FaultyLinkPublishesOnlyTrueScans)
{
  // Stuck streaming at open, the VV quirk, truncated replies and garbage: every published scan is
  // still exactly a measured one, and the faults are counted.
  ASSERT_TRUE(waitFor(60.0, [&] { return scans_.size() >= 40; }));
  std::vector<sensor_msgs::LaserScan> scans;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scans = scans_;
  }
  const auto idx = matchAll(scans, readTruth(truth_file_));
  ASSERT_EQ(idx.size(), scans.size());
  for (std::size_t i = 1; i < idx.size(); ++i)
    EXPECT_GT(idx[i], idx[i - 1]);
  ASSERT_TRUE(waitFor(10.0, [&] { return diagValue("protocol errors") + diagValue("checksum errors") > 0; }));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(diag_.at("serial"), "H1620274");  // VV parsed despite the quirk (UG01 profile)
}

TEST_F(UrgRos, UnplugAndReplugIsRecovered)
{
  ASSERT_TRUE(waitFor(30.0, [&] { return scans_.size() >= 10; }));
  {
    std::ofstream fifo(control_fifo_);
    fifo << "unplug urg 1.5\n";
  }
  // A gap in the stream shows the unplug happened.
  std::size_t before = 0;
  ASSERT_TRUE(waitFor(10.0, [&] {
    for (std::size_t i = 1; i < receipts_.size(); ++i)
      if ((receipts_[i] - receipts_[i - 1]).toSec() > 1.0)
      {
        before = i;
        return true;
      }
    return false;
  })) << "the stream never stopped";
  ASSERT_TRUE(waitFor(20.0, [&] { return scans_.size() >= before + 10; })) << "the stream did not resume";
  ASSERT_TRUE(waitFor(10.0, [&] { return diagValue("reconnects") >= 1; }));
  std::vector<sensor_msgs::LaserScan> scans;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scans = scans_;
    EXPECT_GE(diagValue("io errors"), 1);
  }
  const auto idx = matchAll(scans, readTruth(truth_file_));
  ASSERT_EQ(idx.size(), scans.size());
  for (std::size_t i = 1; i < scans.size(); ++i)
    EXPECT_GT(scans[i].header.stamp, scans[i - 1].header.stamp);
}

TEST_F(UrgRos, StopAndScanSweepPublishesOneScanPerAngle)
{
  const std::vector<double> angles = {-0.1, -0.05, 0.0, 0.05, 0.1};
  ASSERT_TRUE(waitFor(60.0, [&] { return !sweeps_.empty(); })) << "no sweep message";
  ros::WallDuration(1.0).sleep();
  std::vector<sensor_msgs::LaserScan> scans;
  std::vector<sensor_msgs::JointState> joints;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ASSERT_EQ(sweeps_.size(), 1u) << "sweep_on_start without continuous_sweeps sweeps once";
    scans = scans_;
    joints = joints_;
    const auto& sw = sweeps_.front();
    EXPECT_EQ(sw.sweep_id, 0u);
    EXPECT_EQ(sw.scan_count, angles.size());
    EXPECT_NEAR(sw.tilt_min_rad, -0.1, 1e-9);
    EXPECT_NEAR(sw.tilt_max_rad, 0.1, 1e-9);
    ASSERT_EQ(scans.size(), angles.size());
    EXPECT_EQ(sw.start_stamp, scans.front().header.stamp);
    EXPECT_EQ(sw.end_stamp, scans.back().header.stamp + ros::Duration(scans.back().scan_time));
  }
  // While each scan was measured (first to last ray), the servo stood at that scan's angle. The
  // sweep starts with the nodes, so this test's joint_states subscription may connect only after
  // the first scan: scans measured before the first joint_states received cannot be checked.
  ASSERT_FALSE(joints.empty());
  std::size_t checked = 0;
  for (std::size_t k = 0; k < scans.size(); ++k)
  {
    const ros::Time from = scans[k].header.stamp;
    const ros::Time to = from + ros::Duration(scans[k].time_increment * (scans[k].ranges.size() - 1));
    if (from < joints.front().header.stamp)
      continue;
    ++checked;
    // From the last joint state before the first ray to the first one after the last ray (tf
    // interpolates between them; under sanitizers the simulator's telemetry can pause for a whole
    // scan while it computes one), every joint state reports the scan's angle.
    const auto after_from =
        std::find_if(joints.begin(), joints.end(), [&](const auto& js) { return js.header.stamp > from; });
    const auto after_to = std::find_if(after_from, joints.end(), [&](const auto& js) { return js.header.stamp >= to; });
    ASSERT_NE(after_to, joints.end()) << "scan " << k;
    for (auto js = std::prev(after_from); js != std::next(after_to); ++js)
      EXPECT_NEAR(js->position.at(0), angles[k], 0.01) << "scan " << k << " taken while tilting";
    // robot_state_publisher passes on at most one joint state per 20 ms (its default): the servo
    // must still stand there in the first one that late, so tf has it after the last ray.
    const ros::Time held = to + ros::Duration(0.02);
    const auto after =
        std::find_if(joints.begin(), joints.end(), [&](const auto& js) { return js.header.stamp >= held; });
    ASSERT_NE(after, joints.end());
    EXPECT_NEAR(after->position.at(0), angles[k], 0.01) << "scan " << k << ": the next move leaks into its rays";
  }
  EXPECT_GE(checked, angles.size() - 2);
  // start_sweep runs the next sweep, downwards from where the last one ended.
  ros::ServiceClient client = nh_.serviceClient<std_srvs::Trigger>("start_sweep");
  ASSERT_TRUE(client.waitForExistence(ros::Duration(5.0)));
  std_srvs::Trigger trigger;
  ASSERT_TRUE(client.call(trigger));
  EXPECT_TRUE(trigger.response.success);
  ASSERT_TRUE(waitFor(60.0, [&] { return sweeps_.size() >= 2; }));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(sweeps_[1].sweep_id, 1u);
  EXPECT_EQ(sweeps_[1].scan_count, angles.size());
  EXPECT_EQ(scans_.size(), 2 * angles.size());
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "urg_rostest");
  return RUN_ALL_TESTS();
}
