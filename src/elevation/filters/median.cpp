// Filter type median and medianFilter: the NaN-aware k x k median; medianOf, shared with the
// certainty filter.
#include <string>

#include "filter_ops.h"
#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

inline void sort3(float& a, float& b, float& c)
{
  const float lo_ab = std::min(a, b), hi_ab = std::max(a, b);
  const float lo = std::min(lo_ab, c), t = std::max(lo_ab, c);
  const float mid = std::min(hi_ab, t), hi = std::max(hi_ab, t);
  a = lo;
  b = mid;
  c = hi;
}

inline float med3(float a, float b, float c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }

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
RTA_ROW_LOOP void sortColumns(const float* a, const float* b, const float* c, int w, bool flags, float* __restrict lo,
                              float* __restrict mid, float* __restrict hi, std::uint8_t* __restrict bad)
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
}  // namespace

/// Median of the finite values in buf[0..n) (reorders buf); NaN if n == 0.
float filter_ops::medianOf(float* buf, int n)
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

void medianFilter(const GridGeometry& g, const std::vector<float>& v, int size, EdgeHandling edge,
                  std::vector<float>& out)
{
  filter_ops::checkSize(g, v, "heights");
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

std::unique_ptr<MapFilter> filter_ops::makeMedianFilter() { return std::make_unique<MedianFilterImpl>(); }
}  // namespace rover_turn_assist::elevation
