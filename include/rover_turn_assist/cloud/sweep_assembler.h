#pragma once
/// @file Gathers projected scans into one cloud per tilt sweep.
#include <cstdint>
#include <deque>
#include <vector>

#include "rover_turn_assist/cloud/scan_projection.h"

namespace rover_turn_assist::cloud
{
/// A completed sweep as announced by the driver (SweepInfo), times in ns of the ROS clock.
struct SweepSpec
{
  std::uint32_t sweep_id = 0;
  std::uint64_t start_ns = 0;    ///< stamp of the first scan
  std::uint64_t end_ns = 0;      ///< stamp of the last scan plus its scan time
  std::uint32_t scan_count = 0;  ///< scans the driver published in the sweep
};

/// A sweep's cloud. Points keep their fixed-frame coordinates; time_offset_s is relative to start_ns.
struct AssembledSweep
{
  SweepSpec spec;
  std::uint32_t scans_used = 0;  ///< scans found with start_ns <= stamp < end_ns
  std::vector<SweepPoint> points;
};

/// Buffers projected scans and emits a sweep once all of its scans arrived, or once it waited
/// Config::sweep_wait_s (scans whose transform never arrived are then missing, never guessed).
/// Not thread-safe.
class SweepAssembler
{
public:
  struct Config
  {
    double sweep_wait_s = 1.0;              ///< longest wait for a sweep's scans after its SweepSpec [s]
    std::size_t max_buffered_scans = 1000;  ///< oldest scans are discarded beyond this

    /// @throw ConfigError naming the bad value (sweep_wait_s finite and >= 0, max_buffered_scans > 0).
    void validate() const;
  };
  struct Counters
  {
    std::uint64_t scans_added = 0;
    std::uint64_t scans_late = 0;       ///< arrived after their sweep was emitted (dropped)
    std::uint64_t scans_discarded = 0;  ///< buffer overflow, or never part of an announced sweep
    std::uint64_t sweeps_complete = 0;
    std::uint64_t sweeps_incomplete = 0;  ///< emitted after the wait with scans missing
  };

  /// @throw ConfigError if sweep_wait_s < 0 or max_buffered_scans == 0.
  explicit SweepAssembler(const Config& config);

  /// One scan's points, time_offset_s relative to the scan stamp. @param stamp_ns scan stamp (first ray).
  void addScan(std::uint64_t stamp_ns, std::vector<SweepPoint> points);
  /// A sweep completed (driver's announcement), received at now_ns.
  /// @throw DataError if end_ns < start_ns.
  void addSweep(const SweepSpec& sweep, std::uint64_t now_ns);
  /// @return the sweeps that became ready, oldest first.
  std::vector<AssembledSweep> poll(std::uint64_t now_ns);

  const Counters& counters() const { return counters_; }
  std::size_t bufferedScans() const { return scans_.size(); }
  std::size_t pendingSweeps() const { return sweeps_.size(); }

private:
  struct BufferedScan
  {
    std::uint64_t stamp_ns;
    std::vector<SweepPoint> points;
  };
  struct PendingSweep
  {
    SweepSpec spec;
    std::uint64_t received_ns;
  };
  std::uint32_t countScans(const SweepSpec& spec) const;
  AssembledSweep assemble(const SweepSpec& spec);

  Config config_;
  Counters counters_;
  std::deque<BufferedScan> scans_;  ///< ordered by stamp
  std::deque<PendingSweep> sweeps_;
  bool emitted_any_ = false;
  std::uint64_t emitted_end_ns_ = 0;  ///< end of the newest emitted sweep
};
}  // namespace rover_turn_assist::cloud
