// Filter type mean: the k x k box average of the finite neighbours.
#include "filter_ops.h"

namespace rover_turn_assist::elevation
{
namespace
{
using namespace filter_ops;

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
}  // namespace

std::unique_ptr<MapFilter> filter_ops::makeMeanFilter() { return std::make_unique<MeanFilter>(); }
}  // namespace rover_turn_assist::elevation
