#pragma once
/// @file Statistics and the result entries and document every benchmark writes (format in
/// docs/DEVELOPING.md).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "bench_machine.h"

namespace rover_turn_assist::bench
{
struct Stats
{
  double min = 0.0, median = 0.0, max = 0.0;
};

/// Min, median (mean of the middle two for an even count) and max; zeros for no values.
inline Stats stats(std::vector<double> v)
{
  if (v.empty())
    return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {v.front(), n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.back()};
}

/// One result; ratio = median / anchor_median (0 without an anchor figure).
inline nlohmann::json entry(const std::string& name, const std::string& unit, const Stats& s, std::size_t repeats,
                            const std::string& anchor, double anchor_median, const std::string& target,
                            const std::string& note)
{
  return {{"name", name},     {"unit", unit},     {"repeats", repeats},
          {"min", s.min},     {"median", s.median}, {"max", s.max},
          {"anchor", anchor}, {"anchor_median", anchor_median},
          {"ratio", anchor_median != 0.0 ? s.median / anchor_median : 0.0},
          {"target", target}, {"note", note}};
}

inline nlohmann::json entry(const std::string& name, const std::string& unit, const std::vector<double>& values,
                            const std::string& anchor, double anchor_median, const std::string& target,
                            const std::string& note)
{
  return entry(name, unit, stats(values), values.size(), anchor, anchor_median, target, note);
}

/// The FILE of `--output FILE` on the command line, "" without one.
inline std::string outputArg(int argc, char** argv)
{
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--output")
      return argv[i + 1];
  return "";
}

/// Prints the document and writes it to path (if not empty). @return false if it cannot be written.
inline bool writeResults(const std::string& area, const nlohmann::json& results, const std::string& path)
{
  const nlohmann::json doc{{"area", area}, {"machine", machineDescription()}, {"results", results}};
  std::cout << doc.dump(2) << std::endl;
  if (path.empty())
    return true;
  std::ofstream out(path);
  out << doc.dump(2) << "\n";
  if (!out)
  {
    std::cerr << "bench_" << area << ": cannot write " << path << "\n";
    return false;
  }
  return true;
}
}  // namespace rover_turn_assist::bench
