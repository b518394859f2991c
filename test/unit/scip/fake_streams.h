#pragma once
// In-memory transports for the SCIP tests: a virtual clock that only advances while a reader waits.
#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "rover_turn_assist/common/byte_stream.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace rover_turn_assist::scip::test
{
/// Answers every command line the host writes with the emulator's reply; time moves in 1 ms
/// ticks while the host waits in read(), so scans stream as in real time, deterministically.
class EmulatorStream : public common::ByteStream
{
public:
  explicit EmulatorStream(sim::UrgProfile profile, const sim::UrgFaults& faults = {},
                          sim::UrgScanSource source = nullptr, double start_s = 100.0)
    : now_(start_s),
      emulator_(profile, faults, std::move(source), start_s)
  {}
  void write(std::string_view bytes) override
  {
    if (unplugged_)
      throw IoError("fake: unplugged");
    written_.append(bytes);
    out_ += emulator_.receive(bytes, now_);
  }
  std::size_t read(char* dst, std::size_t max, double timeout_s) override
  {
    if (unplugged_)
      throw IoError("fake: unplugged");
    const double deadline = now_ + std::max(timeout_s, 0.0);
    while (out_.empty() && now_ < deadline)
    {
      now_ = std::min(deadline, now_ + 0.001);
      out_ += emulator_.advance(now_);
    }
    const std::size_t n = std::min(max, out_.size());
    std::copy_n(out_.data(), n, dst);
    out_.erase(0, n);
    return n;
  }
  void flush() override { out_.clear(); }
  std::string name() const override { return "emulator"; }

  double now() const { return now_; }
  void sleep(double dt_s)
  {
    now_ += dt_s;
    out_ += emulator_.advance(now_);
  }
  void unplug() { unplugged_ = true; }
  sim::UrgEmulator& emulator() { return emulator_; }
  const std::string& written() const { return written_; }

private:
  double now_;
  sim::UrgEmulator emulator_;
  std::string out_;
  std::string written_;
  bool unplugged_ = false;
};

/// Replies to known command lines with fixed bytes (real captured replies), in chunks of
/// chunk bytes per read to exercise the line framer's carry buffer.
class ScriptedStream : public common::ByteStream
{
public:
  explicit ScriptedStream(std::size_t chunk = 7) : chunk_(chunk) {}
  void setReply(const std::string& line, std::string bytes) { replies_[line] = std::move(bytes); }
  void push(const std::string& bytes) { out_ += bytes; }
  void write(std::string_view bytes) override
  {
    for (const char c : bytes)
    {
      if (c != '\n')
      {
        line_.push_back(c);
        continue;
      }
      const auto it = replies_.find(line_);
      if (it != replies_.end())
        out_ += it->second;
      line_.clear();
    }
  }
  std::size_t read(char* dst, std::size_t max, double timeout_s) override
  {
    if (out_.empty())
    {
      now_ += std::max(timeout_s, 0.0);
      return 0;
    }
    now_ += 0.0001;
    const std::size_t n = std::min({max, out_.size(), chunk_});
    std::copy_n(out_.data(), n, dst);
    out_.erase(0, n);
    return n;
  }
  void flush() override {}
  std::string name() const override { return "scripted"; }
  double now() const { return now_; }

private:
  std::size_t chunk_;
  std::map<std::string, std::string> replies_;
  std::string line_;
  std::string out_;
  double now_ = 0.0;
};

/// The golden fixture (test/data/urg04lx/urg04lx_gd_capture_A.bin). @throw DataError if unreadable.
std::string readCapture();
}  // namespace rover_turn_assist::scip::test
