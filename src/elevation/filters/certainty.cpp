// Filter type certainty: the point count as certainty (CAS-style).
#include "filter_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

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
}  // namespace

std::unique_ptr<MapFilter> filter_ops::makeCertaintyFilter() { return std::make_unique<CertaintyFilter>(); }
}  // namespace rover_turn_assist::elevation
