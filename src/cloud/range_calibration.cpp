#include "rover_turn_assist/cloud/range_calibration.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::cloud
{
RangeCalibration fitRangeCalibration(const std::vector<RangeSample>& samples)
{
  // Thesis: each target position is reduced to the mean of its measurements before the fit.
  std::map<double, std::pair<double, std::size_t>> by_distance;
  for (const auto& s : samples)
  {
    if (!std::isfinite(s.true_m) || !std::isfinite(s.measured_m))
      throw DataError("range calibration: sample values must be finite");
    auto& acc = by_distance[s.true_m];
    acc.first += s.measured_m;
    ++acc.second;
  }
  if (by_distance.size() < 2)
    throw DataError("range calibration: need samples at two or more distinct true distances, got " +
                    std::to_string(by_distance.size()));
  std::vector<double> y, mu;
  for (const auto& [d, acc] : by_distance)
  {
    y.push_back(d);
    mu.push_back(acc.first / static_cast<double>(acc.second));
  }
  const double n = static_cast<double>(y.size());
  double mu_mean = 0.0, y_mean = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i)
  {
    mu_mean += mu[i];
    y_mean += y[i];
  }
  mu_mean /= n;
  y_mean /= n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i)
  {
    sxy += (mu[i] - mu_mean) * (y[i] - y_mean);
    sxx += (mu[i] - mu_mean) * (mu[i] - mu_mean);
  }
  if (!(sxx > 1e-18))
    throw DataError("range calibration: the mean measurements do not vary, the gain is undetermined");
  RangeCalibration c;
  c.gain = sxy / sxx;                      // eq. 3.7
  c.offset_m = y_mean - c.gain * mu_mean;  // eq. 3.8
  double ss = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i)
  {
    const double e = y[i] - c.correct(mu[i]);
    ss += e * e;
  }
  c.residual_rms_m = std::sqrt(ss / n);
  c.positions = y.size();
  c.samples = samples.size();
  return c;
}

std::vector<RangeSample> readRangeSamplesCsv(std::istream& in, const std::string& source)
{
  std::vector<RangeSample> out;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line))
  {
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#')
      continue;
    if (out.empty() && line.compare(first, 15, "true_m,measured") == 0)
      continue;
    std::istringstream ss(line);
    RangeSample s;
    char comma = 0;
    std::string rest;
    if (!(ss >> s.true_m >> comma >> s.measured_m) || comma != ',' || (ss >> rest))
      throw DataError(source + ":" + std::to_string(line_no) + ": expected 'true_m,measured_m', got '" + line + "'");
    out.push_back(s);
  }
  return out;
}

std::string rangeCalibrationYaml(const RangeCalibration& c)
{
  std::ostringstream os;
  os << std::setprecision(9);
  os << "# range_calibration_tool: true = range_gain * measured + range_offset, " << c.positions << " distances, "
     << c.samples << " samples, residual RMS " << c.residual_rms_m << " m\n";
  os << "urg_tilt_scan:\n";
  os << "  range_gain: " << c.gain << "\n";
  os << "  range_offset: " << c.offset_m << "          # [m]\n";
  return os.str();
}
}  // namespace rover_turn_assist::cloud
