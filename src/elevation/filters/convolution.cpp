// Filter type convolution: the thesis kernel (Table 3.2), NaN-aware.
#include "filter_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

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
}  // namespace

std::unique_ptr<MapFilter> filter_ops::makeConvolutionFilter() { return std::make_unique<ConvolutionFilter>(); }
}  // namespace rover_turn_assist::elevation
