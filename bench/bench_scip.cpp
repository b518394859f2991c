// bench_scip: decode time of a full 682-step MD reply, end-of-reply-to-LaserScan-ranges latency
// and the driver thread's CPU share at 10 Hz. Writes DEVELOPING.md's benchmark JSON (--output).
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"
#include "rover_turn_assist/scip/codec.h"
#include "rover_turn_assist/scip/device.h"
#include "rover_turn_assist/scip/range_mapping.h"
#include "rover_turn_assist/sim/urg_emulator.h"

#include "bench_stats.h"

namespace
{
using namespace rover_turn_assist;
using Clock = std::chrono::steady_clock;

double wallNow() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

double threadCpuS()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

void fillRanges(double, sim::UrgRawScan& raw)
{
  for (std::size_t s = 0; s < raw.size(); ++s)
    raw[s] = s % 50 == 0 ? 0 : static_cast<std::uint32_t>(400 + (s * 37) % 5000);
}

// Handshake through the emulator, then replay one recorded MD scan message per readScan().
class BenchStream : public common::ByteStream
{
public:
  BenchStream() : emu_(sim::UrgProfile::Ug01, {}, fillRanges, 0.0) {}
  void write(std::string_view b) override
  {
    if (!replay_)
      out_ += emu_.receive(b, now_);
  }
  std::size_t read(char* dst, std::size_t max, double timeout_s) override
  {
    if (replay_)
    {
      // One read returns the whole reply, as a 4 KB read of a USB serial port would.
      const std::size_t n = std::min(max, message_.size());
      std::copy_n(message_.data(), n, dst);
      return n;
    }
    const double end = now_ + timeout_s;
    while (out_.empty() && now_ < end)
    {
      now_ += 0.001;
      out_ += emu_.advance(now_);
    }
    const std::size_t n = std::min(max, out_.size());
    std::copy_n(out_.data(), n, dst);
    out_.erase(0, n);
    return n;
  }
  void flush() override { out_.clear(); }
  std::string name() const override { return "bench"; }
  double now() const { return now_; }
  // Record the next streamed scan message and switch to replaying it.
  void startReplay()
  {
    while (out_.find("\n\n") == std::string::npos)
    {
      now_ += 0.001;
      out_ += emu_.advance(now_);
    }
    message_ = out_.substr(0, out_.find("\n\n") + 2);
    replay_ = true;
  }
  const std::string& message() const { return message_; }

private:
  double now_ = 0.0;
  sim::UrgEmulator emu_;
  std::string out_;
  std::string message_;
  bool replay_ = false;
};

// The anchor: a straightforward decoder (getline into strings, substr per value, stoi-free).
std::vector<std::uint32_t> naiveDecode(const std::string& reply)
{
  std::istringstream in(reply);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    lines.push_back(line);
  std::string data;
  for (std::size_t i = 3; i < lines.size() && !lines[i].empty(); ++i)
  {
    const std::string body = lines[i].substr(0, lines[i].size() - 1);
    if (scip::checksum(body) != lines[i].back())
      throw DataError("sum");
    data = data + body;
  }
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i + 3 <= data.size(); i += 3)
  {
    const std::string v = data.substr(i, 3);
    std::uint32_t x = 0;
    for (const char c : v)
      x = (x << 6) | static_cast<std::uint32_t>(c - 0x30);
    out.push_back(x);
  }
  return out;
}

double us(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

// Driver thread CPU at 10 Hz over a real pty, the emulator serving it from another thread.
void cpuAt10Hz(double seconds, double& driver_pct, double& emulator_pct, int& scans)
{
  common::PtyMaster pty("/tmp/rta_bench_scip_" + std::to_string(::getpid()));
  sim::UrgEmulator emu(sim::UrgProfile::Ug01, {}, fillRanges, wallNow());
  std::atomic<bool> stop{false};
  double emu_cpu = 0.0;
  std::thread server([&] {
    const double c0 = threadCpuS();
    char buf[256];
    while (!stop)
    {
      const std::size_t n = pty.readSome(buf, sizeof buf);
      const std::string out = emu.receive(std::string_view(buf, n), wallNow());
      if (!out.empty())
        pty.writeAll(out);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    emu_cpu = threadCpuS() - c0;
  });
  common::SerialPort port(pty.linkPath(), 115200);
  scip::Device dev(port, scip::DeviceConfig(), wallNow);
  scip::ClockOffsetEstimator clock;
  dev.synchronizeClock(clock);
  dev.startStreaming(scip::ScanRequest());
  dev.readScan(1.0);  // the stream is running
  const scip::SensorParameters pp = dev.parameters();
  const scip::RangeMapping mapping;
  std::vector<float> ranges(682);
  const double w0 = wallNow(), c0 = threadCpuS();
  scans = 0;
  while (wallNow() - w0 < seconds)
  {
    const scip::RawScan scan = dev.readScan(1.0);
    bool reset = false;
    clock.observeScan(scan.timestamp_ms, scan.host_receipt_s, reset);
    for (std::size_t i = 0; i < scan.values.size(); ++i)
      ranges[i] = scip::toRep117Range(scan.values[i], pp, mapping);
    ++scans;
  }
  const double wall = wallNow() - w0;
  driver_pct = 100.0 * (threadCpuS() - c0) / wall;
  stop = true;
  server.join();
  emulator_pct = 100.0 * emu_cpu / (wallNow() - w0 + 1e-9);
}
}  // namespace

int main(int argc, char** argv)
{
  const auto cli = bench::parseArgs(argc, argv, "scip");
  if (!cli)
    return 2;
  try
  {
    BenchStream stream;
    scip::Device dev(stream, scip::DeviceConfig(), [&stream] { return stream.now(); });
    scip::ClockOffsetEstimator clock;
    dev.synchronizeClock(clock);
    dev.startStreaming(scip::ScanRequest());
    stream.startReplay();
    const std::string reply = stream.message();
    const scip::SensorParameters pp = dev.parameters();
    const scip::RangeMapping mapping;
    const int repeats = 2000;
    std::vector<double> decode, naive, publish, naive_publish;
    std::vector<float> ranges(682);
    std::size_t sink = 0;
    for (int i = 0; i < repeats; ++i)
    {
      const auto t0 = Clock::now();
      const scip::RawScan scan = dev.readScan(1.0);
      const auto t1 = Clock::now();
      bool reset = false;
      clock.observeScan(scan.timestamp_ms, scan.host_receipt_s, reset);
      for (std::size_t k = 0; k < scan.values.size(); ++k)
        ranges[k] = scip::toRep117Range(scan.values[k], pp, mapping);
      const auto t2 = Clock::now();
      const auto v = naiveDecode(reply);
      const auto t3 = Clock::now();
      for (std::size_t k = 0; k < v.size(); ++k)
        ranges[k] = scip::toRep117Range(v[k], pp, mapping);
      const auto t4 = Clock::now();
      sink += scan.values.size() + v.size() + (ranges[5] > 0 ? 1 : 0);
      decode.push_back(us(t1 - t0));
      publish.push_back(us(t2 - t0));
      naive.push_back(us(t3 - t2));
      naive_publish.push_back(us(t4 - t2));
    }
    if (sink != static_cast<std::size_t>(repeats) * (2 * 682 + 1))
      throw DataError("decoders disagree on the value count");
    double driver_pct = 0, emulator_pct = 0;
    int scans = 0;
    cpuAt10Hz(5.0, driver_pct, emulator_pct, scans);

    namespace rb = rover_turn_assist::bench;
    nlohmann::json results = nlohmann::json::array();
    results.push_back(rb::entry("decode MD 682 steps", "us", decode, "naive getline/substr decoder of the same reply",
                                rb::stats(naive).median, "<= 20 us",
                                "Device::readScan on a 2137-byte MD message delivered in one read: framing, 34 "
                                "sums, decode"));
    results.push_back(rb::entry("end of reply to ranges", "us", publish, "naive decoder + the same range conversion",
                                rb::stats(naive_publish).median, "<= 2000 us",
                                "readScan + clock mapping + REP-117 conversion of 682 rays; excludes roscpp "
                                "serialisation and transport"));
    results.push_back(rb::entry("driver thread CPU at 10 Hz", "% of one core", {driver_pct, driver_pct, driver_pct}, 1,
                                "emulator thread serving the same pty stream", emulator_pct, "< 2 %",
                                std::to_string(scans) + " scans in 5 s over a real pty (SerialPort + poll)"));
    if (!rb::writeResults("scip", results, cli->output))
      return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "bench_scip: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
