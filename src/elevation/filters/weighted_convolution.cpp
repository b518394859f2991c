// Filter type weighted_convolution: the variance-weighted convolution of thesis 3.4.4.
#include <string>

#include "filter_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

/// a = 1 / max(var, floor); an unknown variance counts as the floor.
RTA_ROW_LOOP void inverseVariance(const float* var, float floor, int w, float* __restrict a)
{
  for (int x = 0; x < w; ++x)
    a[x] = 1.0f / std::max(finite(var[x]) ? var[x] : floor, floor);
}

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
        [&](int j, float* a) { inverseVariance(var.data() + j * w, floor, static_cast<int>(w), a); }, THESIS_KERNEL_1D,
        edge_, out);
  }

private:
  std::string variance_layer_ = layer::VARIANCE;
  float min_variance_m2_ = 1.0e-4f;
  EdgeHandling edge_ = EdgeHandling::INSIDE;
};
}  // namespace

std::unique_ptr<MapFilter> filter_ops::makeWeightedConvolutionFilter()
{
  return std::make_unique<WeightedConvolutionFilter>();
}
}  // namespace rover_turn_assist::elevation
