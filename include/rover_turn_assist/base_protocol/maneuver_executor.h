#pragma once
/// @file Runs one maneuver on the C167 at a time (ROS-free; c167_bridge_node's execute_maneuver):
/// goal acceptance, segment ids, the window of segments streamed ahead into the C167 queue and
/// their speed, progress from telemetry, and the success / failure / cancel decisions.
/// Not thread-safe: the caller serialises the calls (the bridge holds its mutex).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rover_turn_assist/base_protocol/maneuver_plan.h"
#include "rover_turn_assist/base_protocol/messages.h"
#include "rover_turn_assist/base_protocol/odometry.h"

namespace rover_turn_assist::base_protocol
{
/// Limits and speeds of maneuver execution (from the bridge's parameters and the URDF).
struct ExecutorConfig
{
  ManeuverLimits limits;
  double maneuver_speed_mps = 0.15;     ///< cruise speed of forward segments
  double max_reverse_speed_mps = 0.25;  ///< reverse segments: min(maneuver speed, this)
};

/// What the bridge knows about the link when a goal arrives.
struct LinkCondition
{
  bool emergency_stop = false;
  bool link_up = false;      ///< connected, and telemetry received in this session
  std::uint16_t faults = 0;  ///< fault:: bits of the latest telemetry
};

/// execute_maneuver feedback.
struct ManeuverFeedback
{
  std::size_t segment_index = 0;   ///< the segment being driven (the last one once all completed)
  double progress = 0.0;           ///< driven / total length, [0, 1]
  double position_error_m = 0.0;   ///< odometry pose against the planned pose at that progress
  double heading_error_rad = 0.0;  ///< in (-pi, pi]
};

/// How a maneuver ended.
struct ManeuverOutcome
{
  enum class Kind
  {
    SUCCEEDED,
    FAILED,   ///< a fault (collision, dropped queue, NACK, link loss, e-stop, shutdown)
    CANCELED  ///< by cancel(), after the rover stood (or the link went down)
  };
  Kind kind = Kind::FAILED;
  std::string message;
  double final_position_error_m = 0.0;  ///< odometry pose against the plan's end pose
  double final_heading_error_rad = 0.0;
};

class ManeuverExecutor
{
public:
  explicit ManeuverExecutor(const ExecutorConfig& config);

  /// Accept a goal: validate its segments (planManeuver), refuse it during an emergency stop, with
  /// the link down, with COLLISION or WATCHDOG latched, or while another maneuver is active.
  /// On acceptance the segments get consecutive ids and the run starts from odom_pose.
  /// @return empty if accepted, else the refusal ("maneuver rejected: ...").
  std::string start(const std::vector<ManeuverSegmentSpec>& segments, const LinkCondition& link,
                    const PlanarPose& odom_pose);

  /// A maneuver was accepted and its outcome() not yet collected.
  bool active() const { return run_.has_value(); }

  /// Progress and the decisions telemetry drives: success (all segments completed, rover
  /// standing), failure (COLLISION; SEGMENT_ABORTED after one of ours ran), stopped after a cancel.
  void onTelemetry(const Telemetry& t);

  /// Segments to send now, in order: while running, those not yet sent within queue_capacity + 1
  /// of the last completed one (the C167 queue plus the active segment). Send the first, then
  /// report it with segmentSent().
  std::vector<Segment> nextSegments(std::size_t queue_capacity) const;
  /// The first of nextSegments() was sent; nack_reason if the C167 refused it (the run fails).
  void segmentSent(std::optional<std::uint8_t> nack_reason);
  /// Segments sent so far in this run (0: nothing queued yet, a teleop DRIVE must be stopped first).
  std::size_t sentCount() const { return run_ ? run_->sent : 0; }

  /// @return true once per run when the C167 must be sent ABORT (failed or canceled).
  bool takeAbort();

  /// The action client canceled: ABORT, then CANCELED once telemetry shows the rover standing.
  void cancel();
  /// Fail the running maneuver for a reason outside telemetry (link lost, emergency stop, a
  /// shutdown). No effect once it succeeded or failed.
  void fail(const std::string& why);

  /// Feedback at the current odometry pose (same frame as start()'s odom_pose). Requires active().
  ManeuverFeedback feedback(const PlanarPose& odom_pose) const;
  /// If the run has ended (a canceled one also once link_up is false; a failed one with segments
  /// queued on the C167 only once takeAbort() was taken or link_up is false), its outcome; the
  /// executor is then idle. @param odom_pose current odometry pose, for the final error.
  std::optional<ManeuverOutcome> outcome(const PlanarPose& odom_pose, bool link_up);

  /// Of the active run: segments after validation, and their total length [m].
  std::size_t segmentCount() const { return run_ ? run_->plan.size() : 0; }
  double totalLength() const { return run_ ? run_->total_m : 0.0; }

private:
  enum class State
  {
    RUNNING,
    SUCCEEDED,
    FAILED,
    STOPPING  ///< cancel requested: ABORT sent, waiting for the rover to stand
  };
  struct Run
  {
    std::vector<PlannedSegment> plan;
    std::vector<std::uint16_t> ids;
    double total_m = 0.0;
    std::size_t sent = 0;
    std::size_t completed = 0;
    double progress_m = 0.0;
    bool seen_running = false;  ///< telemetry showed one of our segments
    bool abort_requested = false;
    bool canceled = false;  ///< by cancel(), not by a fault
    bool abort_sent = false;
    bool stopped = false;  ///< after an abort: telemetry shows the rover standing
    State state = State::RUNNING;
    std::string message;
    PlanarPose start_odom;
  };

  std::uint16_t nextSegmentIds(std::size_t count);
  /// Pose errors at progress_m against the odometry pose.
  void errors(double progress_m, const PlanarPose& odom_pose, double& position_m, double& heading_rad) const;

  ExecutorConfig config_;
  std::optional<Run> run_;
  std::uint16_t next_segment_id_ = 1;
};
}  // namespace rover_turn_assist::base_protocol
