#include "rover_turn_assist/elevation/filters.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/gap_fill.h"

namespace rover_turn_assist::elevation
{
namespace
{
constexpr float NaNf = std::numeric_limits<float>::quiet_NaN();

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

/// Cells within r of the border become NaN (edge_handling: empty).
void blankBorder(const GridGeometry& g, int r, std::vector<float>& out)
{
  const int w = g.width, h = g.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x < r || y < r || x >= w - r || y >= h - r)
        out[static_cast<std::size_t>(y) * w + x] = NaNf;
}

/// Median of the finite values in buf[0..n) (reorders buf); NaN if n == 0.
float medianOf(float* buf, int n)
{
  if (n == 0)
    return NaNf;
  const int mid = n / 2;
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
    weights_.resize(var.size());
    // Single-point cells have zero spread: the floor keeps their weight finite.
    for (std::size_t i = 0; i < var.size(); ++i)
      weights_[i] = std::isfinite(var[i]) ? 1.0f / std::max(var[i], min_variance_m2_) : 1.0f / min_variance_m2_;
    separableWeightedFilter(map.geometry(), in, weights_, THESIS_KERNEL_1D, edge_, out);
  }

private:
  std::string variance_layer_ = layer::VARIANCE;
  float min_variance_m2_ = 1.0e-4f;
  EdgeHandling edge_ = EdgeHandling::INSIDE;
  mutable std::vector<float> weights_;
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
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        const float c = in[static_cast<std::size_t>(y) * w + x];
        if (!std::isfinite(c))
          continue;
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
          continue;
        const double rel_c = c - mn;
        const double rel_sum = sum - n * mn + rel_c;
        if (rel_c > min_spike_m_ && rel_c > ratio_ * rel_sum)
          out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(sum / n);
      }
  }

private:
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
    const int w = g.width, h = g.height, r = size_ / 2;
    std::vector<float> buf(static_cast<std::size_t>(size_ * size_));
    auto certain = [&](std::size_t i) { return std::isfinite(in[i]) && count[i] >= min_count_; };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        const std::size_t c = static_cast<std::size_t>(y) * w + x;
        int n = 0;
        double csum = 0.0, wsum = 0.0, whsum = 0.0;
        for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j)
          for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i)
          {
            const std::size_t k = static_cast<std::size_t>(j) * w + i;
            if (k == c || !certain(k))
              continue;
            buf[static_cast<std::size_t>(n++)] = in[k];
            csum += count[k];
            wsum += count[k];
            whsum += static_cast<double>(count[k]) * in[k];
          }
        if (!std::isfinite(in[c]))
        {
          if (fill_ && n >= min_fill_neighbours_ * (size_ * size_ - 1) / 8)
            out[c] = static_cast<float>(whsum / wsum);
          continue;
        }
        // Only a cell mostly surrounded by certain cells is judged by them: a sparse cell next
        // to a densely hit face (few certain neighbours) is not a phantom of that face.
        if (n < min_certain_neighbours_ * (size_ * size_ - 1) / 8)
          continue;
        const float c_avg = static_cast<float>(csum / n);
        if (count[c] >= ratio_ * c_avg && count[c] >= min_count_)
          continue;  // certain cells are left untouched
        const float m = medianOf(buf.data(), n);
        const float sigma = std::isfinite(var[c]) ? std::sqrt(std::max(var[c], 0.0f)) : 0.0f;
        if (std::fabs(in[c] - m) > std::max(k_sigma_ * sigma, min_deviation_m_))
          out[c] = m;
      }
  }

private:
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
  checkSize(g, v, "heights");
  if (!a.empty())
    checkSize(g, a, "weights");
  if (kernel.empty() || kernel.size() % 2 == 0)
    throw DataError("separable filter kernel must have an odd size");
  const int w = g.width, h = g.height, r = static_cast<int>(kernel.size() / 2);
  const std::size_t n = v.size();
  // Weighted values and weights with NaN as weight 0; then a horizontal pass and a vertical
  // pass over both, each a plain loop the compiler vectorises.
  // Scratch reused across calls: fresh pages would cost more than the filter itself.
  thread_local std::vector<float> av, aw, hv, hw;
  av.resize(n);
  aw.resize(n);
  hv.resize(n);
  hw.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float wi = a.empty() ? 1.0f : a[i];
    const bool ok = std::isfinite(v[i]) && std::isfinite(wi);
    aw[i] = ok ? wi : 0.0f;
    av[i] = ok ? wi * v[i] : 0.0f;
  }
  for (int y = 0; y < h; ++y)
  {
    const float* pv = av.data() + static_cast<std::size_t>(y) * w;
    const float* pw = aw.data() + static_cast<std::size_t>(y) * w;
    float* qv = hv.data() + static_cast<std::size_t>(y) * w;
    float* qw = hw.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x)
    {
      if (x >= r && x < w - r)
        break;
      float sv = 0.0f, sw = 0.0f;
      for (int k = -r; k <= r; ++k)
        if (x + k >= 0 && x + k < w)
        {
          sv += kernel[static_cast<std::size_t>(k + r)] * pv[x + k];
          sw += kernel[static_cast<std::size_t>(k + r)] * pw[x + k];
        }
      qv[x] = sv;
      qw[x] = sw;
    }
    for (int x = std::max(r, w - r); x < w; ++x)
    {
      float sv = 0.0f, sw = 0.0f;
      for (int k = -r; k <= r; ++k)
        if (x + k >= 0 && x + k < w)
        {
          sv += kernel[static_cast<std::size_t>(k + r)] * pv[x + k];
          sw += kernel[static_cast<std::size_t>(k + r)] * pw[x + k];
        }
      qv[x] = sv;
      qw[x] = sw;
    }
    if (w > 2 * r)
    {
      for (int x = r; x < w - r; ++x)
      {
        qv[x] = 0.0f;
        qw[x] = 0.0f;
      }
      for (int k = -r; k <= r; ++k)
      {
        const float kk = kernel[static_cast<std::size_t>(k + r)];
        for (int x = r; x < w - r; ++x)
        {
          qv[x] += kk * pv[x + k];
          qw[x] += kk * pw[x + k];
        }
      }
    }
  }
  out.resize(n);
  std::vector<float> sv(static_cast<std::size_t>(w)), sw(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y)
  {
    std::fill(sv.begin(), sv.end(), 0.0f);
    std::fill(sw.begin(), sw.end(), 0.0f);
    for (int k = -r; k <= r; ++k)
    {
      const int yy = y + k;
      if (yy < 0 || yy >= h)
        continue;
      const float kk = kernel[static_cast<std::size_t>(k + r)];
      const float* pv = hv.data() + static_cast<std::size_t>(yy) * w;
      const float* pw = hw.data() + static_cast<std::size_t>(yy) * w;
      for (int x = 0; x < w; ++x)
      {
        sv[static_cast<std::size_t>(x)] += kk * pv[x];
        sw[static_cast<std::size_t>(x)] += kk * pw[x];
      }
    }
    const float* src = v.data() + static_cast<std::size_t>(y) * w;
    float* dst = out.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x)
      dst[x] = (std::isfinite(src[x]) && sw[static_cast<std::size_t>(x)] > 0.0f)
                   ? sv[static_cast<std::size_t>(x)] / sw[static_cast<std::size_t>(x)]
                   : NaNf;
  }
  if (edge == EdgeHandling::EMPTY)
    blankBorder(g, r, out);
}

void medianFilter(const GridGeometry& g, const std::vector<float>& v, int size, EdgeHandling edge,
                  std::vector<float>& out)
{
  checkSize(g, v, "heights");
  if (size < 1 || size % 2 == 0)
    throw DataError("median size must be odd");
  const int w = g.width, h = g.height, r = size / 2;
  out.resize(v.size());
  std::vector<std::uint8_t> done(v.size(), 0);
  if (size == 3 && w >= 3 && h >= 3)
  {
    // Fast path: sort each column of three once, then the 3x3 median is the median of
    // (max of the lows, median of the middles, min of the highs). Windows with a NaN are
    // redone by the general path below.
    std::vector<float> lo(static_cast<std::size_t>(w)), mid(static_cast<std::size_t>(w)), hi(static_cast<std::size_t>(w));
    std::vector<std::uint8_t> col_nan(static_cast<std::size_t>(w));
    for (int y = 1; y < h - 1; ++y)
    {
      const float* a = v.data() + static_cast<std::size_t>(y - 1) * w;
      const float* b = a + w;
      const float* c = b + w;
      for (int x = 0; x < w; ++x)
      {
        float p = a[x], q = b[x], s = c[x];
        col_nan[static_cast<std::size_t>(x)] = std::isnan(p) | std::isnan(q) | std::isnan(s);
        sort3(p, q, s);
        lo[static_cast<std::size_t>(x)] = p;
        mid[static_cast<std::size_t>(x)] = q;
        hi[static_cast<std::size_t>(x)] = s;
      }
      float* dst = out.data() + static_cast<std::size_t>(y) * w;
      std::uint8_t* dn = done.data() + static_cast<std::size_t>(y) * w;
      for (int x = 1; x < w - 1; ++x)
      {
        const float l = std::max(std::max(lo[x - 1], lo[x]), lo[x + 1]);
        const float m = med3(mid[x - 1], mid[x], mid[x + 1]);
        const float u = std::min(std::min(hi[x - 1], hi[x]), hi[x + 1]);
        dst[x] = med3(l, m, u);
        dn[x] = !(col_nan[x - 1] | col_nan[x] | col_nan[x + 1]);
      }
    }
  }
  std::vector<float> buf(static_cast<std::size_t>(size * size));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const std::size_t c = static_cast<std::size_t>(y) * w + x;
      if (done[c])
        continue;
      if (!std::isfinite(v[c]))
      {
        out[c] = NaNf;
        continue;
      }
      int n = 0;
      for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j)
        for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i)
        {
          const float q = v[static_cast<std::size_t>(j) * w + i];
          if (std::isfinite(q))
            buf[static_cast<std::size_t>(n++)] = q;
        }
      out[c] = medianOf(buf.data(), n);
    }
  if (edge == EdgeHandling::EMPTY)
    blankBorder(g, r, out);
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
  std::vector<float> current = map.layer(layer::ELEVATION);
  std::vector<float> next;
  for (const auto& f : filters_)
  {
    f->apply(map, current, next);
    current.swap(next);
  }
  map.add(layer::FILTERED).swap(current);
}

void FilterChain::applyOne(std::size_t index, const ElevationMap& map, const std::vector<float>& in,
                           std::vector<float>& out) const
{
  filters_.at(index)->apply(map, in, out);
}
}  // namespace rover_turn_assist::elevation
