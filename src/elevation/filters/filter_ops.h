#pragma once
// Internal to the elevation filters (src/elevation/filters/): what several filters share (the
// NaN-aware row loops and parameter readers: filter_ops.cpp; window sums under a separable
// kernel; the weighted filter: separable.cpp; the median of a window: median.cpp) and the
// factory of every built-in filter (one file each), which builtinFilters() registers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "rover_turn_assist/elevation/filters.h"

namespace rover_turn_assist::elevation::filter_ops
{
constexpr float NaNf = std::numeric_limits<float>::quiet_NaN();

/// std::isfinite in a form the compiler vectorises (false for NaN and infinity).
inline bool finite(float v) { return std::fabs(v) <= std::numeric_limits<float>::max(); }

/// @throw DataError naming what if v does not have one value per cell of g.
void checkSize(const GridGeometry& g, const std::vector<float>& v, const char* what);
/// The edge_handling parameter (inside | empty, default inside).
EdgeHandling edgeParam(const ParamMap& p);
/// An odd window size in [3, 51]. @throw ConfigError if it is even or out of range.
int oddSizeParam(const ParamMap& p, const char* key, long def);

// Hot row loops are also compiled for AVX2 and chosen at load time (the rover's CPU may lack
// it). No FMA: every version rounds alike. clang cannot call such a function from another
// translation unit, so each clone set stays in one file; the two loops several filters use are
// behind the plain functions below (filter_ops.cpp).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define RTA_ROW_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define RTA_ROW_LOOP
#endif

/// How many of row[0..w) are finite.
int finiteCount(const float* row, int w);
/// out[x] = sum over t < n of k[t] rows[t][x], added in t order (k taken as ones if box);
/// three and five rows in one pass.
void weightedRows(const float* const* rows, const float* k, int n, bool box, int w, float* __restrict out);

/// Calls f(x) for every x < w with flags[x] != 0, skipping eight clear flags at a time.
template <class F>
void forFlagged(const std::uint8_t* flags, int w, F f)
{
  int x = 0;
  for (; x + 8 <= w; x += 8)
  {
    std::uint64_t word;
    std::memcpy(&word, flags + x, 8);
    if (word == 0)
      continue;
    for (int i = x; i < x + 8; ++i)
      if (flags[i])
        f(i);
  }
  for (; x < w; ++x)
    if (flags[x])
      f(x);
}

/// Window sums of C per-cell channels under a separable kernel, one output row at a time:
/// S_c(x, y) = sum over the window, cropped to the grid, of k(i) k(j) p_c(x+i, y+j). Each input
/// row is filtered horizontally once into a ring of 2r+1 rows, so the passes stay in cache and
/// rows without data are skipped. The additions run in the same order as a plain horizontal
/// then vertical pass, so results do not depend on which rows were skipped.
template <int C>
class SeparableSums
{
public:
  /// fill(j, rows) writes the C channels of input row j (w values each into rows[c]) and
  /// returns false if they are all zero.
  using Fill = std::function<bool(int, float* const*)>;

  SeparableSums(int w, int h, const std::vector<float>& kernel, Fill fill)
    : w_(w),
      h_(h),
      r_(static_cast<int>(kernel.size() / 2)),
      k_(static_cast<int>(kernel.size())),
      kernel_(kernel),
      box_(std::all_of(kernel.begin(), kernel.end(), [](float v) { return v == 1.0f; })),
      fill_(std::move(fill)),
      padded_(static_cast<std::size_t>(C) * (w + 2 * r_), 0.0f),
      ring_(static_cast<std::size_t>(C) * k_ * w),
      slot_row_(static_cast<std::size_t>(k_), -1),
      slot_used_(static_cast<std::size_t>(k_), 0),
      sums_(static_cast<std::size_t>(C) * w),
      rows_(static_cast<std::size_t>(k_)),
      weights_(static_cast<std::size_t>(k_))
  {}

  /// Sums of output row y; rows must come in increasing order (gaps allowed).
  /// @return false if no input row of the window holds data (the sums are then stale).
  bool row(int y)
  {
    const int lo = std::max(0, y - r_), hi = std::min(h_ - 1, y + r_);
    for (int j = lo; j <= hi; ++j)
    {
      const std::size_t s = static_cast<std::size_t>(j % k_);
      if (slot_row_[s] != j)
        produce(j, s);
    }
    for (int c = 0; c < C; ++c)
    {
      // Rows without data add zeros: leave them out.
      int n = 0;
      for (int j = lo; j <= hi; ++j)
        if (slot_used_[static_cast<std::size_t>(j % k_)])
        {
          rows_[static_cast<std::size_t>(n)] = ring(c, static_cast<std::size_t>(j % k_));
          weights_[static_cast<std::size_t>(n++)] = kernel_[static_cast<std::size_t>(j - y + r_)];
        }
      if (n == 0)
        return false;
      weightedRows(rows_.data(), weights_.data(), n, box_, w_, sums_.data() + static_cast<std::size_t>(c) * w_);
    }
    return true;
  }
  const float* sum(int c) const { return sums_.data() + static_cast<std::size_t>(c) * w_; }

private:
  float* ring(int c, std::size_t slot) { return ring_.data() + (static_cast<std::size_t>(c) * k_ + slot) * w_; }

  void produce(int j, std::size_t slot)
  {
    const std::size_t stride = static_cast<std::size_t>(w_ + 2 * r_);
    float* rows[C];
    for (int c = 0; c < C; ++c)
      rows[c] = padded_.data() + c * stride + r_;
    slot_row_[slot] = j;
    slot_used_[slot] = fill_(j, rows);
    if (!slot_used_[slot])
      return;
    for (int c = 0; c < C; ++c)
    {
      // padded_ is zero outside the row, so the border needs no special case.
      const float* in = padded_.data() + c * stride;
      for (int t = 0; t < k_; ++t)
        rows_[static_cast<std::size_t>(t)] = in + t;
      weightedRows(rows_.data(), kernel_.data(), k_, box_, w_, ring(c, slot));
    }
  }

  const int w_, h_, r_, k_;
  const std::vector<float>& kernel_;
  const bool box_;
  Fill fill_;
  std::vector<float> padded_, ring_;
  std::vector<int> slot_row_;
  std::vector<std::uint8_t> slot_used_;
  std::vector<float> sums_;
  std::vector<const float*> rows_;
  std::vector<float> weights_;
};

/// The weighted filter behind separableWeightedFilter; weights(j, row) writes the per-cell
/// weights a of input row j (no weights: all ones).
void weightedFilter(const GridGeometry& g, const std::vector<float>& v, const std::function<void(int, float*)>& weights,
                    const std::vector<float>& kernel, EdgeHandling edge, std::vector<float>& out);

/// Median of the finite values in buf[0..n) (reorders buf); NaN if n == 0.
float medianOf(float* buf, int n);

/// Thesis Table 3.2: [1/4 1/2 1/4; 1/2 1 1/2; 1/4 1/2 1/4] = outer([1/2 1 1/2]) normalised.
inline const std::vector<float> THESIS_KERNEL_1D{0.5f, 1.0f, 0.5f};

// The built-in filter types (one file each); fill_gaps is makeFillGapsFilter (gap_fill.h).
std::unique_ptr<MapFilter> makeMeanFilter();
std::unique_ptr<MapFilter> makeMedianFilter();
std::unique_ptr<MapFilter> makeConvolutionFilter();
std::unique_ptr<MapFilter> makeWeightedConvolutionFilter();
std::unique_ptr<MapFilter> makeSpikeMedian5x5Filter();
std::unique_ptr<MapFilter> makeCertaintyFilter();
std::unique_ptr<MapFilter> makeFillHolesFilter();
}  // namespace rover_turn_assist::elevation::filter_ops
