#pragma once
/// @file URG-04LX range values to REP-117 ranges (shared/reference/scip2-urg04lx.md §10).
#include <cstdint>

#include "rover_turn_assist/scip/types.h"

namespace rover_turn_assist::scip
{
/// What a raw value means.
enum class RangeKind
{
  Valid,     ///< a distance DMIN..DMAX
  NoReturn,  ///< code 0 (no usable return, "possibly at 22 m") or a value above DMAX: +Inf
  Invalid    ///< codes 1..19 (low intensity, "others", neighbour errors, ...): NaN
};

/// Linear range calibration and error-code policy.
struct RangeMapping
{
  double gain = 1.0;           ///< true = gain * measured + offset_m (thesis §3.3.2)
  double offset_m = 0.0;       ///< [m]
  bool error6_as_inf = false;  ///< map code 6 to +Inf as hokuyo_node does (default NaN: §10)
};

/// Classify a raw value (mm or error code) against PP's DMIN/DMAX.
RangeKind classifyRange(std::uint32_t raw, const SensorParameters& pp, const RangeMapping& mapping);

/// REP-117 range [m]: calibrated distance, +Inf for no return, NaN for an invalid measurement.
/// The mapping of every code: 0 -> +Inf; 1..19 -> NaN (6 -> +Inf if error6_as_inf); DMIN..DMAX ->
/// gain * raw / 1000 + offset_m; above DMAX -> +Inf.
float toRep117Range(std::uint32_t raw, const SensorParameters& pp, const RangeMapping& mapping);
}  // namespace rover_turn_assist::scip
