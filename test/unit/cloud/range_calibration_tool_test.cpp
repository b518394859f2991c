// range_calibration_tool as a user runs it, on the emulator samples in test/data/range_calibration.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "rover_turn_assist/cloud/range_calibration.h"

namespace rc = rover_turn_assist::cloud;

namespace
{
const std::string DATA = std::string(RTA_SOURCE_DIR) + "/test/data/range_calibration/";

struct ToolRun
{
  int status = -1;     // exit status
  std::string output;  // stdout and stderr
};

ToolRun tool(const std::string& args)
{
  ToolRun r;
  FILE* pipe = popen((std::string(RTA_RANGE_CALIBRATION_TOOL) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe)
    return r;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;)
    r.output.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

double printed(const std::string& output, const std::string& label)
{
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(label + ": (\\S+)")))
    return std::nan("");
  return std::stod(m[1]);
}

std::string tempPath(const char* name) { return "/tmp/range_tool_test_" + std::to_string(getpid()) + "_" + name; }
}  // namespace

TEST(RangeCalibrationTool, FitsTheEmulatorSamplesAndWritesTheSnippetTheDriverLoads)
{
  const std::string snippet = tempPath("snippet.yaml");
  const ToolRun r = tool("--input " + DATA + "samples.csv --output " + snippet);
  ASSERT_EQ(r.status, 0) << r.output;

  // The printed fit is the library's fit of the same file ...
  std::ifstream csv(DATA + "samples.csv");
  const auto fit = rc::fitRangeCalibration(rc::readRangeSamplesCsv(csv, "samples.csv"));
  const double b = printed(r.output, "b \\(range_gain\\)"), a = printed(r.output, "a \\(range_offset\\)");
  EXPECT_NEAR(b, fit.gain, 1e-8) << r.output;
  EXPECT_NEAR(a, fit.offset_m, 1e-8) << r.output;
  EXPECT_NEAR(printed(r.output, "residual RMS"), fit.residual_rms_m, 1e-8) << r.output;
  // 19 target positions; steps 383 and 384 see a target at slightly different distances.
  EXPECT_NE(r.output.find("over 38 distances (380 samples)"), std::string::npos) << r.output;
  // ... which undoes the error the emulator injected (reported = 1.015 * true - 12 mm).
  EXPECT_NEAR(b, 1.0 / 1.015, 1e-3);
  EXPECT_NEAR(a, 0.012 / 1.015, 1e-3);
  EXPECT_LT(fit.residual_rms_m, 0.002);

  // The snippet holds the printed values under the driver's private namespace, and it is the one
  // range_calibration.test loads into urg_tilt_scan_node.
  const YAML::Node written = YAML::LoadFile(snippet);
  EXPECT_NEAR(written["urg_tilt_scan"]["range_gain"].as<double>(), b, 1e-8);
  EXPECT_NEAR(written["urg_tilt_scan"]["range_offset"].as<double>(), a, 1e-8);
  EXPECT_EQ(written.size(), 1u);
  EXPECT_EQ(written["urg_tilt_scan"].size(), 2u);
  const YAML::Node shipped = YAML::LoadFile(DATA + "snippet.yaml")["urg_tilt_scan"];
  EXPECT_EQ(shipped["range_gain"].as<double>(), written["urg_tilt_scan"]["range_gain"].as<double>());
  EXPECT_EQ(shipped["range_offset"].as<double>(), written["urg_tilt_scan"]["range_offset"].as<double>());
  std::remove(snippet.c_str());
}

TEST(RangeCalibrationTool, BadInputIsOneLineAndAnExitStatus)
{
  const std::string csv = tempPath("bad.csv");
  std::ofstream(csv) << "true_m,measured_m\n1.0,abc\n";
  ToolRun r = tool("--input " + csv);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(csv + ":2:"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  std::ofstream(csv) << "1.0,1.01\n1.0,0.99\n";  // one distance: no line to fit
  r = tool("--input " + csv);
  EXPECT_EQ(r.status, 1) << r.output;
  std::remove(csv.c_str());

  EXPECT_EQ(tool("--input /nonexistent/samples.csv").status, 1);
  EXPECT_EQ(tool("").status, 2);
  EXPECT_EQ(tool("--input").status, 2);
  EXPECT_EQ(tool("--input " + DATA + "samples.csv --bogus").status, 2);
}
