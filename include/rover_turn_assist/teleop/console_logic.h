#pragma once
/// @file The operator console's decisions (preview -> confirm -> execute), without ROS.
///
/// With a communication delay the operator's confirmation may refer to a preview that has
/// since been replaced, so every confirmation names the maneuver id it was given for and a
/// stale one is refused rather than executing a maneuver the operator never saw.
#include <cstdint>
#include <string>
#include <vector>

namespace rover_turn_assist::teleop
{
enum class ConsoleState
{
  Idle,        ///< no preview shown
  Previewing,  ///< a preview waits for the operator's decision
  Executing    ///< a maneuver is being driven
};

enum class Outcome
{
  None,  ///< nothing has finished yet
  Succeeded,
  Failed,
  Cancelled
};

/// Result of an operator request: accepted or refused with a reason a person understands.
struct Decision
{
  bool accepted = false;
  std::string message;
};

/// State machine of operator_console_node. It decides; the node performs (action goals, service
/// calls, markers).
class ConsoleLogic
{
public:
  /// @param auto_execute execute every preview that arrives while nothing is running.
  /// @param methods the planning methods a replan may ask for (e.g. seven_atomic, smooth).
  ConsoleLogic(bool auto_execute, std::vector<std::string> methods);

  /// A new preview arrived. While executing it is kept for later and never started
  /// automatically: it was planned from a start pose the rover has since left.
  /// Id 0 and an id already known (current preview or executing maneuver) are ignored.
  /// @return true if the caller must start executing it now (auto_execute).
  bool onPreview(std::uint32_t id);
  /// The operator confirms preview id (0 = whatever preview is current).
  /// Accepted: the state becomes Executing with executingId() = that preview.
  Decision requestExecute(std::uint32_t id);
  /// Previewing: the preview is discarded. Executing: the caller must cancel the running goal;
  /// the state changes when onExecutionDone() reports it.
  Decision requestCancel();
  /// Ask for the current preview's goal to be planned again with another method. Refused while
  /// executing, without a preview, or for a method not in the list.
  Decision requestReplan(const std::string& method) const;
  /// A new goal was sent: the preview awaiting a decision (shown, or kept during an execution)
  /// answers an older goal and is dropped; a running maneuver goes on. @return its id (0: none).
  std::uint32_t withdrawPreview();
  /// The running maneuver finished. A preview that arrived meanwhile becomes the current one.
  void onExecutionDone(Outcome outcome, const std::string& message);

  ConsoleState state() const { return state_; }
  /// Id of the preview awaiting a decision (0: none).
  std::uint32_t previewId() const { return preview_id_; }
  /// Id of the maneuver being executed, or of the last one executed (0: none yet).
  std::uint32_t executingId() const { return executing_id_; }
  bool cancelRequested() const { return cancel_requested_; }
  Outcome lastOutcome() const { return last_outcome_; }
  const std::string& lastMessage() const { return last_message_; }
  bool autoExecute() const { return auto_execute_; }
  const std::vector<std::string>& methods() const { return methods_; }

private:
  bool auto_execute_;
  std::vector<std::string> methods_;
  ConsoleState state_ = ConsoleState::Idle;
  std::uint32_t preview_id_ = 0;
  std::uint32_t executing_id_ = 0;
  bool cancel_requested_ = false;
  Outcome last_outcome_ = Outcome::None;
  std::string last_message_;
};

/// Lower-case name of a state ("idle", "previewing", "executing").
std::string toString(ConsoleState state);
/// Lower-case name of an outcome ("none", "succeeded", "failed", "cancelled").
std::string toString(Outcome outcome);

/// One-line progress text for the operator, e.g. "segment 3/7, 42 %, 12 s left".
/// @param segment_index 0-based index of the running segment; progress in [0, 1] (clamped).
/// @param remaining_s time left [s]; negative or not finite: not shown.
std::string progressText(std::uint32_t segment_index, std::size_t segment_count, double progress,
                         double remaining_s = -1.0);
/// Driving time left of a maneuver of duration_s once progress (clamped to [0, 1]) of it is driven [s].
double remainingS(double progress, double duration_s);

/// "sweep 23/51, 45 %": scans of a tilt sweep published so far of those it takes.
std::string sweepProgressText(std::uint32_t scans_done, std::uint32_t scans_expected);
/// The console's status line when a sweep ends: "sweep SUCCEEDED", "sweep ABORTED: <why>", ...
/// @param state actionlib's terminal state name (SUCCEEDED, ABORTED, PREEMPTED, REJECTED, ...).
std::string sweepOutcomeText(const std::string& state, const std::string& why);
/// Whether a console status line reports a sweep that ended without a cloud (or was never sent).
bool isSweepFailure(const std::string& status_message);
}  // namespace rover_turn_assist::teleop
