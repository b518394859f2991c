// The Device over the real termios code: SerialPort on the slave of a PtyMaster whose master side
// is served by the emulator in a thread (no rover_sim needed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/scip/device.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace rover_turn_assist::scip
{
namespace
{
double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class PtyUrg
{
public:
  PtyUrg(sim::UrgProfile profile, const sim::UrgFaults& faults)
    : pty_(std::make_unique<common::PtyMaster>("/tmp/rta_scip_pty_" + std::to_string(::getpid()))),
      emu_(
          profile, faults,
          [](double, sim::UrgRawScan& raw) {
            for (std::size_t s = 0; s < raw.size(); ++s)
              raw[s] = 300 + static_cast<std::uint32_t>(s);
          },
          steadyNow())
  {
    thread_ = std::thread([this] { serve(); });
  }
  ~PtyUrg()
  {
    stop_ = true;
    thread_.join();
  }
  std::string path() const { return pty_->linkPath(); }
  // Simulated unplug: the master closes, the host sees a hang-up.
  void unplug()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pty_.reset();
  }

private:
  void serve()
  {
    char buf[256];
    while (!stop_)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pty_)
        {
          const std::size_t n = pty_->readSome(buf, sizeof buf);
          std::string out = emu_.receive(std::string_view(buf, n), steadyNow());
          if (!out.empty())
            pty_->writeAll(out);
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  std::mutex mutex_;
  std::unique_ptr<common::PtyMaster> pty_;
  sim::UrgEmulator emu_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};
}  // namespace

TEST(ScipDevicePty, ClassicSensorOpensStreamsAndHangsUpOnUnplug)
{
  PtyUrg urg(sim::UrgProfile::Classic, {});
  common::SerialPort port(urg.path(), 115200);
  Device dev(port, DeviceConfig(), steadyNow);
  EXPECT_TRUE(dev.bootedInScip11());
  EXPECT_EQ(dev.parameters().amax, 725);
  EXPECT_TRUE(dev.status().sensorWorksWell());
  ClockOffsetEstimator est;
  dev.synchronizeClock(est);
  EXPECT_TRUE(est.synchronized());
  dev.startStreaming(ScanRequest());
  for (int i = 0; i < 5; ++i)
  {
    const RawScan scan = dev.readScan(1.0);
    ASSERT_EQ(scan.values.size(), 682u);
    EXPECT_EQ(scan.values[0], 344u);
    bool reset = true;
    const double step0 = est.observeScan(scan.timestamp_ms, scan.host_receipt_s, reset);
    EXPECT_FALSE(reset);
    EXPECT_LT(step0, scan.host_receipt_s);  // measured before it was received
  }
  urg.unplug();
  EXPECT_THROW(
      {
        for (int i = 0; i < 3; ++i)
          dev.readScan(1.0);
      },
      IoError);
}

TEST(ScipDevicePty, StuckStreamingUg01IsQuietedOnOpen)
{
  sim::UrgFaults f;
  f.stuck_streaming = true;
  PtyUrg urg(sim::UrgProfile::Ug01, f);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  common::SerialPort port(urg.path(), 19200);
  Device dev(port, DeviceConfig(), steadyNow);
  EXPECT_EQ(dev.version().serial, "H1620274");
  const RawScan scan = dev.grabScan(ScanRequest());
  EXPECT_EQ(scan.values.size(), 682u);
}
}  // namespace rover_turn_assist::scip
