#pragma once
/// @file The command line, statistics and the result entries and document every benchmark writes
/// (format in docs/DEVELOPING.md).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bench_machine.h"

namespace rover_turn_assist::bench
{
/// A benchmark's command line: `[--output FILE.json]` and the flags the benchmark takes.
struct Args
{
  std::string output;           ///< where writeResults() writes the document; empty: printed only
  std::set<std::string> flags;  ///< the flags given (each one of those parseArgs() was told about)
  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
};

/// Parses the command line of bench_<area>. @return nullopt, after a usage line on stderr, for an
/// argument it does not know or --output without a file.
inline std::optional<Args> parseArgs(int argc, char** argv, const std::string& area,
                                     const std::vector<std::string>& flags = {})
{
  Args args;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--output" && i + 1 < argc)
      args.output = argv[++i];
    else if (std::find(flags.begin(), flags.end(), a) != flags.end())
      args.flags.insert(a);
    else
    {
      std::cerr << "usage: bench_" << area << " [--output FILE.json]";
      for (const auto& f : flags)
        std::cerr << " [" << f << "]";
      std::cerr << "\n";
      return std::nullopt;
    }
  }
  return args;
}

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
  return {{"name", name},
          {"unit", unit},
          {"repeats", repeats},
          {"min", s.min},
          {"median", s.median},
          {"max", s.max},
          {"anchor", anchor},
          {"anchor_median", anchor_median},
          {"ratio", anchor_median != 0.0 ? s.median / anchor_median : 0.0},
          {"target", target},
          {"note", note}};
}

inline nlohmann::json entry(const std::string& name, const std::string& unit, const std::vector<double>& values,
                            const std::string& anchor, double anchor_median, const std::string& target,
                            const std::string& note)
{
  return entry(name, unit, stats(values), values.size(), anchor, anchor_median, target, note);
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
