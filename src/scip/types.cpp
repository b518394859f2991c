#include "rover_turn_assist/scip/types.h"

#include <cmath>
#include <cstdio>

namespace rover_turn_assist::scip
{
double SensorParameters::angleIncrementRad() const { return 2.0 * M_PI / ares; }
double SensorParameters::stepAngleRad(double step) const { return (step - afrt) * angleIncrementRad(); }
double SensorParameters::stepTimeS() const { return 60.0 / (static_cast<double>(scan_rpm) * ares); }
double SensorParameters::scanPeriodS() const { return 60.0 / scan_rpm; }

bool SensorParameters::plausible() const
{
  return dmin_mm > 0 && dmax_mm > dmin_mm && ares > 0 && amin >= 0 && amin <= afrt && afrt <= amax && amax < ares &&
         scan_rpm > 0;
}

bool StatusInfo::sensorWorksWell() const
{
  const auto it = fields.find("STAT");
  return it != fields.end() && it->second == "Sensor works well.";
}

int ScanRequest::valueCount() const
{
  const int c = cluster < 1 ? 1 : cluster;
  return (end_step - start_step + c) / c;
}

std::string ScanRequest::streamPrefix() const
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "M%c%04d%04d%02d%01d", two_char ? 'S' : 'D', start_step, end_step, cluster, interval);
  return buf;
}
}  // namespace rover_turn_assist::scip
