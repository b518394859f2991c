#pragma once
/// @file plan_tool: offline maneuver planning on a map_server map (docs/maneuvers.md).
#include <ostream>
#include <string>
#include <vector>

namespace rover_turn_assist::maneuvers
{
/// Exit codes of plan_tool.
constexpr int EXIT_FOUND = 0;      ///< a path was found
constexpr int EXIT_NO_PATH = 1;    ///< valid input, no path (the JSON is still written)
constexpr int EXIT_BAD_INPUT = 2;  ///< bad arguments, unreadable files, unknown method, invalid start/goal

/// Run plan_tool with its command-line arguments (without the program name). Writes the JSON
/// (and PNG) files, a one-line summary to @p out, errors to @p err; never throws.
/// @return EXIT_FOUND, EXIT_NO_PATH or EXIT_BAD_INPUT
int runPlanTool(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
}  // namespace rover_turn_assist::maneuvers
