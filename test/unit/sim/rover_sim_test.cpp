// rover_sim end to end, without ROS: the simulator runs in a thread and real host drivers (the SCIP
// device and the C167 device) talk to it through its pseudo-terminals.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "rover_turn_assist/base_protocol/device.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/scip/device.h"
#include "rover_turn_assist/sim/rover_sim.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::sim;

namespace
{
double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

class RoverSimTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const std::string base = "/tmp/rta_rover_sim_test_" + std::to_string(::getpid()) + "_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name();
    options_.scene = "flat_floor";
    options_.urg_link = base + "_urg";
    options_.c167_link = base + "_c167";
    options_.truth_file = base + "_truth.txt";
    options_.scan_truth_file = base + "_scans.txt";
    options_.control_fifo = base + "_fifo";
    options_.laser.range_noise_m = 0.0;
    options_.laser.mixed_pixels = false;
  }

  void start()
  {
    sim_ = std::make_unique<RoverSim>(options_);
    thread_ = std::thread([this] { sim_->run([this] { return running_.load(); }); });
  }

  void TearDown() override
  {
    running_ = false;
    if (thread_.joinable())
      thread_.join();
    sim_.reset();
    std::remove(options_.truth_file.c_str());
    std::remove(options_.scan_truth_file.c_str());
  }

  void control(const std::string& line)
  {
    std::ofstream fifo(options_.control_fifo);
    fifo << line << "\n";
  }

  RoverSimOptions options_;
  std::unique_ptr<RoverSim> sim_;
  std::thread thread_;
  std::atomic<bool> running_{true};
};
}  // namespace

TEST_F(RoverSimTest, TiltedScanOfTheFlatFloorThroughBothLinks)
{
  start();
  base_protocol::C167Device c167(std::make_unique<common::SerialPort>(options_.c167_link, 115200), 2.0);
  base_protocol::Servo servo;
  servo.angle_rad = -0.5;
  EXPECT_FALSE(c167.request(servo, 1.0).has_value());
  // Wait (bounded) until the telemetry reports the servo at its target; heartbeats keep the
  // session (and so the telemetry) alive past the 0.3 s watchdog.
  double servo_rad = 0.0;
  for (int i = 0; i < 200 && std::abs(servo_rad + 0.5) > 1e-4; ++i)
  {
    c167.send(base_protocol::Heartbeat());
    for (const auto& t : c167.poll(0.02).telemetry)
      servo_rad = t.servo_rad;
  }
  ASSERT_NEAR(servo_rad, -0.5, 1e-4);
  for (int i = 0; i < 10; ++i)  // the residual oscillation settles
  {
    c167.send(base_protocol::Heartbeat());
    c167.poll(0.02);
  }

  common::SerialPort urg_port(options_.urg_link, 115200);
  scip::Device urg(urg_port, scip::DeviceConfig(), steadyNow);
  EXPECT_EQ(urg.parameters().amin, 44);
  const scip::RawScan scan = urg.grabScan(scip::ScanRequest());
  ASSERT_EQ(scan.values.size(), 682u);
  // The laser is 0.35 m above the floor (URDF), pitched down 0.5 rad: the front beam is 0.35 / sin 0.5.
  EXPECT_EQ(scan.values[384 - 44], static_cast<std::uint32_t>(std::round(350.0 / std::sin(0.5))));

  // The scan truth holds every generated scan with all 769 raw values; the grabbed one among them.
  std::ifstream scans(options_.scan_truth_file);
  std::string line;
  bool found = false;
  while (std::getline(scans, line))
  {
    std::istringstream in(line);
    std::uint32_t stamp = 0, v = 0;
    in >> stamp;
    std::vector<std::uint32_t> values;
    while (in >> v)
      values.push_back(v);
    ASSERT_EQ(values.size(), 769u) << line.substr(0, 40);
    if (stamp == scan.timestamp_ms)
    {
      found = true;
      EXPECT_EQ(std::vector<std::uint32_t>(values.begin() + 44, values.begin() + 726), scan.values);
    }
  }
  EXPECT_TRUE(found);

  std::ifstream truth(options_.truth_file);
  std::getline(truth, line);
  EXPECT_EQ(line.rfind("# t_s x_m y_m yaw_rad", 0), 0u);
  int rows = 0;
  double tilt = 0.0;
  while (std::getline(truth, line))
  {
    std::istringstream in(line);
    double t, x, y, yaw, z, pitch, roll, speed, steering;
    unsigned collisions = 1;
    ASSERT_TRUE(in >> t >> x >> y >> yaw >> z >> pitch >> roll >> tilt >> speed >> steering >> collisions) << line;
    EXPECT_EQ(collisions, 0u);
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_NEAR(tilt, -0.5, 1e-3);
}

TEST_F(RoverSimTest, UnplugHangsUpAndReplugsAtTheSamePath)
{
  start();
  {
    common::SerialPort port(options_.urg_link, 115200);
    scip::Device urg(port, scip::DeviceConfig(), steadyNow);
    control("unplug urg 0.5");
    // The host sees the hang-up: a read fails instead of timing out for ever.
    bool hung_up = false;
    for (int i = 0; i < 100 && !hung_up; ++i)
    {
      try
      {
        char c;
        port.read(&c, 1, 0.05);
      }
      catch (const IoError&)
      {
        hung_up = true;
      }
    }
    EXPECT_TRUE(hung_up);
  }
  EXPECT_FALSE(exists(options_.urg_link));
  for (int i = 0; i < 200 && !exists(options_.urg_link); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(exists(options_.urg_link));
  common::SerialPort port(options_.urg_link, 115200);
  scip::Device urg(port, scip::DeviceConfig(), steadyNow);
  EXPECT_EQ(urg.parameters().amax, 725);
}

TEST_F(RoverSimTest, PowerCycleOfTheC167RestartsItsClockButAnUnplugDoesNot)
{
  start();
  // The C167 clock of the first telemetry sample of a new session on the link.
  const auto firstClockMs = [this] {
    for (int i = 0; i < 200 && !exists(options_.c167_link); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    base_protocol::C167Device c167(std::make_unique<common::SerialPort>(options_.c167_link, 115200), 2.0);
    for (int i = 0; i < 50; ++i)
      for (const auto& t : c167.poll(0.02).telemetry)
        return t.time_ms;
    ADD_FAILURE() << "no telemetry";
    return 0u;
  };
  const auto waitUntilGone = [this] {
    for (int i = 0; i < 200 && exists(options_.c167_link); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  };
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::uint32_t before = firstClockMs();
  ASSERT_GE(before, 500u);  // the clock counts from the start of the simulator, before the sleep
  control("unplug c167 0.1");
  waitUntilGone();
  EXPECT_GT(firstClockMs(), before);
  // The clock restarts at the power-on, after the command: it cannot show more than the time since.
  const double commanded_s = steadyNow();
  control("powercycle c167 0.1");
  waitUntilGone();
  const std::uint32_t after = firstClockMs();
  EXPECT_LE(after, (steadyNow() - commanded_s) * 1000.0 + 1.0);  // a continuing clock shows >= 500 ms more
}

TEST_F(RoverSimTest, QuitEndsTheRunAndRemovesLinks)
{
  start();
  EXPECT_TRUE(exists(options_.urg_link));
  EXPECT_TRUE(exists(options_.c167_link));
  control("quit");
  thread_.join();
  sim_.reset();
  EXPECT_FALSE(exists(options_.urg_link));
  EXPECT_FALSE(exists(options_.c167_link));
  EXPECT_FALSE(exists(options_.control_fifo));
}

TEST_F(RoverSimTest, StartInsideAnObstacleIsRefused)
{
  options_.scene = "overhang";
  options_.has_start_pose = true;
  options_.start_pose = Pose2{2.0, -2.0, 0.0};
  EXPECT_THROW(RoverSim sim(options_), ConfigError);
  EXPECT_FALSE(exists(options_.urg_link));
  EXPECT_FALSE(exists(options_.control_fifo));
}

TEST_F(RoverSimTest, ClassicProfileBootsInScip11)
{
  options_.urg_profile = UrgProfile::Classic;
  start();
  common::SerialPort port(options_.urg_link, 115200);
  scip::Device urg(port, scip::DeviceConfig(), steadyNow);
  EXPECT_TRUE(urg.bootedInScip11());
}
