#include "rover_turn_assist/teleop/console_logic.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rover_turn_assist::teleop
{
ConsoleLogic::ConsoleLogic(bool auto_execute, std::vector<std::string> methods)
  : auto_execute_(auto_execute),
    methods_(std::move(methods))
{}

bool ConsoleLogic::onPreview(std::uint32_t id)
{
  // A replan's result arrives both as the service response and on the preview topic; seeing the
  // same maneuver twice must not queue it for a second execution.
  if (id == 0 || id == preview_id_ || (state_ == ConsoleState::Executing && id == executing_id_))
    return false;
  preview_id_ = id;
  if (state_ == ConsoleState::Executing)
    return false;
  state_ = ConsoleState::Previewing;
  if (!auto_execute_)
    return false;
  return requestExecute(id).accepted;
}

Decision ConsoleLogic::requestExecute(std::uint32_t id)
{
  if (state_ == ConsoleState::Executing)
    return {false, "maneuver " + std::to_string(executing_id_) + " is still executing"};
  if (state_ != ConsoleState::Previewing || preview_id_ == 0)
    return {false, "no preview to execute: send a goal first"};
  if (id != 0 && id != preview_id_)
    return {false, "maneuver " + std::to_string(id) + " is no longer the preview (current: " +
                       std::to_string(preview_id_) + "); confirm the current preview"};
  state_ = ConsoleState::Executing;
  executing_id_ = preview_id_;
  preview_id_ = 0;
  cancel_requested_ = false;
  return {true, "executing maneuver " + std::to_string(executing_id_)};
}

Decision ConsoleLogic::requestCancel()
{
  switch (state_)
  {
    case ConsoleState::Previewing: {
      const std::uint32_t id = preview_id_;
      state_ = ConsoleState::Idle;
      preview_id_ = 0;
      return {true, "preview " + std::to_string(id) + " discarded"};
    }
    case ConsoleState::Executing:
      cancel_requested_ = true;
      return {true, "cancelling maneuver " + std::to_string(executing_id_)};
    case ConsoleState::Idle: break;
  }
  return {false, "nothing to cancel"};
}

Decision ConsoleLogic::requestReplan(const std::string& method) const
{
  if (state_ == ConsoleState::Executing)
    return {false, "cannot replan while maneuver " + std::to_string(executing_id_) + " is executing"};
  if (state_ != ConsoleState::Previewing)
    return {false, "no preview to replan: send a goal first"};
  if (std::find(methods_.begin(), methods_.end(), method) == methods_.end())
    return {false, "unknown method '" + method + "'"};
  return {true, "replanning maneuver " + std::to_string(preview_id_) + " with method " + method};
}

void ConsoleLogic::onExecutionDone(Outcome outcome, const std::string& message)
{
  if (state_ != ConsoleState::Executing)
    return;
  last_outcome_ = outcome;
  last_message_ = message;
  cancel_requested_ = false;
  state_ = preview_id_ != 0 ? ConsoleState::Previewing : ConsoleState::Idle;
}

std::uint32_t ConsoleLogic::withdrawPreview()
{
  const std::uint32_t id = preview_id_;
  preview_id_ = 0;
  if (state_ == ConsoleState::Previewing)
    state_ = ConsoleState::Idle;
  return id;
}

std::string toString(ConsoleState state)
{
  switch (state)
  {
    case ConsoleState::Idle: return "idle";
    case ConsoleState::Previewing: return "previewing";
    case ConsoleState::Executing: return "executing";
  }
  return "unknown";
}

std::string toString(Outcome outcome)
{
  switch (outcome)
  {
    case Outcome::None: return "none";
    case Outcome::Succeeded: return "succeeded";
    case Outcome::Failed: return "failed";
    case Outcome::Cancelled: return "cancelled";
  }
  return "unknown";
}

namespace
{
double clampProgress(double progress) { return std::isfinite(progress) ? std::clamp(progress, 0.0, 1.0) : 0.0; }
}  // namespace

std::string progressText(std::uint32_t segment_index, std::size_t segment_count, double progress, double remaining_s)
{
  std::string text = "segment " + std::to_string(segment_index + 1) + "/" + std::to_string(segment_count) + ", " +
                     std::to_string(static_cast<int>(std::lround(clampProgress(progress) * 100.0))) + " %";
  if (std::isfinite(remaining_s) && remaining_s >= 0.0)
    text += ", " + std::to_string(static_cast<long>(std::lround(remaining_s))) + " s left";
  return text;
}

double remainingS(double progress, double duration_s) { return (1.0 - clampProgress(progress)) * duration_s; }

std::string sweepProgressText(std::uint32_t scans_done, std::uint32_t scans_expected)
{
  const double fraction = scans_expected > 0 ? std::min(1.0, static_cast<double>(scans_done) / scans_expected) : 0.0;
  return "sweep " + std::to_string(scans_done) + "/" + std::to_string(scans_expected) + ", " +
         std::to_string(static_cast<int>(std::lround(fraction * 100.0))) + " %";
}

std::string sweepOutcomeText(const std::string& state, const std::string& why)
{
  return "sweep " + state + (why.empty() ? "" : ": " + why);
}

bool isSweepFailure(const std::string& status_message)
{
  const auto starts = [&](const std::string& prefix) { return status_message.rfind(prefix, 0) == 0; };
  return starts("sweep request failed") || starts("sweep ABORTED") || starts("sweep PREEMPTED") ||
         starts("sweep REJECTED") || starts("sweep RECALLED") || starts("sweep LOST");
}
}  // namespace rover_turn_assist::teleop
