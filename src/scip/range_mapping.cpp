#include "rover_turn_assist/scip/range_mapping.h"

#include <limits>

namespace rover_turn_assist::scip
{
RangeKind classifyRange(std::uint32_t raw, const SensorParameters& pp, const RangeMapping& mapping)
{
  if (raw >= static_cast<std::uint32_t>(pp.dmin_mm))
    return raw <= static_cast<std::uint32_t>(pp.dmax_mm) ? RangeKind::Valid : RangeKind::NoReturn;
  if (raw == 0 || (raw == 6 && mapping.error6_as_inf))
    return RangeKind::NoReturn;
  return RangeKind::Invalid;
}

float toRep117Range(std::uint32_t raw, const SensorParameters& pp, const RangeMapping& mapping)
{
  switch (classifyRange(raw, pp, mapping))
  {
    case RangeKind::Valid: return static_cast<float>(mapping.gain * (raw * 0.001) + mapping.offset_m);
    case RangeKind::NoReturn: return std::numeric_limits<float>::infinity();
    case RangeKind::Invalid: break;
  }
  return std::numeric_limits<float>::quiet_NaN();
}
}  // namespace rover_turn_assist::scip
