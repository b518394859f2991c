// Filter type spike_median_5x5: pulse removal after Cai et al.
#include "filter_ops.h"
#include "../window_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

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
}  // namespace

std::unique_ptr<MapFilter> filter_ops::makeSpikeMedian5x5Filter() { return std::make_unique<SpikeMedian5x5Filter>(); }
}  // namespace rover_turn_assist::elevation
