// FilterChain: the configured filters in order, elevation -> filtered.
#include <set>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/filters.h"

namespace rover_turn_assist::elevation
{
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
  map.fill_shadow_masks.clear();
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
