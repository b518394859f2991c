#pragma once
/// @file Maps the URG-04LX's 24-bit millisecond clock to host time (model and error bound:
/// docs/urg_timestamps.md). Host time is whatever clock the caller passes, in seconds.
#include <cstdint>
#include <deque>

namespace rover_turn_assist::scip
{
/// Tuning of the estimator.
struct ClockOffsetConfig
{
  int block_scans = 10;            ///< scans per latency block (1 s at 10 Hz)
  int max_blocks = 30;             ///< blocks in the drift fit window (30 s at 10 Hz)
  double reset_tolerance_s = 2.0;  ///< a stamp further than this from the prediction means a clock reset
};

/// host_s = sensor_s + offset + drift(host_s), sensor_s the unwrapped sensor clock.
///
/// The offset comes from TM1 round trips (the sample with the smallest round trip wins; its error
/// is at most half that round trip plus 1 ms of quantisation). Drift is tracked from scan receipt
/// times: the latency receipt - (sensor + offset) has a fixed lower bound (sweep + transfer), so a
/// least-squares line through per-block minima follows the clocks' relative rate.
class ClockOffsetEstimator
{
public:
  explicit ClockOffsetEstimator(const ClockOffsetConfig& config = ClockOffsetConfig());

  /// Forget the offset, the drift history and the wrap count (new connection, or RS).
  void reset();

  /// One TM1 exchange: the host sent TM1 at host_send_s and read the reply at host_receive_s [s].
  void addSyncSample(std::uint32_t sensor_ms, double host_send_s, double host_receive_s);
  /// Fix the offset from the samples added since reset(). @throw DataError if there are none.
  void finishSync();
  /// @return true after finishSync() and until reset().
  bool synchronized() const { return synchronized_; }

  /// Unwrapped sensor time [s] of a 24-bit stamp received at host_s: the wrap count whose
  /// candidate is nearest the prediction (the 4.66 h wrap needs no special case).
  /// @param[out] reset_detected true if no candidate lies within reset_tolerance_s of the
  ///             prediction, which means the sensor clock was reset (RS, power cycle).
  double unwrap(std::uint32_t sensor_ms, double host_s, bool& reset_detected);

  /// Record a scan for drift tracking and map its step-0 stamp to host time.
  /// @param sensor_ms the scan's 24-bit stamp; @param host_receipt_s when its last line was read [s].
  /// @param[out] reset_detected see unwrap(); when true the result is unreliable and the caller
  ///             should resynchronise.
  /// @return host time [s] of step 0. @throw DataError if not synchronized().
  double observeScan(std::uint32_t sensor_ms, double host_receipt_s, bool& reset_detected);

  /// Host time [s] of an unwrapped sensor time, with the current drift correction.
  double toHost(double sensor_s, double host_now_s) const;

  /// Offset [s] found by finishSync().
  double offsetS() const { return offset_s_; }
  /// Bound of the offset error at sync time [s]: half the best round trip + 1 ms.
  double syncErrorBoundS() const { return sync_bound_s_; }
  /// Current drift correction [s] (0 right after sync).
  double driftCorrectionS(double host_now_s) const;
  /// Estimated relative rate error of the sensor clock (host per sensor - 1), 0 until two blocks.
  double driftRate() const { return slope_; }
  /// Wraps seen since reset().
  int wraps() const { return static_cast<int>(wraps_); }

private:
  struct Block
  {
    double host_s;
    double min_latency_s;
  };
  void refit();

  ClockOffsetConfig config_;
  bool synchronized_ = false;
  double offset_s_ = 0.0;
  double sync_bound_s_ = 0.0;
  double best_rtt_s_ = 0.0;
  double best_mid_s_ = 0.0;
  std::uint32_t best_sensor_ms_ = 0;
  bool have_sample_ = false;
  bool have_last_ = false;
  double last_sensor_s_ = 0.0;
  long long wraps_ = 0;
  // Drift tracking.
  bool have_reference_ = false;
  double reference_latency_s_ = 0.0;
  int block_count_ = 0;
  double block_min_ = 0.0;
  double block_time_sum_ = 0.0;
  std::deque<Block> blocks_;
  double intercept_ = 0.0;  // latency fit: min_latency = intercept_ + slope_ * (host - t0_)
  double slope_ = 0.0;
  double t0_ = 0.0;
  bool have_fit_ = false;
};
}  // namespace rover_turn_assist::scip
