// range_calibration_tool --input samples.csv [--output snippet.yaml]
// Fits true = b * measured + a (thesis 3.3.2) and prints b, a and the residual RMS; with --output
// it writes the YAML snippet urg_tilt_scan_node loads. CSV format: docs/cloud.md.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

#include "rover_turn_assist/cloud/range_calibration.h"
#include "rover_turn_assist/common/errors.h"

namespace
{
int usage(const std::string& problem)
{
  std::cerr << "range_calibration_tool: " << problem << "\n"
            << "usage: range_calibration_tool --input SAMPLES.csv [--output SNIPPET.yaml]\n"
            << "  SAMPLES.csv: lines 'true_m,measured_m' (see docs/cloud.md)\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string input, output;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--input" || arg == "--output") && i + 1 < argc)
      (arg == "--input" ? input : output) = argv[++i];
    else if (arg == "-h" || arg == "--help")
    {
      usage("fit a linear range calibration");
      return 0;
    }
    else
      return usage("unexpected argument '" + arg + "'");
  }
  if (input.empty())
    return usage("--input is required");
  try
  {
    std::ifstream in(input);
    if (!in)
      throw rover_turn_assist::DataError("cannot read '" + input + "'");
    const auto c =
        rover_turn_assist::cloud::fitRangeCalibration(rover_turn_assist::cloud::readRangeSamplesCsv(in, input));
    std::cout << std::setprecision(9) << "b (range_gain): " << c.gain << "\n"
              << "a (range_offset): " << c.offset_m << " m\n"
              << "residual RMS: " << c.residual_rms_m << " m over " << c.positions << " distances (" << c.samples
              << " samples)\n";
    if (!output.empty())
    {
      std::ofstream out(output);
      if (!(out << rover_turn_assist::cloud::rangeCalibrationYaml(c)) || !out.flush())
        throw rover_turn_assist::DataError("cannot write '" + output + "'");
      std::cout << "wrote " << output << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "range_calibration_tool: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
