#include "rover_turn_assist/elevation/elevation_map.h"

#include <algorithm>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
std::vector<float>& ElevationMap::add(const std::string& name, float fill)
{
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it != names_.end())
  {
    auto& l = data_[static_cast<std::size_t>(it - names_.begin())];
    l.assign(geometry_.cells(), fill);
    return l;
  }
  names_.push_back(name);
  data_.emplace_back(geometry_.cells(), fill);
  return data_.back();
}

std::vector<float>& ElevationMap::add(const std::string& name, std::vector<float>&& data)
{
  if (data.size() != geometry_.cells())
    throw DataError("layer '" + name + "' has " + std::to_string(data.size()) + " cells, the grid " +
                    std::to_string(geometry_.cells()));
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it != names_.end())
  {
    auto& l = data_[static_cast<std::size_t>(it - names_.begin())];
    l = std::move(data);
    return l;
  }
  names_.push_back(name);
  data_.push_back(std::move(data));
  return data_.back();
}

bool ElevationMap::has(const std::string& name) const
{
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::vector<float>& ElevationMap::layer(const std::string& name)
{
  return const_cast<std::vector<float>&>(static_cast<const ElevationMap*>(this)->layer(name));
}

const std::vector<float>& ElevationMap::layer(const std::string& name) const
{
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end())
    throw DataError("elevation map has no layer '" + name + "'");
  return data_[static_cast<std::size_t>(it - names_.begin())];
}
}  // namespace rover_turn_assist::elevation
