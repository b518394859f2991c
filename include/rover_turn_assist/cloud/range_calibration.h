#pragma once
/// @file Linear range calibration of the laser (thesis §3.3.2, eq. 3.6-3.8): true = b * mu + a.
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace rover_turn_assist::cloud
{
/// One measurement of a target at a known distance.
struct RangeSample
{
  double true_m = 0.0;      ///< true target distance y [m]
  double measured_m = 0.0;  ///< one range the laser reported for it [m]
};

/// Result of the fit y = gain * mu + offset, mu = mean of the measurements at one true distance.
struct RangeCalibration
{
  double gain = 1.0;            ///< b (dimensionless)
  double offset_m = 0.0;        ///< a [m]
  double residual_rms_m = 0.0;  ///< RMS of y_i - (b mu_i + a) over the distances [m]
  std::size_t positions = 0;    ///< distinct true distances
  std::size_t samples = 0;      ///< measurements used

  /// Corrected range [m] for a measured one [m].
  double correct(double measured_m) const { return gain * measured_m + offset_m; }
};

/// Least-squares fit (thesis eq. 3.7-3.8) on the per-distance means of the measurements.
/// Samples with equal true_m belong to one target position.
/// @throw DataError if a value is not finite, or fewer than two distinct distances (or all means equal).
RangeCalibration fitRangeCalibration(const std::vector<RangeSample>& samples);

/// Read samples in the CSV format of docs/cloud.md: one `true_m,measured_m` pair per line; blank
/// lines, lines starting with '#' and a first line `true_m,measured_m` are skipped.
/// @param source name used in error messages.
/// @throw DataError naming source and line for a malformed line.
std::vector<RangeSample> readRangeSamplesCsv(std::istream& in, const std::string& source);

/// The YAML snippet urg_tilt_scan_node loads (section `urg_tilt_scan`, keys range_gain, range_offset).
std::string rangeCalibrationYaml(const RangeCalibration& calibration);
}  // namespace rover_turn_assist::cloud
