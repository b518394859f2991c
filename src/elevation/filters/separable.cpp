// The weighted NaN-aware separable convolution behind mean, convolution and weighted_convolution.
#include <optional>
#include <string>

#include "filter_ops.h"
#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
namespace filter_ops
{
namespace
{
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
}  // namespace

void weightedFilter(const GridGeometry& g, const std::vector<float>& v, const std::function<void(int, float*)>& weights,
                    const std::vector<float>& kernel, EdgeHandling edge, std::vector<float>& out)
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
      if (inside &&
          full_before[static_cast<std::size_t>(y + r + 1)] - full_before[static_cast<std::size_t>(y - r)] == 2 * r + 1)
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
}  // namespace filter_ops

void separableWeightedFilter(const GridGeometry& g, const std::vector<float>& v, const std::vector<float>& a,
                             const std::vector<float>& kernel, EdgeHandling edge, std::vector<float>& out)
{
  if (!a.empty())
    filter_ops::checkSize(g, a, "weights");
  const std::size_t w = static_cast<std::size_t>(g.width);
  std::function<void(int, float*)> weights;
  if (!a.empty())
    weights = [&](int j, float* row) { std::copy_n(a.data() + j * w, w, row); };
  filter_ops::weightedFilter(g, v, weights, kernel, edge, out);
}
}  // namespace rover_turn_assist::elevation
