#include "rover_turn_assist/elevation/filters.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <optional>
#include <set>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/gap_fill.h"
#include "window_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
constexpr float NaNf = std::numeric_limits<float>::quiet_NaN();

/// std::isfinite in a form the compiler vectorises (false for NaN and infinity).
inline bool finite(float v)
{
  return std::fabs(v) <= std::numeric_limits<float>::max();
}

void checkSize(const GridGeometry& g, const std::vector<float>& v, const char* what)
{
  if (v.size() != g.cells())
    throw DataError(std::string("filter input '") + what + "' has " + std::to_string(v.size()) + " cells, the grid " +
                    std::to_string(g.cells()));
}

EdgeHandling edgeParam(const ParamMap& p)
{
  return p.getString("edge_handling", "inside", {"inside", "empty"}) == "empty" ? EdgeHandling::EMPTY
                                                                                : EdgeHandling::INSIDE;
}

// Hot row loops are also compiled for AVX2 and chosen at load time (the rover's CPU may lack
// it). No FMA: every version rounds alike.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define RTA_ROW_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define RTA_ROW_LOOP
#endif

RTA_ROW_LOOP int finiteCount(const float* row, int w)
{
  int n = 0;
  for (int x = 0; x < w; ++x)
    n += finite(row[x]);
  return n;
}

/// out = src where it is finite, else 0.
RTA_ROW_LOOP void finiteOrZero(const float* src, int w, float* __restrict out)
{
  for (int x = 0; x < w; ++x)
    out[x] = finite(src[x]) ? src[x] : 0.0f;
}

/// out = 1 where src is finite, else 0.
RTA_ROW_LOOP void finiteMask(const float* src, int w, float* __restrict out)
{
  for (int x = 0; x < w; ++x)
    out[x] = finite(src[x]) ? 1.0f : 0.0f;
}

/// wv = a v and wa = a where v and a are finite, else 0. @return how many are finite.
RTA_ROW_LOOP int weightedRow(const float* v, const float* a, int w, float* __restrict wv, float* __restrict wa)
{
  int n = 0;
  // Selections and arithmetic are separate loops: the compiler does not vectorise a float
  // product whose result is selected (it might trap).
  for (int x = 0; x < w; ++x)
  {
    const bool ok = finite(v[x]) & finite(a[x]);
    wv[x] = ok ? v[x] : 0.0f;
    wa[x] = ok ? a[x] : 0.0f;
    n += ok;
  }
  for (int x = 0; x < w; ++x)
    wv[x] *= wa[x];
  return n;
}

/// a = 1 / max(var, floor); an unknown variance counts as the floor.
RTA_ROW_LOOP void inverseVariance(const float* var, float floor, int w, float* __restrict a)
{
  for (int x = 0; x < w; ++x)
    a[x] = 1.0f / std::max(finite(var[x]) ? var[x] : floor, floor);
}

/// dst = sv / sw where src is finite and sw > 0, else NaN.
RTA_ROW_LOOP void divideKnown(const float* src, const float* sv, const float* sw, int w, float* __restrict dst)
{
  for (int x = 0; x < w; ++x)
  {
    const bool ok = finite(src[x]) & (sw[x] > 0.0f);
    dst[x] = sv[x] / (ok ? sw[x] : NaNf);
  }
}

/// dst = s sv.
RTA_ROW_LOOP void scaleRow(const float* sv, float s, int w, float* __restrict dst)
{
  for (int x = 0; x < w; ++x)
    dst[x] = s * sv[x];
}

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

/// out[x] = sum over t < n of k[t] rows[t][x], added in t order (k taken as ones if box);
/// three and five rows in one pass.
RTA_ROW_LOOP void weightedRows(const float* const* rows, const float* k, int n, bool box, int w, float* __restrict out)
{
  if (n == 3)
  {
    const float *__restrict a = rows[0], *__restrict b = rows[1], *__restrict c = rows[2];
    if (box)
      for (int x = 0; x < w; ++x)
        out[x] = a[x] + b[x] + c[x];
    else
      for (int x = 0; x < w; ++x)
        out[x] = k[0] * a[x] + k[1] * b[x] + k[2] * c[x];
    return;
  }
  if (n == 5)
  {
    const float *__restrict a = rows[0], *__restrict b = rows[1], *__restrict c = rows[2], *__restrict d = rows[3],
                            *__restrict e = rows[4];
    if (box)
      for (int x = 0; x < w; ++x)
        out[x] = a[x] + b[x] + c[x] + d[x] + e[x];
    else
      for (int x = 0; x < w; ++x)
        out[x] = k[0] * a[x] + k[1] * b[x] + k[2] * c[x] + k[3] * d[x] + k[4] * e[x];
    return;
  }
  std::fill(out, out + w, 0.0f);
  for (int t = 0; t < n; ++t)
  {
    const float* __restrict in = rows[t];
    const float kk = k[t];
    if (box)
      for (int x = 0; x < w; ++x)
        out[x] += in[x];
    else
      for (int x = 0; x < w; ++x)
        out[x] += kk * in[x];
  }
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
  {
  }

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
void weightedFilter(const GridGeometry& g, const std::vector<float>& v,
                    const std::function<void(int, float*)>& weights, const std::vector<float>& kernel,
                    EdgeHandling edge, std::vector<float>& out)
{
  checkSize(g, v, "heights");
  if (kernel.empty() || kernel.size() % 2 == 0)
    throw DataError("separable filter kernel must have an odd size");
  const int w = g.width, h = g.height, r = static_cast<int>(kernel.size() / 2);
  const std::size_t W = static_cast<std::size_t>(w);
  // known[j]: finite cells of row j; full_before[j]: rows below j without an unknown cell.
  // Rows without data are skipped (their cells stay unknown); without weights, a window of full
  // rows has the same denominator everywhere inside the map, computed once. Rows are counted
  // just before the ring reads them, while they are in cache.
  std::vector<int> known(static_cast<std::size_t>(h)), full_before(static_cast<std::size_t>(h) + 1, 0);
  int counted = 0;
  auto countUpTo = [&](int last) {
    for (; counted <= last; ++counted)
    {
      const std::size_t j = static_cast<std::size_t>(counted);
      known[j] = finiteCount(v.data() + j * W, w);
      full_before[j + 1] = full_before[j] + (known[j] == w);
    }
  };
  std::vector<float> a(weights ? W : 0);
  // Numerator and denominator rows: sum k a v and sum k a over the finite cells; without
  // weights one ring each, so the denominator is only built where a window has gaps.
  std::optional<SeparableSums<2>> both;
  std::optional<SeparableSums<1>> num, den;
  std::vector<float> full_den;
  float full_scale = 0.0f;
  if (weights)
    both.emplace(w, h, kernel, [&](int j, float* const* rows) {
      weights(j, a.data());
      return weightedRow(v.data() + j * W, a.data(), w, rows[0], rows[1]) > 0;
    });
  else
  {
    num.emplace(w, h, kernel, [&](int j, float* const* rows) {
      finiteOrZero(v.data() + j * W, w, rows[0]);
      return known[static_cast<std::size_t>(j)] > 0;
    });
    den.emplace(w, h, kernel, [&](int j, float* const* rows) {
      finiteMask(v.data() + j * W, w, rows[0]);
      return known[static_cast<std::size_t>(j)] > 0;
    });
    if (h > 2 * r)
    {
      // The same sums as den gives for a window of full rows.
      SeparableSums<1> ones(w, h, kernel, [&](int, float* const* rows) {
        std::fill(rows[0], rows[0] + W, 1.0f);
        return true;
      });
      ones.row(r);
      full_den.assign(ones.sum(0), ones.sum(0) + W);
      // Away from the left and right borders that is one constant; dividing by a power of two
      // (the thesis kernel's 4) is an exact multiplication.
      int exponent = 0;
      if (w > 2 * r && std::frexp(full_den[static_cast<std::size_t>(r)], &exponent) == 0.5f)
        full_scale = 1.0f / full_den[static_cast<std::size_t>(r)];
    }
  }
  out.resize(v.size());
  const bool empty = edge == EdgeHandling::EMPTY;
  for (int y = 0; y < h; ++y)
  {
    const float* src = v.data() + y * W;
    float* dst = out.data() + y * W;
    countUpTo(std::min(h - 1, y + r));
    // Unknown cells stay unknown, so a row without data needs no sums.
    if ((empty && (y < r || y >= h - r)) || known[static_cast<std::size_t>(y)] == 0)
    {
      std::fill(dst, dst + W, NaNf);
      continue;
    }
    const float *sv, *sw;
    bool scaled = false;
    if (both)
    {
      if (!both->row(y))
      {
        std::fill(dst, dst + W, NaNf);  // every weight in the window is 0 or NaN
        continue;
      }
      sv = both->sum(0);
      sw = both->sum(1);
    }
    else
    {
      num->row(y);
      sv = num->sum(0);
      const bool inside = y >= r && y + r < h;
      if (inside && full_before[static_cast<std::size_t>(y + r + 1)] - full_before[static_cast<std::size_t>(y - r)] ==
                        2 * r + 1)
      {
        sw = full_den.data();
        scaled = full_scale > 0.0f;
      }
      else
      {
        den->row(y);
        sw = den->sum(0);
      }
    }
    if (scaled)
    {
      divideKnown(src, sv, sw, r, dst);
      scaleRow(sv + r, full_scale, w - 2 * r, dst + r);
      divideKnown(src + w - r, sv + w - r, sw + w - r, r, dst + w - r);
    }
    else
      divideKnown(src, sv, sw, w, dst);
    if (empty)
    {
      std::fill(dst, dst + std::min(r, w), NaNf);
      std::fill(dst + std::max(0, w - r), dst + W, NaNf);
    }
  }
}

/// Median of the finite values in buf[0..n) (reorders buf); NaN if n == 0.
float medianOf(float* buf, int n)
{
  if (n == 0)
    return NaNf;
  const int mid = n / 2;
  if (n <= 9)
  {
    // Every 3x3 window: Floyd's 25-comparator sorting network, padded with +inf, has no
    // data-dependent branches (nth_element's mispredict on random heights).
    static constexpr int NET[25][2] = {{0, 1}, {3, 4}, {6, 7}, {1, 2}, {4, 5}, {7, 8}, {0, 1}, {3, 4}, {6, 7},
                                       {0, 3}, {3, 6}, {0, 3}, {1, 4}, {4, 7}, {1, 4}, {2, 5}, {5, 8}, {2, 5},
                                       {1, 3}, {5, 7}, {2, 6}, {4, 6}, {2, 4}, {2, 3}, {5, 6}};
    float s[9];
    for (int i = 0; i < 9; ++i)
      s[i] = i < n ? buf[i] : std::numeric_limits<float>::infinity();
    for (const auto& c : NET)
    {
      const float lo = std::min(s[c[0]], s[c[1]]), hi = std::max(s[c[0]], s[c[1]]);
      s[c[0]] = lo;
      s[c[1]] = hi;
    }
    return n % 2 == 1 ? s[mid] : 0.5f * (s[mid - 1] + s[mid]);
  }
  std::nth_element(buf, buf + mid, buf + n);
  const float upper = buf[mid];
  if (n % 2 == 1)
    return upper;
  const float lower = *std::max_element(buf, buf + mid);
  return 0.5f * (lower + upper);
}

inline void sort3(float& a, float& b, float& c)
{
  const float lo_ab = std::min(a, b), hi_ab = std::max(a, b);
  const float lo = std::min(lo_ab, c), t = std::max(lo_ab, c);
  const float mid = std::min(hi_ab, t), hi = std::max(hi_ab, t);
  a = lo;
  b = mid;
  c = hi;
}

inline float med3(float a, float b, float c)
{
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

/// Median of the six values of sorted columns i and j: the mean of the 3rd and the 4th smallest,
/// the k-th smallest being the least max(a_p, b_q) over p + q = k (a_0 = b_0 = -inf).
float median6(const float* lo, const float* mid, const float* hi, int i, int j)
{
  const float a0 = lo[i], a1 = mid[i], a2 = hi[i], b0 = lo[j], b1 = mid[j], b2 = hi[j];
  const float third = std::min(std::min(a2, b2), std::min(std::max(a0, b1), std::max(a1, b0)));
  const float fourth = std::min(std::min(std::max(a0, b2), std::max(a1, b1)), std::max(a2, b0));
  return 0.5f * (third + fourth);
}

/// Columns (a[x], b[x], c[x]) sorted into lo <= mid <= hi; with flags, bad[x] if one is not
/// finite. (A plain bool, not a template parameter: clang cannot clone templates.)
RTA_ROW_LOOP void sortColumns(const float* a, const float* b, const float* c, int w, bool flags,
                              float* __restrict lo, float* __restrict mid, float* __restrict hi,
                              std::uint8_t* __restrict bad)
{
  for (int x = 0; x < w; ++x)
  {
    float p = a[x], q = b[x], s = c[x];
    sort3(p, q, s);
    lo[x] = p;
    mid[x] = q;
    hi[x] = s;
  }
  if (flags)
    for (int x = 0; x < w; ++x)
      bad[x] = !(finite(a[x]) & finite(b[x]) & finite(c[x]));
}

/// 3x3 medians from sorted columns for 0 < x < w-1; redo[x] at both ends and, with flags,
/// where the window is not all finite.
RTA_ROW_LOOP void medianOfColumns(const float* lo, const float* mid, const float* hi, const std::uint8_t* bad, int w,
                                  bool flags, float* __restrict dst, std::uint8_t* __restrict redo)
{
  for (int x = 1; x + 1 < w; ++x)
  {
    const float l = std::max(std::max(lo[x - 1], lo[x]), lo[x + 1]);
    const float m = med3(mid[x - 1], mid[x], mid[x + 1]);
    const float u = std::min(std::min(hi[x - 1], hi[x]), hi[x + 1]);
    dst[x] = med3(l, m, u);
  }
  if (flags)
    for (int x = 1; x + 1 < w; ++x)
      redo[x] = bad[x - 1] | bad[x] | bad[x + 1];
  else
    std::fill(redo + 1, redo + w - 1, 0);
  redo[0] = 1;
  redo[w - 1] = 1;
}

int oddSizeParam(const ParamMap& p, const char* key, long def)
{
  const long size = p.getInt(key, def, 3, 51);
  if (size % 2 == 0)
    throw ConfigError(p.context() + ": parameter '" + key + "' = " + std::to_string(size) + " must be odd");
  return static_cast<int>(size);
}

// ---------------------------------------------------------------------------------------------
class MeanFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"size", "edge_handling"});
    kernel_.assign(static_cast<std::size_t>(oddSizeParam(p, "size", 3)), 1.0f);
    edge_ = edgeParam(p);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    separableWeightedFilter(map.geometry(), in, {}, kernel_, edge_, out);
  }

private:
  std::vector<float> kernel_{1.0f, 1.0f, 1.0f};
  EdgeHandling edge_ = EdgeHandling::INSIDE;
};

class MedianFilterImpl : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"size", "edge_handling"});
    size_ = oddSizeParam(p, "size", 3);
    edge_ = edgeParam(p);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    medianFilter(map.geometry(), in, size_, edge_, out);
  }

private:
  int size_ = 3;
  EdgeHandling edge_ = EdgeHandling::INSIDE;
};

/// Thesis Table 3.2: [1/4 1/2 1/4; 1/2 1 1/2; 1/4 1/2 1/4] = outer([1/2 1 1/2]) normalised.
const std::vector<float> THESIS_KERNEL_1D{0.5f, 1.0f, 0.5f};

class ConvolutionFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"edge_handling"});
    edge_ = edgeParam(p);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    separableWeightedFilter(map.geometry(), in, {}, THESIS_KERNEL_1D, edge_, out);
  }

private:
  EdgeHandling edge_ = EdgeHandling::INSIDE;
};

/// Thesis 3.4.4: w = k(i,j) / sigma^2(x+i, y+j); the distance attenuation k is the kernel of
/// Table 3.2, which is separable, so the whole filter is a separable weighted convolution.
class WeightedConvolutionFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"variance_layer", "min_variance_m2", "edge_handling"});
    variance_layer_ = p.getString("variance_layer", layer::VARIANCE, {layer::VARIANCE, layer::ESTIMATE_VARIANCE});
    min_variance_m2_ = static_cast<float>(p.getDouble("min_variance_m2", 1.0e-4, 1.0e-12, 1.0));
    edge_ = edgeParam(p);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    const auto& var = map.layer(variance_layer_);
    checkSize(map.geometry(), var, variance_layer_.c_str());
    const std::size_t w = static_cast<std::size_t>(map.geometry().width);
    const float floor = min_variance_m2_;
    weightedFilter(
        map.geometry(), in,
        // Single-point cells have zero spread: the floor keeps their weight finite.
        [&](int j, float* a) { inverseVariance(var.data() + j * w, floor, static_cast<int>(w), a); },
        THESIS_KERNEL_1D, edge_, out);
  }

private:
  std::string variance_layer_ = layer::VARIANCE;
  float min_variance_m2_ = 1.0e-4f;
  EdgeHandling edge_ = EdgeHandling::INSIDE;
};

/// Cai et al. (thesis 2.1.2): a cell whose height above the window minimum exceeds ratio x the
/// sum over the 5x5 window is a pulse and becomes the mean of the other cells. Heights are
/// taken relative to the window minimum so the test also works below the map datum.
class SpikeMedian5x5Filter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"ratio", "min_spike_m", "min_neighbours"});
    ratio_ = p.getDouble("ratio", 0.5, 0.01, 1.0);
    min_spike_m_ = p.getDouble("min_spike_m", 0.03, 0.0, 10.0);
    min_neighbours_ = static_cast<int>(p.getInt("min_neighbours", 8, 1, 24));
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    const auto& g = map.geometry();
    checkSize(g, in, "heights");
    out = in;
    const int w = g.width, h = g.height;
    const std::size_t W = static_cast<std::size_t>(w);
    // Float window sums and minima find the candidates; the rule itself is then applied to
    // them exactly (double sums in window order). The margins cover the float rounding.
    thread_local std::vector<float> low;
    detail::windowMin(in, w, h, 2, low);
    const std::vector<float> box(5, 1.0f);
    SeparableSums<3> sums(w, h, box, [&](int j, float* const* rows) {
      const float* src = in.data() + j * W;
      int n = 0;
      for (std::size_t x = 0; x < W; ++x)
      {
        const bool ok = finite(src[x]);
        rows[0][x] = ok ? src[x] : 0.0f;
        rows[1][x] = ok ? 1.0f : 0.0f;
        rows[2][x] = ok ? std::fabs(src[x]) : 0.0f;
        n += ok;
      }
      return n > 0;
    });
    const float min_spike = static_cast<float>(min_spike_m_ * (1.0 - 1e-5));
    const float ratio = static_cast<float>(ratio_);
    const float min_n = static_cast<float>(min_neighbours_ + 1);
    std::vector<std::uint8_t> flag(W);
    for (int y = 0; y < h; ++y)
    {
      const float* src = in.data() + y * W;
      if (finiteCount(src, w) == 0 || !sums.row(y))
        continue;
      const float* s = sums.sum(0);
      const float* n = sums.sum(1);
      const float* a = sums.sum(2);
      const float* mn = low.data() + y * W;
      for (std::size_t x = 0; x < W; ++x)
      {
        const float rel_c = src[x] - mn[x];
        const float rel_sum = s[x] - n[x] * mn[x];
        const float margin = 1e-4f * (a[x] + n[x] * std::fabs(mn[x]));
        flag[x] = finite(src[x]) & (n[x] >= min_n) & (rel_c > min_spike) & (rel_c + margin > ratio * rel_sum);
      }
      forFlagged(flag.data(), w, [&](int x) { applyExact(in, w, h, x, y, out); });
    }
  }

private:
  void applyExact(const std::vector<float>& in, int w, int h, int x, int y, std::vector<float>& out) const
  {
    const float c = in[static_cast<std::size_t>(y) * w + x];
    double sum = 0.0, mn = c;
    int n = 0;
    for (int j = std::max(0, y - 2); j <= std::min(h - 1, y + 2); ++j)
      for (int i = std::max(0, x - 2); i <= std::min(w - 1, x + 2); ++i)
      {
        const float v = in[static_cast<std::size_t>(j) * w + i];
        if ((i == x && j == y) || !std::isfinite(v))
          continue;
        sum += v;
        mn = std::min<double>(mn, v);
        ++n;
      }
    if (n < min_neighbours_)
      return;
    const double rel_c = c - mn;
    const double rel_sum = sum - n * mn + rel_c;
    if (rel_c > min_spike_m_ && rel_c > ratio_ * rel_sum)
      out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(sum / n);
  }

  double ratio_ = 0.5;
  double min_spike_m_ = 0.03;
  int min_neighbours_ = 8;
};

/// CAS-style (Ye & Borenstein): the point count is the certainty. A cell that disagrees with
/// the median of its certain neighbours and is much less certain than they are (a mixed pixel
/// or a sporadic return) takes that median; certain cells are never changed; an unknown cell
/// surrounded by enough certain cells gets their count-weighted mean.
class CertaintyFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"size", "min_count", "ratio", "min_deviation_m", "k_sigma", "fill", "min_fill_neighbours",
                   "min_certain_neighbours"});
    size_ = oddSizeParam(p, "size", 3);
    min_count_ = static_cast<float>(p.getInt("min_count", 3, 1, 1000000));
    ratio_ = static_cast<float>(p.getDouble("ratio", 0.5, 0.0, 1.0));
    min_deviation_m_ = static_cast<float>(p.getDouble("min_deviation_m", 0.05, 0.0, 10.0));
    k_sigma_ = static_cast<float>(p.getDouble("k_sigma", 3.0, 0.0, 100.0));
    fill_ = p.getBool("fill", true);
    min_fill_neighbours_ = static_cast<int>(p.getInt("min_fill_neighbours", 5, 1, 8));
    min_certain_neighbours_ = static_cast<int>(p.getInt("min_certain_neighbours", 5, 1, 8));
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    const auto& g = map.geometry();
    const auto& count = map.layer(layer::COUNT);
    const auto& var = map.layer(layer::VARIANCE);
    checkSize(g, in, "heights");
    checkSize(g, count, "count");
    checkSize(g, var, "variance");
    out = in;
    const int w = g.width, h = g.height;
    const std::size_t W = static_cast<std::size_t>(w);
    const int fill_min = min_fill_neighbours_ * (size_ * size_ - 1) / 8;
    const int certain_min = min_certain_neighbours_ * (size_ * size_ - 1) / 8;
    // Window counts of the certain cells and sums of their counts pick the cells the rule can
    // change (most cells: certain, or too few certain neighbours); the rule is then applied to
    // those exactly. The count sums are exact in float below 2^24; the 1e-3 margin covers more.
    const std::vector<float> box(static_cast<std::size_t>(size_), 1.0f);
    const float min_count = min_count_;
    SeparableSums<2> sums(w, h, box, [&](int j, float* const* rows) {
      const float* hj = in.data() + j * W;
      const float* cj = count.data() + j * W;
      int n = 0;
      for (std::size_t x = 0; x < W; ++x)
      {
        const bool certain = finite(hj[x]) & (cj[x] >= min_count);
        rows[0][x] = certain ? 1.0f : 0.0f;
        rows[1][x] = certain ? cj[x] : 0.0f;
        n += certain;
      }
      return n > 0;
    });
    const float ratio_margin = ratio_ * (1.0f + 1e-3f);
    const float fill_n = fill_ ? static_cast<float>(fill_min) : std::numeric_limits<float>::infinity();
    const float certain_n = static_cast<float>(certain_min);
    std::vector<std::uint8_t> flag(W);
    std::vector<float> own_n(W), own_c(W), buf(static_cast<std::size_t>(size_ * size_));
    for (int y = 0; y < h; ++y)
    {
      if (!sums.row(y))
        continue;  // no certain cell near this row: nothing to correct or fill from
      const float* hy = in.data() + y * W;
      const float* cy = count.data() + y * W;
      const float* sn = sums.sum(0);
      const float* sc = sums.sum(1);
      float* __restrict n = own_n.data();      // certain neighbours (the centre taken out)
      float* __restrict c_avg = own_c.data();  // their mean count
      for (std::size_t x = 0; x < W; ++x)
      {
        const bool certain = finite(hy[x]) & (cy[x] >= min_count);
        n[x] = certain ? 1.0f : 0.0f;
        c_avg[x] = certain ? cy[x] : 0.0f;
      }
      for (std::size_t x = 0; x < W; ++x)
      {
        n[x] = sn[x] - n[x];
        c_avg[x] = (sc[x] - c_avg[x]) / n[x];
      }
      for (std::size_t x = 0; x < W; ++x)
      {
        const bool known = finite(hy[x]);
        const bool untouched = (cy[x] >= min_count) & (cy[x] >= ratio_margin * c_avg[x]);
        flag[x] = (known & (n[x] >= certain_n) & !untouched) | (!known & (n[x] >= fill_n));
      }
      forFlagged(flag.data(), w, [&](int x) { applyExact(in, count, var, w, h, x, y, buf.data(), out); });
    }
  }

private:
  void applyExact(const std::vector<float>& in, const std::vector<float>& count, const std::vector<float>& var, int w,
                  int h, int x, int y, float* buf, std::vector<float>& out) const
  {
    const int r = size_ / 2;
    const std::size_t c = static_cast<std::size_t>(y) * w + x;
    auto certain = [&](std::size_t i) { return std::isfinite(in[i]) && count[i] >= min_count_; };
    int n = 0;
    double csum = 0.0, wsum = 0.0, whsum = 0.0;
    for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j)
      for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        if (k == c || !certain(k))
          continue;
        buf[n++] = in[k];
        csum += count[k];
        wsum += count[k];
        whsum += static_cast<double>(count[k]) * in[k];
      }
    if (!std::isfinite(in[c]))
    {
      if (fill_ && n >= min_fill_neighbours_ * (size_ * size_ - 1) / 8)
        out[c] = static_cast<float>(whsum / wsum);
      return;
    }
    // Only a cell mostly surrounded by certain cells is judged by them: a sparse cell next
    // to a densely hit face (few certain neighbours) is not a phantom of that face.
    if (n < min_certain_neighbours_ * (size_ * size_ - 1) / 8)
      return;
    const float c_avg = static_cast<float>(csum / n);
    if (count[c] >= ratio_ * c_avg && count[c] >= min_count_)
      return;  // certain cells are left untouched
    const float m = medianOf(buf, n);
    const float sigma = std::isfinite(var[c]) ? std::sqrt(std::max(var[c], 0.0f)) : 0.0f;
    if (std::fabs(in[c] - m) > std::max(k_sigma_ * sigma, min_deviation_m_))
      out[c] = m;
  }

  int size_ = 3;
  float min_count_ = 3.0f;
  float ratio_ = 0.5f;
  float min_deviation_m_ = 0.05f;
  float k_sigma_ = 3.0f;
  bool fill_ = true;
  int min_fill_neighbours_ = 5;
  int min_certain_neighbours_ = 5;
};

/// Fills enclosed unknown regions no larger than max_hole_area_m2 by float onion-peel
/// averaging from their rim inward (no 8-bit round trip). Regions touching the map border
/// are unexplored, not holes, and stay unknown.
class FillHolesFilter : public MapFilter
{
public:
  void configure(const ParamMap& p) override
  {
    p.requireOnly({"max_hole_area_m2"});
    max_hole_area_m2_ = p.getDouble("max_hole_area_m2", 0.0025, 0.0, 100.0);
  }
  void apply(const ElevationMap& map, const std::vector<float>& in, std::vector<float>& out) const override
  {
    const auto& g = map.geometry();
    checkSize(g, in, "heights");
    out = in;
    const int w = g.width, h = g.height;
    const std::size_t max_cells =
        static_cast<std::size_t>(std::floor(max_hole_area_m2_ / (g.resolution_m * g.resolution_m) + 1e-9));
    std::vector<std::uint8_t> seen(in.size(), 0);
    std::vector<std::size_t> component, frontier;
    std::vector<float> next;
    for (std::size_t start = 0; start < in.size(); ++start)
    {
      if (seen[start] || std::isfinite(in[start]))
        continue;
      component.clear();
      bool border = false;
      std::deque<std::size_t> queue{start};
      seen[start] = 1;
      while (!queue.empty())
      {
        const std::size_t c = queue.front();
        queue.pop_front();
        component.push_back(c);
        const int x = static_cast<int>(c % w), y = static_cast<int>(c / w);
        if (x == 0 || y == 0 || x == w - 1 || y == h - 1)
          border = true;
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k)
        {
          const int nx = x + dx[k], ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h)
            continue;
          const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
          if (!seen[n] && !std::isfinite(in[n]))
          {
            seen[n] = 1;
            queue.push_back(n);
          }
        }
      }
      if (border || component.size() > max_cells)
        continue;
      // Peel: every pass fills the hole cells that touch known cells with their mean.
      while (!component.empty())
      {
        frontier.clear();
        next.clear();
        std::vector<std::size_t> remaining;
        for (std::size_t c : component)
        {
          const int x = static_cast<int>(c % w), y = static_cast<int>(c / w);
          double sum = 0.0;
          int n = 0;
          for (int j = y - 1; j <= y + 1; ++j)
            for (int i = x - 1; i <= x + 1; ++i)
            {
              const float v = out[static_cast<std::size_t>(j) * w + i];
              if (std::isfinite(v))
              {
                sum += v;
                ++n;
              }
            }
          if (n > 0)
          {
            frontier.push_back(c);
            next.push_back(static_cast<float>(sum / n));
          }
          else
            remaining.push_back(c);
        }
        for (std::size_t k = 0; k < frontier.size(); ++k)
          out[frontier[k]] = next[k];
        component.swap(remaining);
      }
    }
  }

private:
  double max_hole_area_m2_ = 0.0025;
};

template <class T>
FilterFactory factory()
{
  return [] { return std::unique_ptr<MapFilter>(new T()); };
}
}  // namespace

void separableWeightedFilter(const GridGeometry& g, const std::vector<float>& v, const std::vector<float>& a,
                             const std::vector<float>& kernel, EdgeHandling edge, std::vector<float>& out)
{
  if (!a.empty())
    checkSize(g, a, "weights");
  const std::size_t w = static_cast<std::size_t>(g.width);
  std::function<void(int, float*)> weights;
  if (!a.empty())
    weights = [&](int j, float* row) { std::copy_n(a.data() + j * w, w, row); };
  weightedFilter(g, v, weights, kernel, edge, out);
}

void medianFilter(const GridGeometry& g, const std::vector<float>& v, int size, EdgeHandling edge,
                  std::vector<float>& out)
{
  checkSize(g, v, "heights");
  if (size < 1 || size % 2 == 0)
    throw DataError("median size must be odd");
  const int w = g.width, h = g.height, r = size / 2;
  const std::size_t W = static_cast<std::size_t>(w);
  out.resize(v.size());
  std::vector<float> buf(static_cast<std::size_t>(size * size));
  // Median of the finite values of the cropped window; NaN for an unknown centre.
  auto general = [&](int x, int y) {
    if (!std::isfinite(v[static_cast<std::size_t>(y) * w + x]))
      return NaNf;
    int n = 0;
    for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j)
      for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i)
      {
        const float q = v[static_cast<std::size_t>(j) * w + i];
        if (std::isfinite(q))
          buf[static_cast<std::size_t>(n++)] = q;
      }
    return medianOf(buf.data(), n);
  };
  std::vector<int> known(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    known[static_cast<std::size_t>(y)] = finiteCount(v.data() + y * W, w);
  std::vector<float> lo(W), mid(W), hi(W);
  std::vector<std::uint8_t> col_bad(W), redo(W);
  for (int y = 0; y < h; ++y)
  {
    float* dst = out.data() + y * W;
    const float* src = v.data() + y * W;
    if ((edge == EdgeHandling::EMPTY && (y < r || y >= h - r)) || known[static_cast<std::size_t>(y)] == 0)
    {
      std::fill(dst, dst + W, NaNf);
      continue;
    }
    if (size == 3 && W >= 3 && y >= 1 && y < h - 1)
    {
      // Sort each column of three, then the 3x3 median is the median of (max of the lows,
      // median of the middles, min of the highs). Windows with a non-finite cell are redone;
      // three full rows have none.
      const bool full = known[y - 1] == w && known[y] == w && known[y + 1] == w;
      sortColumns(src - W, src, src + W, w, !full, lo.data(), mid.data(), hi.data(), col_bad.data());
      medianOfColumns(lo.data(), mid.data(), hi.data(), col_bad.data(), w, !full, dst, redo.data());
      if (full)
      {
        // The ends have two sorted columns: their 3rd and 4th smallest values.
        dst[0] = median6(lo.data(), mid.data(), hi.data(), 0, 1);
        dst[W - 1] = median6(lo.data(), mid.data(), hi.data(), w - 2, w - 1);
        redo[0] = redo[W - 1] = 0;
      }
    }
    else
      std::fill(redo.begin(), redo.end(), 1);
    forFlagged(redo.data(), w, [&](int x) { dst[x] = general(x, y); });
  }
  if (edge == EdgeHandling::EMPTY)
    for (int y = r; y < h - r; ++y)
    {
      float* dst = out.data() + y * W;
      std::fill(dst, dst + std::min(r, w), NaNf);
      std::fill(dst + std::max(0, w - r), dst + W, NaNf);
    }
}

void FilterRegistry::add(const std::string& type, FilterFactory make)
{
  if (!factories_.emplace(type, std::move(make)).second)
    throw ConfigError("filter type '" + type + "' is registered twice");
}

std::unique_ptr<MapFilter> FilterRegistry::create(const std::string& type) const
{
  auto it = factories_.find(type);
  if (it == factories_.end())
  {
    std::string known;
    for (const auto& kv : factories_)
      known += (known.empty() ? "" : ", ") + kv.first;
    throw ConfigError("unknown filter type '" + type + "' (known: " + known + ")");
  }
  return it->second();
}

std::vector<std::string> FilterRegistry::types() const
{
  std::vector<std::string> t;
  for (const auto& kv : factories_)
    t.push_back(kv.first);
  return t;
}

const FilterRegistry& builtinFilters()
{
  static const FilterRegistry registry = [] {
    FilterRegistry r;
    r.add("mean", factory<MeanFilter>());
    r.add("median", factory<MedianFilterImpl>());
    r.add("convolution", factory<ConvolutionFilter>());
    r.add("weighted_convolution", factory<WeightedConvolutionFilter>());
    r.add("spike_median_5x5", factory<SpikeMedian5x5Filter>());
    r.add("certainty", factory<CertaintyFilter>());
    r.add("fill_holes", factory<FillHolesFilter>());
    r.add("fill_gaps", makeFillGapsFilter);
    return r;
  }();
  return registry;
}

FilterChain::FilterChain(const std::vector<FilterSpec>& specs, const FilterRegistry& registry)
{
  std::set<std::string> seen;
  for (std::size_t i = 0; i < specs.size(); ++i)
  {
    const FilterSpec& s = specs[i];
    if (s.name.empty())
      throw ConfigError("filter chain entry " + std::to_string(i) + " has no name");
    if (!seen.insert(s.name).second)
      throw ConfigError("filter chain: duplicate filter name '" + s.name + "'");
    std::unique_ptr<MapFilter> f;
    try
    {
      f = registry.create(s.type);
    }
    catch (const ConfigError& e)
    {
      throw ConfigError("filter '" + s.name + "': " + e.what());
    }
    ParamMap params = s.params;
    params.setContext("filter '" + s.name + "' (" + s.type + ")");
    f->configure(params);
    names_.push_back(s.name);
    filters_.push_back(std::move(f));
  }
}

void FilterChain::apply(ElevationMap& map) const
{
  // The first filter reads the elevation layer itself; two buffers take turns after it and the
  // last result becomes the filtered layer without a copy.
  const std::vector<float>& elevation = map.layer(layer::ELEVATION);
  if (filters_.empty())
  {
    map.add(layer::FILTERED, std::vector<float>(elevation));
    return;
  }
  std::vector<float> current, next;
  filters_.front()->apply(map, elevation, current);
  for (std::size_t i = 1; i < filters_.size(); ++i)
  {
    filters_[i]->apply(map, current, next);
    current.swap(next);
  }
  map.add(layer::FILTERED, std::move(current));
}

void FilterChain::applyOne(std::size_t index, const ElevationMap& map, const std::vector<float>& in,
                           std::vector<float>& out) const
{
  filters_.at(index)->apply(map, in, out);
}
}  // namespace rover_turn_assist::elevation
