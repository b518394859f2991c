#include "rover_turn_assist/base_protocol/maneuver_executor.h"

#include <algorithm>
#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::base_protocol
{
ManeuverExecutor::ManeuverExecutor(const ExecutorConfig& config) : config_(config) {}

std::string ManeuverExecutor::start(const std::vector<ManeuverSegmentSpec>& segments, const LinkCondition& link,
                                    const PlanarPose& odom_pose)
{
  Run run;
  try
  {
    run.plan = planManeuver(segments, config_.limits);
  }
  catch (const DataError& e)
  {
    return std::string("maneuver rejected: ") + e.what();
  }
  if (link.emergency_stop)
    return "maneuver rejected: emergency stop is active (call clear_emergency_stop)";
  if (!link.link_up)
    return "maneuver rejected: the C167 link is down";
  if (link.faults & (fault::COLLISION | fault::WATCHDOG))
    return "maneuver rejected: C167 faults latched (" + faultNames(link.faults) + "); call clear_emergency_stop";
  if (run_)
    return "maneuver rejected: another maneuver is running";
  run.total_m = planLength(run.plan);
  const std::uint16_t first = nextSegmentIds(run.plan.size());
  for (std::size_t i = 0; i < run.plan.size(); ++i)
    run.ids.push_back(static_cast<std::uint16_t>(first + i));
  run.start_odom = odom_pose;
  run_ = std::move(run);
  return "";
}

std::uint16_t ManeuverExecutor::nextSegmentIds(std::size_t count)
{
  // Ids of one maneuver are consecutive and never wrap inside it, so "last completed" maps to an
  // index by subtraction; restarting at 1 cannot collide with the previous maneuver's last id.
  if (next_segment_id_ + count > 65535u)
    next_segment_id_ = 1;
  const std::uint16_t first = next_segment_id_;
  next_segment_id_ = static_cast<std::uint16_t>(next_segment_id_ + count);
  return first;
}

void ManeuverExecutor::onTelemetry(const Telemetry& t)
{
  if (!run_ || (run_->state != State::RUNNING && run_->state != State::STOPPING))
    return;
  Run& m = *run_;
  const std::uint16_t first = m.ids.front();
  const std::uint16_t last = m.ids.back();
  if (t.last_completed_segment_id >= first && t.last_completed_segment_id <= last)
  {
    m.completed = std::max<std::size_t>(m.completed, t.last_completed_segment_id - first + 1u);
    m.seen_running = true;
  }
  double done = 0.0;
  for (std::size_t i = 0; i < m.completed && i < m.plan.size(); ++i)
    done += std::abs(m.plan[i].distance_m);
  if (m.completed < m.ids.size() && t.active_segment_id == m.ids[m.completed])
  {
    m.seen_running = true;
    done += std::min(t.active_progress_m, std::abs(m.plan[m.completed].distance_m));
  }
  m.progress_m = done;
  const bool moving = t.status & status::MOVING;
  if (m.state == State::STOPPING)
    m.stopped = m.abort_sent && !moving;
  else if (t.faults & fault::COLLISION)
    fail("the C167 reports a collision");
  else if (m.seen_running && (t.faults & fault::SEGMENT_ABORTED))
    // An earlier maneuver's dropped queue may still be latched until our first segment runs.
    fail("the C167 dropped the segment queue");
  else if (m.completed == m.ids.size() && !moving)
    m.state = State::SUCCEEDED;
}

std::vector<Segment> ManeuverExecutor::nextSegments(std::size_t queue_capacity) const
{
  std::vector<Segment> out;
  if (!run_ || run_->state != State::RUNNING || run_->abort_requested)
    return out;
  const Run& m = *run_;
  const std::size_t window = queue_capacity + 1;
  for (std::size_t i = m.sent; i < m.plan.size() && i - m.completed < window; ++i)
  {
    Segment seg;
    seg.segment_id = m.ids[i];
    seg.distance_m = m.plan[i].distance_m;
    seg.steering_rad = m.plan[i].steering_rad;
    seg.speed_mps = seg.distance_m < 0.0 ? std::min(config_.maneuver_speed_mps, config_.max_reverse_speed_mps)
                                         : config_.maneuver_speed_mps;
    out.push_back(seg);
  }
  return out;
}

void ManeuverExecutor::segmentSent(std::optional<std::uint8_t> nack_reason)
{
  if (!run_)
    return;
  if (nack_reason)
  {
    fail("the C167 refused segment " + std::to_string(run_->sent) + ": " + nackReasonName(*nack_reason));
    return;
  }
  ++run_->sent;
}

bool ManeuverExecutor::takeAbort()
{
  if (!run_ || run_->abort_sent || !(run_->abort_requested || run_->state == State::FAILED))
    return false;
  run_->abort_sent = true;
  return true;
}

void ManeuverExecutor::cancel()
{
  if (!run_ || run_->state != State::RUNNING)
    return;
  run_->abort_requested = true;
  run_->canceled = true;
  run_->state = State::STOPPING;
  run_->message = "canceled";
}

void ManeuverExecutor::fail(const std::string& why)
{
  if (!run_ || run_->state == State::SUCCEEDED || run_->state == State::FAILED)
    return;
  run_->state = State::FAILED;
  run_->message = why;
}

void ManeuverExecutor::errors(double progress_m, const PlanarPose& odom_pose, double& position_m,
                              double& heading_rad) const
{
  // Relative to the odometry pose at the start, so the maneuver's own frame does not matter.
  const PlanarPose planned = plannedPoseAt(run_->plan, progress_m);
  const PlanarPose actual = relativePose(run_->start_odom, odom_pose);
  position_m = std::hypot(actual.x_m - planned.x_m, actual.y_m - planned.y_m);
  heading_rad = std::remainder(actual.yaw_rad - planned.yaw_rad, 2.0 * M_PI);
}

ManeuverFeedback ManeuverExecutor::feedback(const PlanarPose& odom_pose) const
{
  ManeuverFeedback f;
  if (!run_)
    return f;
  f.segment_index = std::min(run_->completed, run_->plan.size() - 1);
  f.progress = run_->total_m > 0.0 ? run_->progress_m / run_->total_m : 0.0;
  errors(run_->progress_m, odom_pose, f.position_error_m, f.heading_error_rad);
  return f;
}

std::optional<ManeuverOutcome> ManeuverExecutor::outcome(const PlanarPose& odom_pose, bool link_up)
{
  if (!run_)
    return std::nullopt;
  State state = run_->state;
  // A canceled rover that can no longer report standing still is stopped by the C167 watchdog.
  if (state == State::STOPPING && (run_->stopped || !link_up))
    state = State::FAILED;
  if (state == State::RUNNING || state == State::STOPPING)
    return std::nullopt;
  // A failed run's ABORT goes out on the I/O thread (takeAbort): collected before that, the C167
  // would keep driving the queued segments until its watchdog stops it.
  if (state == State::FAILED && run_->sent > 0 && !run_->abort_sent && link_up)
    return std::nullopt;
  ManeuverOutcome o;
  if (state == State::SUCCEEDED)
  {
    o.kind = ManeuverOutcome::Kind::SUCCEEDED;
    o.message = "maneuver completed";
  }
  else
  {
    o.kind = run_->canceled ? ManeuverOutcome::Kind::CANCELED : ManeuverOutcome::Kind::FAILED;
    o.message = run_->message;
  }
  errors(run_->total_m, odom_pose, o.final_position_error_m, o.final_heading_error_rad);
  run_.reset();
  return o;
}
}  // namespace rover_turn_assist::base_protocol
