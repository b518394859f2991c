// FilterRegistry and the table of built-in filter types.
#include "filter_ops.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/gap_fill.h"

namespace rover_turn_assist::elevation
{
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
    r.add("mean", filter_ops::makeMeanFilter);
    r.add("median", filter_ops::makeMedianFilter);
    r.add("convolution", filter_ops::makeConvolutionFilter);
    r.add("weighted_convolution", filter_ops::makeWeightedConvolutionFilter);
    r.add("spike_median_5x5", filter_ops::makeSpikeMedian5x5Filter);
    r.add("certainty", filter_ops::makeCertaintyFilter);
    r.add("fill_holes", filter_ops::makeFillHolesFilter);
    r.add("fill_gaps", makeFillGapsFilter);
    return r;
  }();
  return registry;
}
}  // namespace rover_turn_assist::elevation
