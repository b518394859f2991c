// libFuzzer target: arbitrary bytes as the sensor's output to the SCIP device (open, clock sync,
// streaming, single scans), to the line framer and parsers, and as host commands to the emulator.
// The in-memory stream's clock advances only while the device waits, so no input can hang it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "rover_turn_assist/common/byte_stream.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/codec.h"
#include "rover_turn_assist/scip/device.h"
#include "rover_turn_assist/scip/line_framer.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace
{
using namespace rover_turn_assist;

class FuzzStream : public common::ByteStream
{
public:
  FuzzStream(const std::uint8_t* data, std::size_t size, std::size_t chunk)
    : data_(reinterpret_cast<const char*>(data), size),
      chunk_(chunk)
  {}
  void write(std::string_view) override {}
  std::size_t read(char* dst, std::size_t max, double timeout_s) override
  {
    if (pos_ >= data_.size())
    {
      now_ += std::max(timeout_s, 0.001);
      return 0;
    }
    now_ += 0.0005;
    const std::size_t n = std::min({max, chunk_, data_.size() - pos_});
    std::copy_n(data_.data() + pos_, n, dst);
    pos_ += n;
    return n;
  }
  void flush() override {}
  std::string name() const override { return "fuzz"; }
  double now() const { return now_; }

private:
  std::string data_;
  std::size_t chunk_;
  std::size_t pos_ = 0;
  double now_ = 0.0;
};

void fuzzDevice(const std::uint8_t* data, std::size_t size, std::size_t chunk)
{
  FuzzStream stream(data, size, chunk);
  scip::DeviceConfig config;
  config.reply_timeout_s = 0.2;
  try
  {
    scip::Device dev(stream, config, [&stream] { return stream.now(); });
    scip::ClockOffsetEstimator clock;
    try
    {
      dev.synchronizeClock(clock);
    }
    catch (const DeviceError&)
    {}
    scip::ScanRequest request;
    request.start_step = dev.parameters().amin;
    request.end_step = std::min(dev.parameters().amax, dev.parameters().amin + 100);
    dev.startStreaming(request);
    for (int i = 0; i < 8; ++i)
    {
      try
      {
        const scip::RawScan scan = dev.readScan(0.3);
        if (clock.synchronized())
        {
          bool reset = false;
          clock.observeScan(scan.timestamp_ms, scan.host_receipt_s, reset);
        }
      }
      catch (const ChecksumError&)
      {}
      catch (const ProtocolError&)
      {}
    }
  }
  catch (const DeviceError&)
  {
    // Every failure of a device fed garbage must be one of the documented DeviceErrors.
  }
  catch (const ConfigError&)
  {
    // A fuzzed PP can make the request fall outside AMIN..AMAX.
  }
}

void fuzzParsers(const std::uint8_t* data, std::size_t size)
{
  scip::LineFramer framer(128);
  framer.feed(std::string_view(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> lines;
  std::string line;
  while (framer.pop(line))
  {
    scip::hasValidChecksum(line);
    lines.push_back(line);
  }
  scip::parseVersion(lines);
  scip::parseStatus(lines, true);
  try
  {
    scip::parseParameters(lines, true);
  }
  catch (const DeviceError&)
  {}
  std::vector<std::uint32_t> values;
  for (const auto& l : lines)
  {
    try
    {
      scip::decodeValues(l, 3, values);
    }
    catch (const DataError&)
    {}
  }
}

void fuzzEmulator(const std::uint8_t* data, std::size_t size)
{
  sim::UrgFaults faults;
  faults.checksum_corruption_rate = 0.05;
  faults.truncation_rate = 0.05;
  faults.garbage_rate = 0.05;
  sim::UrgEmulator emu(
      sim::UrgProfile::Classic, faults, [](double, sim::UrgRawScan& raw) { std::fill(raw.begin(), raw.end(), 1000); },
      0.0);
  double t = 0.0;
  for (std::size_t pos = 0; pos < size; pos += 16)
  {
    t += 0.05;
    emu.receive(std::string_view(reinterpret_cast<const char*>(data) + pos, std::min<std::size_t>(16, size - pos)), t);
  }
  emu.advance(t + 1.0);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  const std::uint8_t mode = data[0];
  ++data;
  --size;
  switch (mode % 3)
  {
    case 0: fuzzDevice(data, size, 1 + (mode >> 2)); break;
    case 1: fuzzParsers(data, size); break;
    default: fuzzEmulator(data, size); break;
  }
  return 0;
}
