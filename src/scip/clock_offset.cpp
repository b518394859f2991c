#include "rover_turn_assist/scip/clock_offset.h"

#include <cmath>
#include <limits>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/codec.h"

namespace rover_turn_assist::scip
{
namespace
{
constexpr double WRAP_S = (TIMESTAMP_MASK + 1.0) / 1000.0;  // 16777.216 s
constexpr double QUANTISATION_S = 0.001;
}  // namespace

ClockOffsetEstimator::ClockOffsetEstimator(const ClockOffsetConfig& config) : config_(config)
{
  if (config_.block_scans < 1)
    config_.block_scans = 1;
  if (config_.max_blocks < 2)
    config_.max_blocks = 2;
}

void ClockOffsetEstimator::reset() { *this = ClockOffsetEstimator(config_); }

void ClockOffsetEstimator::addSyncSample(std::uint32_t sensor_ms, double host_send_s, double host_receive_s)
{
  const double rtt = host_receive_s - host_send_s;
  if (!(rtt >= 0.0))
    return;  // a host clock that stepped backwards gives no information
  if (!have_sample_ || rtt < best_rtt_s_)
  {
    best_rtt_s_ = rtt;
    best_mid_s_ = 0.5 * (host_send_s + host_receive_s);
    best_sensor_ms_ = sensor_ms & TIMESTAMP_MASK;
    have_sample_ = true;
  }
}

void ClockOffsetEstimator::finishSync()
{
  if (!have_sample_)
    throw DataError("clock sync without any TM1 sample");
  last_sensor_s_ = best_sensor_ms_ / 1000.0;
  have_last_ = true;
  wraps_ = 0;
  offset_s_ = best_mid_s_ - last_sensor_s_;
  sync_bound_s_ = 0.5 * best_rtt_s_ + QUANTISATION_S;
  synchronized_ = true;
}

double ClockOffsetEstimator::unwrap(std::uint32_t sensor_ms, double host_s, bool& reset_detected)
{
  reset_detected = false;
  const double raw_s = (sensor_ms & TIMESTAMP_MASK) / 1000.0;
  double predicted;
  if (synchronized_)
    predicted = host_s - offset_s_ - driftCorrectionS(host_s);
  else if (have_last_)
    predicted = last_sensor_s_;
  else
    predicted = raw_s;
  const long long k = std::llround((predicted - raw_s) / WRAP_S);
  const double unwrapped = raw_s + static_cast<double>(k) * WRAP_S;
  if (synchronized_ && std::fabs(unwrapped - predicted) > config_.reset_tolerance_s)
    reset_detected = true;
  wraps_ = k;
  last_sensor_s_ = unwrapped;
  have_last_ = true;
  return unwrapped;
}

double ClockOffsetEstimator::observeScan(std::uint32_t sensor_ms, double host_receipt_s, bool& reset_detected)
{
  if (!synchronized_)
    throw DataError("scan time stamp mapped before the clock was synchronised");
  const double sensor_s = unwrap(sensor_ms, host_receipt_s, reset_detected);
  if (reset_detected)
    return sensor_s + offset_s_;
  const double latency = host_receipt_s - (sensor_s + offset_s_);
  if (block_count_ == 0 || latency < block_min_)
    block_min_ = latency;
  block_time_sum_ += host_receipt_s;
  if (++block_count_ >= config_.block_scans)
  {
    blocks_.push_back({block_time_sum_ / block_count_, block_min_});
    if (!have_reference_)
    {
      // The first block after sync defines the fixed part of the latency; later changes are drift.
      reference_latency_s_ = block_min_;
      have_reference_ = true;
    }
    while (blocks_.size() > static_cast<std::size_t>(config_.max_blocks))
      blocks_.pop_front();
    block_count_ = 0;
    block_time_sum_ = 0.0;
    refit();
  }
  return toHost(sensor_s, host_receipt_s);
}

void ClockOffsetEstimator::refit()
{
  t0_ = blocks_.front().host_s;
  if (blocks_.size() < 2)
  {
    intercept_ = blocks_.front().min_latency_s;
    slope_ = 0.0;
    have_fit_ = true;
    return;
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(blocks_.size());
  for (const Block& b : blocks_)
  {
    const double x = b.host_s - t0_;
    sx += x;
    sy += b.min_latency_s;
    sxx += x * x;
    sxy += x * b.min_latency_s;
  }
  const double den = n * sxx - sx * sx;
  slope_ = den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
  intercept_ = (sy - slope_ * sx) / n;
  have_fit_ = true;
}

double ClockOffsetEstimator::driftCorrectionS(double host_now_s) const
{
  if (!have_fit_ || !have_reference_)
    return 0.0;
  return intercept_ + slope_ * (host_now_s - t0_) - reference_latency_s_;
}

double ClockOffsetEstimator::toHost(double sensor_s, double host_now_s) const
{
  return sensor_s + offset_s_ + driftCorrectionS(host_now_s);
}
}  // namespace rover_turn_assist::scip
