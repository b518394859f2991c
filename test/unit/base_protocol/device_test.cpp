#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "rover_turn_assist/base_protocol/device.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/sim/c167_emulator.h"

namespace bp = rover_turn_assist::base_protocol;
using rover_turn_assist::common::PtyMaster;
using rover_turn_assist::common::SerialPort;
using rover_turn_assist::sim::C167Emulator;

namespace
{
double nowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The C167 emulator served on the master side of a pty, pumped in real time like rover_sim does.
class PtyC167
{
public:
  PtyC167()
    : geometry_(rover_turn_assist::common::vehicleGeometryFromUrdfFile(RTA_SOURCE_DIR "/urdf/outdoor_merlin.urdf")),
      master_(std::make_unique<PtyMaster>("/tmp/rta_c167_device_test_" + std::to_string(::getpid()))),
      emu_(geometry_, nullptr, rover_turn_assist::sim::C167Options(), rover_turn_assist::sim::Pose2{}, nowS())
  {
    thread_ = std::thread([this] { pump(); });
  }
  ~PtyC167() { unplug(); }
  std::string path() const { return link_; }
  /// Close the master: the host sees a hang-up.
  void unplug()
  {
    stop_ = true;
    if (thread_.joinable())
      thread_.join();
    master_.reset();
  }
  rover_turn_assist::sim::RoverTruth truth()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return emu_.truth();
  }
  /// Write raw bytes to the host (line noise).
  void inject(const std::string& bytes)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    master_->writeAll(bytes);
  }

private:
  void pump()
  {
    char buf[256];
    while (!stop_)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const std::size_t n = master_->readSome(buf, sizeof buf);
        std::string out = emu_.receive(std::string_view(buf, n), nowS());
        out += emu_.advance(nowS());
        if (!out.empty())
          master_->writeAll(out);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  rover_turn_assist::common::VehicleGeometry geometry_;
  std::unique_ptr<PtyMaster> master_;
  std::string link_ = master_->linkPath();
  C167Emulator emu_;
  std::mutex mutex_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::unique_ptr<bp::C167Device> open(const PtyC167& c167)
{
  return std::make_unique<bp::C167Device>(std::make_unique<SerialPort>(c167.path(), 115200), 2.0);
}
}  // namespace

TEST(C167Device, HandshakeReadsTheFirmwareConstants)
{
  PtyC167 c167;
  auto dev = open(c167);
  EXPECT_EQ(dev->info().major, bp::PROTOCOL_MAJOR);
  EXPECT_NEAR(dev->info().watchdog_s, 0.3, 1e-9);
  EXPECT_EQ(dev->info().queue_capacity, 8);
}

TEST(C167Device, TelemetryArrivesWithoutErrors)
{
  PtyC167 c167;
  auto dev = open(c167);
  std::size_t received = 0;
  for (int i = 0; i < 200 && received < 10; ++i)
    received += dev->poll(0.1).telemetry.size();
  EXPECT_GE(received, 10u);
  EXPECT_EQ(dev->stats().crc_errors, 0u);
  EXPECT_EQ(dev->stats().sequence_gaps, 0u);
}

TEST(C167Device, RequestReturnsAckOrTheNack)
{
  PtyC167 c167;
  auto dev = open(c167);
  EXPECT_FALSE(dev->request(bp::Servo{-0.2}, 1.0).has_value());
  const auto nack = dev->request(bp::Drive{0.9, 0.0}, 1.0);
  ASSERT_TRUE(nack.has_value());
  EXPECT_EQ(nack->reason, static_cast<std::uint8_t>(bp::NackReason::OUT_OF_RANGE));
  EXPECT_EQ(nack->rejected_id, static_cast<std::uint8_t>(bp::MessageId::DRIVE));
  // Telemetry received while waiting is not lost.
  std::size_t received = 0;
  for (int i = 0; i < 100 && received == 0; ++i)
    received += dev->poll(0.05).telemetry.size();
  EXPECT_GT(received, 0u);
}

TEST(C167Device, SegmentDrivesTheEmulatedRover)
{
  PtyC167 c167;
  auto dev = open(c167);
  bp::Segment s;
  s.segment_id = 7;
  s.distance_m = 0.05;
  s.speed_mps = 0.1;
  ASSERT_FALSE(dev->request(s, 1.0).has_value());
  std::uint16_t completed = 0;
  for (int i = 0; i < 300 && completed != 7; ++i)
  {
    dev->send(bp::Heartbeat{});
    for (const auto& t : dev->poll(0.02).telemetry)
      completed = t.last_completed_segment_id;
  }
  EXPECT_EQ(completed, 7);
  EXPECT_NEAR(c167.truth().pose.x_m, 0.05, 1e-3);
}

TEST(C167Device, LineNoiseIsCountedNotDecoded)
{
  PtyC167 c167;
  auto dev = open(c167);
  std::string bad = bp::encodeMessage(bp::Telemetry{}, 3);
  bad[10] ^= 0x40;
  // A valid frame with a foreign sequence number is a gap (the emulator's own numbers are consecutive).
  c167.inject("\x01\x02\x03" + bad + bp::encodeFrame(0x33, 0, "") + bp::encodeMessage(bp::Ack{0x55, 0}, 200));
  for (int i = 0; i < 50 && (dev->stats().crc_errors == 0 || dev->stats().sequence_gaps == 0); ++i)
    dev->poll(0.02);
  EXPECT_GE(dev->stats().crc_errors, 1u);
  EXPECT_EQ(dev->stats().unknown_ids, 1u);
  EXPECT_GE(dev->stats().garbage_bytes, 3u);
  EXPECT_GE(dev->stats().sequence_gaps, 1u);
}

TEST(C167Device, UnplugIsAnIoError)
{
  PtyC167 c167;
  auto dev = open(c167);
  c167.unplug();
  EXPECT_THROW(
      {
        for (int i = 0; i < 100; ++i)
          dev->poll(0.05);
      },
      rover_turn_assist::IoError);
}

TEST(C167Device, SilentPortIsATimeout)
{
  PtyMaster master("/tmp/rta_c167_silent_" + std::to_string(::getpid()));
  EXPECT_THROW(bp::C167Device(std::make_unique<SerialPort>(master.linkPath(), 115200), 0.3),
               rover_turn_assist::TimeoutError);
}
