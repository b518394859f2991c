#include "rover_turn_assist/cloud/sweep_assembler.h"

#include <algorithm>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"

namespace rover_turn_assist::cloud
{
void SweepAssembler::Config::validate() const
{
  common::requireNonNegative(sweep_wait_s, "sweep_wait_s");
  if (max_buffered_scans == 0)
    throw ConfigError("max_buffered_scans must be > 0");
}

SweepAssembler::SweepAssembler(const Config& config) : config_(config) { config.validate(); }

void SweepAssembler::addScan(std::uint64_t stamp_ns, std::vector<SweepPoint> points)
{
  if (emitted_any_ && stamp_ns < emitted_end_ns_)
  {
    ++counters_.scans_late;
    return;
  }
  ++counters_.scans_added;
  // Scans usually arrive in order; a scan delayed by the tf wait is inserted at its place.
  auto it = std::upper_bound(scans_.begin(), scans_.end(), stamp_ns,
                             [](std::uint64_t s, const BufferedScan& b) { return s < b.stamp_ns; });
  scans_.insert(it, BufferedScan{stamp_ns, std::move(points)});
  while (scans_.size() > config_.max_buffered_scans)
  {
    scans_.pop_front();
    ++counters_.scans_discarded;
  }
}

void SweepAssembler::addSweep(const SweepSpec& sweep, std::uint64_t now_ns)
{
  if (sweep.end_ns < sweep.start_ns)
    throw DataError("sweep " + std::to_string(sweep.sweep_id) + ": end stamp before start stamp");
  sweeps_.push_back(PendingSweep{sweep, now_ns});
}

std::uint32_t SweepAssembler::countScans(const SweepSpec& spec) const
{
  std::uint32_t n = 0;
  for (const auto& s : scans_)
    if (s.stamp_ns >= spec.start_ns && s.stamp_ns < spec.end_ns)
      ++n;
  return n;
}

AssembledSweep SweepAssembler::assemble(const SweepSpec& spec)
{
  AssembledSweep out;
  out.spec = spec;
  std::size_t total = 0;
  for (const auto& s : scans_)
    if (s.stamp_ns >= spec.start_ns && s.stamp_ns < spec.end_ns)
      total += s.points.size();
  out.points.reserve(total);
  while (!scans_.empty() && scans_.front().stamp_ns < spec.end_ns)
  {
    BufferedScan& s = scans_.front();
    if (s.stamp_ns >= spec.start_ns)
    {
      ++out.scans_used;
      const float shift = static_cast<float>(static_cast<double>(s.stamp_ns - spec.start_ns) * 1e-9);
      for (SweepPoint p : s.points)
      {
        p.time_offset_s += shift;
        out.points.push_back(p);
      }
    }
    else
      ++counters_.scans_discarded;  // between sweeps, or before the first announced one
    scans_.pop_front();
  }
  emitted_any_ = true;
  emitted_end_ns_ = std::max(emitted_end_ns_, spec.end_ns);
  return out;
}

std::vector<AssembledSweep> SweepAssembler::poll(std::uint64_t now_ns)
{
  std::vector<AssembledSweep> ready;
  const auto wait_ns = static_cast<std::uint64_t>(config_.sweep_wait_s * 1e9);
  // Sweeps are emitted in announcement order so that one never takes another's scans.
  while (!sweeps_.empty())
  {
    const PendingSweep& p = sweeps_.front();
    const bool complete = countScans(p.spec) >= p.spec.scan_count;
    const bool timed_out = now_ns >= p.received_ns + wait_ns;
    if (!complete && !timed_out)
      break;
    AssembledSweep a = assemble(p.spec);
    if (a.scans_used >= p.spec.scan_count)
      ++counters_.sweeps_complete;
    else
      ++counters_.sweeps_incomplete;
    ready.push_back(std::move(a));
    sweeps_.pop_front();
  }
  return ready;
}
}  // namespace rover_turn_assist::cloud
