#include "rover_turn_assist/nodes/operator_console_node.h"

#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

#include <ros/callback_queue.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "rover_turn_assist/PlanManeuver.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/nodes/params.h"
#include "rover_turn_assist/ros_io/geometry.h"
#include "rover_turn_assist/ros_io/maneuver_path.h"
#include "rover_turn_assist/teleop/execution_view.h"

namespace rover_turn_assist::nodes
{
namespace
{
constexpr const char* CONSOLE_MARKER = "console";
constexpr const char* PREVIEW_PREFIX = "maneuver_";

// A function run by the callback queue's spinner threads.
class DeferredCall : public ros::CallbackInterface
{
public:
  explicit DeferredCall(std::function<void()> f) : f_(std::move(f)) {}
  CallResult call() override
  {
    f_();
    return Success;
  }

private:
  std::function<void()> f_;
};

geometry_msgs::Pose poseFrom2D(const geometry_msgs::Pose2D& p, double z_m)
{
  geometry_msgs::Pose pose;
  pose.position.x = p.x;
  pose.position.y = p.y;
  pose.position.z = z_m;
  pose.orientation = ros_io::yawToQuaternionMsg(p.theta);
  return pose;
}

std::string summary(const rover_turn_assist::Maneuver& m)
{
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << "maneuver " << m.id << ": " << m.method << ", " << m.metrics.length_m << " m, "
      << m.metrics.cusps << " cusps";
  return out.str();
}

OperatorConsoleConfig readConfig(const ros::NodeHandle& pnh)
{
  rejectUnknownParams(pnh, {"console_frame", "server_wait_s", "auto_execute", "methods"});
  OperatorConsoleConfig c;
  readParam(pnh, "console_frame", c.console_frame);
  readParam(pnh, "server_wait_s", c.server_wait_s);
  readParam(pnh, "auto_execute", c.auto_execute);
  readParam(pnh, "methods", c.methods);
  c.validate();
  return c;
}

/// An interactive marker whose one control shows visual and opens the menu on right-click.
visualization_msgs::InteractiveMarker menuMarker(const std::string& frame, const std::string& name,
                                                 const std::string& description, float scale,
                                                 visualization_msgs::Marker visual, float r, float g, float b)
{
  visualization_msgs::InteractiveMarker marker;
  marker.header.frame_id = frame;
  marker.name = name;
  marker.description = description;
  marker.pose.orientation.w = 1.0;
  marker.scale = scale;
  visual.color.r = r;
  visual.color.g = g;
  visual.color.b = b;
  visual.color.a = 1.0f;
  visualization_msgs::InteractiveMarkerControl control;
  control.name = "menu";
  control.interaction_mode = visualization_msgs::InteractiveMarkerControl::MENU;
  control.always_visible = true;
  control.markers.push_back(visual);
  marker.controls.push_back(control);
  return marker;
}
}  // namespace

OperatorConsoleNode::OperatorConsoleNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    config_(readConfig(pnh)),
    logic_(config_.auto_execute, config_.methods)
{
  status_pub_ = nh_.advertise<rover_turn_assist::OperatorStatus>("operator_status", 10, true);
  progress_pub_ = nh_.advertise<visualization_msgs::Marker>("operator_console/progress", 10, true);
  execution_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("operator_console/execution", 1, true);
  plan_client_ = nh_.serviceClient<rover_turn_assist::PlanManeuver>("plan_maneuver");
  sweep_client_ = std::make_unique<actionlib::SimpleActionClient<rover_turn_assist::SweepAction>>(nh_, "sweep", false);
  action_client_ = std::make_unique<ActionClient>(nh_, "execute_maneuver", false);
  // The operator (and a script) should know before confirming whether a preview can be executed.
  executor_timer_ =
      nh_.createWallTimer(ros::WallDuration(0.2), [this](const ros::WallTimerEvent&) { watchExecutor(); });
  markers_ = std::make_unique<interactive_markers::InteractiveMarkerServer>(nh_.resolveName("operator_console"));
  action_spinner_.start();

  // The marker server calls these with its own lock held, while our other callbacks take our lock
  // and then the server's: handling the click later, from the callback queue, keeps one lock order.
  const auto feedback = [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr& f) {
    ros::getGlobalCallbackQueue()->addCallback(boost::make_shared<DeferredCall>([this, f] { onMenu(f); }));
  };
  preview_commands_[preview_menu_.insert("Execute", feedback)] = "execute";
  preview_commands_[preview_menu_.insert("Cancel", feedback)] = "cancel";
  const auto replan = preview_menu_.insert("Replan with method");
  for (const auto& method : logic_.methods())
    preview_commands_[preview_menu_.insert(replan, method, feedback)] = "replan " + method;
  preview_commands_[preview_menu_.insert("Request new sweep", feedback)] = "sweep";
  console_commands_[console_menu_.insert("Request new sweep", feedback)] = "sweep";
  console_commands_[console_menu_.insert("Cancel", feedback)] = "cancel";

  {
    std::lock_guard<std::mutex> lock(mutex_);
    showConsoleMarker();
    publishStatus(logic_.autoExecute() ? "ready (auto_execute: previews run without confirmation)" : "ready");
  }
  execute_srv_ = pnh.advertiseService("execute", &OperatorConsoleNode::onExecuteService, this);
  cancel_srv_ = pnh.advertiseService("cancel", &OperatorConsoleNode::onCancelService, this);
  sweep_srv_ = pnh.advertiseService("request_sweep", &OperatorConsoleNode::onSweepService, this);
  command_sub_ = nh_.subscribe("operator_command", 10, &OperatorConsoleNode::onCommand, this);
  preview_sub_ = nh_.subscribe("maneuver_preview", 10, &OperatorConsoleNode::onPreview, this);
  // The goal rviz sent (the customiser's input): the preview on screen no longer answers it.
  goal_sub_ = nh_.subscribe("move_base_simple/goal", 10, &OperatorConsoleNode::onGoal, this);
  refusal_sub_ = nh_.subscribe("maneuver_refusal", 10, &OperatorConsoleNode::onRefusal, this);
  sweep_sub_ = nh_.subscribe("sweep", 10, &OperatorConsoleNode::onSweep, this);
}

void OperatorConsoleNode::onGoal(const geometry_msgs::PoseStampedConstPtr& goal)
{
  std::lock_guard<std::mutex> lock(mutex_);
  // A preview planned after the goal was sent already answers it (it may overtake the goal here).
  if (logic_.previewId() != 0 && !goal->header.stamp.isZero() && preview_.header.stamp >= goal->header.stamp)
    return;
  const std::uint32_t withdrawn = logic_.withdrawPreview();
  if (!shown_marker_.empty())
  {
    markers_->erase(shown_marker_);
    shown_marker_.clear();
    markers_->applyChanges();
  }
  refusal_code_ = 0;
  refusal_reason_.clear();
  std::ostringstream text;
  text.precision(2);
  text << std::fixed << "planning the goal " << goal->pose.position.x << ", " << goal->pose.position.y;
  if (withdrawn != 0)
    text << " (preview " << withdrawn << " withdrawn)";
  publishStatus(text.str());
}

void OperatorConsoleNode::onRefusal(const rover_turn_assist::ManeuverRefusalConstPtr& refusal)
{
  std::lock_guard<std::mutex> lock(mutex_);
  refusal_code_ = refusal->error_code;
  refusal_reason_ = refusal->reason;
  if (logic_.state() != teleop::ConsoleState::Executing)
    publishProgressText("goal refused: " + refusal->reason);
  publishStatus("goal refused (" + refusal->error_name + "): " + refusal->reason);
}

void OperatorConsoleNode::onSweep(const rover_turn_assist::SweepInfoConstPtr& sweep)
{
  std::lock_guard<std::mutex> lock(mutex_);
  sweep_state_ = rover_turn_assist::OperatorStatus::SWEEP_IDLE;
  sweep_id_ = sweep->sweep_id;
  sweep_scans_done_ = sweep->scan_count;
  sweep_progress_ = 1.0;
  publishStatus("sweep " + std::to_string(sweep->sweep_id) + " done (" + std::to_string(sweep->scan_count) + " scans)");
}

void OperatorConsoleNode::onPreview(const rover_turn_assist::ManeuverConstPtr& maneuver)
{
  std::lock_guard<std::mutex> lock(mutex_);
  takePreview(*maneuver);
}

void OperatorConsoleNode::takePreview(const rover_turn_assist::Maneuver& maneuver)
{
  const std::uint32_t previous = logic_.previewId();
  const bool run = logic_.onPreview(maneuver.id);
  if (logic_.previewId() == previous && !run)
    return;  // a maneuver already known
  if (run)
  {
    executing_ = maneuver;
    startExecution();
    return;
  }
  preview_ = maneuver;
  refusal_code_ = 0;
  refusal_reason_.clear();
  if (logic_.state() == teleop::ConsoleState::Previewing)
    showPreviewMarker();
  publishStatus("preview " + summary(maneuver) +
                (logic_.state() == teleop::ConsoleState::Executing ? " (kept until the running maneuver ends)" : ""));
}

void OperatorConsoleNode::onCommand(const std_msgs::StringConstPtr& command)
{
  const teleop::Decision decision = dispatch(command->data);
  if (!decision.accepted)
    ROS_WARN_THROTTLE(1.0, "operator_console: '%s' refused: %s", command->data.c_str(), decision.message.c_str());
}

void OperatorConsoleNode::onMenu(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback)
{
  if (feedback->event_type != visualization_msgs::InteractiveMarkerFeedback::MENU_SELECT)
    return;
  // Entry handles are numbered per menu, so the marker says which menu was used.
  const auto& commands = feedback->marker_name == CONSOLE_MARKER ? console_commands_ : preview_commands_;
  const auto it = commands.find(feedback->menu_entry_id);
  if (it == commands.end())
    return;
  std::string line = it->second;
  // The marker's name carries the maneuver id it was shown for: a confirmation that crossed a
  // newer preview on a delayed link is then refused instead of executing the unseen maneuver.
  const std::string prefix = PREVIEW_PREFIX;
  if (feedback->marker_name.rfind(prefix, 0) == 0)
  {
    const std::string id = feedback->marker_name.substr(prefix.size());
    if (line == "execute")
    {
      line += " " + id;
    }
    else if (line != "sweep")
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (id != std::to_string(logic_.previewId()))
      {
        publishStatus("menu '" + line + "' refused: it was chosen on maneuver " + id +
                      ", which is no longer the preview");
        return;
      }
    }
  }
  const teleop::Decision decision = dispatch(line);
  if (!decision.accepted)
    ROS_WARN_THROTTLE(1.0, "operator_console: menu '%s' refused: %s", line.c_str(), decision.message.c_str());
}

teleop::Decision OperatorConsoleNode::dispatch(const std::string& line)
{
  std::istringstream in(line);
  std::string verb;
  std::string argument;
  std::string extra;
  in >> verb >> argument >> extra;
  if (!extra.empty())
    return {false, "too many words in '" + line + "'"};
  if (verb == "execute")
  {
    std::uint32_t id = 0;
    if (!argument.empty())
    {
      try
      {
        std::size_t used = 0;
        const unsigned long value = std::stoul(argument, &used);
        if (used != argument.size() || value > UINT32_MAX)
          throw std::invalid_argument(argument);
        id = static_cast<std::uint32_t>(value);
      }
      catch (const std::exception&)
      {
        return {false, "'" + argument + "' is not a maneuver id"};
      }
    }
    return execute(id);
  }
  if (verb == "cancel" && argument.empty())
    return cancel();
  if (verb == "replan" && !argument.empty())
    return replan(argument);
  if (verb == "sweep" && argument.empty())
    return requestSweep();
  return {false, "unknown command '" + line + "' (execute [ID] | cancel | replan METHOD | sweep)"};
}

teleop::Decision OperatorConsoleNode::execute(std::uint32_t id)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const rover_turn_assist::Maneuver candidate = preview_;
  const teleop::Decision decision = logic_.requestExecute(id);
  if (!decision.accepted)
  {
    publishStatus("execute refused: " + decision.message);
    return decision;
  }
  executing_ = candidate;
  startExecution();
  return decision;
}

void OperatorConsoleNode::startExecution()
{
  segment_index_ = 0;
  progress_ = 0.0;
  if (!shown_marker_.empty())
  {
    markers_->erase(shown_marker_);
    shown_marker_.clear();
    markers_->applyChanges();
  }
  if (!action_client_->isServerConnected())
  {
    // Waiting here would block every other request; the server is either up or the launch is wrong.
    logic_.onExecutionDone(teleop::Outcome::Failed, "execute_maneuver action server is not available");
    finished_id_ = executing_.id;
    publishStatus("maneuver " + std::to_string(executing_.id) + " not started: execute_maneuver is not available");
    return;
  }
  rover_turn_assist::ExecuteManeuverGoal goal;
  goal.maneuver = executing_;
  const std::uint32_t id = executing_.id;
  action_client_->sendGoal(
      goal,
      [this, id](const actionlib::SimpleClientGoalState& state,
                 const rover_turn_assist::ExecuteManeuverResultConstPtr& result) {
        later([this, id, state, result] { onActionDone(id, state, result); });
      },
      ActionClient::SimpleActiveCallback(),
      [this, id](const rover_turn_assist::ExecuteManeuverFeedbackConstPtr& f) {
        later([this, id, f] { onActionFeedback(id, f); });
      });
  publishStatus("executing " + summary(executing_));
  publishProgressText("executing " + summary(executing_));
  publishExecution();
}

void OperatorConsoleNode::onActionFeedback(std::uint32_t id,
                                           const rover_turn_assist::ExecuteManeuverFeedbackConstPtr& f)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (logic_.state() != teleop::ConsoleState::Executing || logic_.executingId() != id)
    return;
  // Feedback comes at the bridge's rate: only a new segment goes to the log at INFO.
  const bool new_segment = f->segment_index != segment_index_;
  segment_index_ = f->segment_index;
  progress_ = f->progress;
  const std::string text = teleop::progressText(f->segment_index, executing_.segments.size(), f->progress,
                                                teleop::remainingS(f->progress, executing_.metrics.duration_s));
  publishProgressText("maneuver " + std::to_string(id) + ": " + text);
  // Redrawn per segment and per percent: the bridge's feedback rate would flood a delayed link.
  if (new_segment || std::abs(progress_ - shown_progress_) >= 0.01)
    publishExecution();
  publishStatus(text, new_segment);
}

void OperatorConsoleNode::onActionDone(std::uint32_t id, const actionlib::SimpleClientGoalState& state,
                                       const rover_turn_assist::ExecuteManeuverResultConstPtr& result)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (logic_.state() != teleop::ConsoleState::Executing || logic_.executingId() != id)
    return;
  teleop::Outcome outcome = teleop::Outcome::Failed;
  if (state == actionlib::SimpleClientGoalState::SUCCEEDED && result && result->success)
    outcome = teleop::Outcome::Succeeded;
  else if (state == actionlib::SimpleClientGoalState::PREEMPTED || state == actionlib::SimpleClientGoalState::RECALLED)
    outcome = teleop::Outcome::Cancelled;
  std::string message = state.toString();
  if (result)
  {
    final_position_error_m_ = result->final_position_error_m;
    final_heading_error_rad_ = result->final_heading_error_rad;
    if (!result->message.empty())
      message += ": " + result->message;
  }
  if (outcome == teleop::Outcome::Succeeded)
    progress_ = 1.0;
  logic_.onExecutionDone(outcome, message);
  finished_id_ = id;
  publishExecution();
  publishProgressText("maneuver " + std::to_string(id) + " " + teleop::toString(outcome));
  if (logic_.state() == teleop::ConsoleState::Previewing)
    showPreviewMarker();
  publishStatus("maneuver " + std::to_string(id) + " " + teleop::toString(outcome) + " (" + message + ")");
}

teleop::Decision OperatorConsoleNode::cancel()
{
  std::lock_guard<std::mutex> lock(mutex_);
  const bool executing = logic_.state() == teleop::ConsoleState::Executing;
  const teleop::Decision decision = logic_.requestCancel();
  if (decision.accepted)
  {
    if (executing)
    {
      action_client_->cancelGoal();
    }
    else if (!shown_marker_.empty())
    {
      markers_->erase(shown_marker_);
      shown_marker_.clear();
      markers_->applyChanges();
    }
  }
  publishStatus(decision.accepted ? decision.message : "cancel refused: " + decision.message);
  return decision;
}

teleop::Decision OperatorConsoleNode::replan(const std::string& method)
{
  rover_turn_assist::PlanManeuver srv;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const teleop::Decision decision = logic_.requestReplan(method);
    publishStatus(decision.accepted ? decision.message : "replan refused: " + decision.message);
    if (!decision.accepted)
      return decision;
    srv.request.use_start = false;
    srv.request.goal.header.frame_id = preview_.header.frame_id;
    srv.request.goal.header.stamp = ros::Time::now();
    srv.request.goal.pose = poseFrom2D(preview_.goal, 0.0);
    srv.request.method = method;
  }
  if (!plan_client_.call(srv))
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishStatus("replan failed: plan_maneuver is not available");
    return {false, "plan_maneuver is not available"};
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (srv.response.error_code != rover_turn_assist::PlanManeuver::Response::OK)
  {
    publishStatus("replan with " + method + " failed: " + srv.response.message);
    return {false, srv.response.message};
  }
  takePreview(srv.response.maneuver);
  return {true, "replanned: " + summary(srv.response.maneuver)};
}

void OperatorConsoleNode::onSweepDone(const actionlib::SimpleClientGoalState& state,
                                      const rover_turn_assist::SweepResultConstPtr& result)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string why = result ? result->message : state.getText();
  sweep_state_ = rover_turn_assist::OperatorStatus::SWEEP_IDLE;
  publishProgressText(state == actionlib::SimpleClientGoalState::SUCCEEDED ? "sweep done"
                                                                           : "sweep " + state.toString());
  publishStatus(teleop::sweepOutcomeText(state.toString(), why));
}

void OperatorConsoleNode::onSweepFeedback(const rover_turn_assist::SweepFeedbackConstPtr& f)
{
  std::lock_guard<std::mutex> lock(mutex_);
  sweep_state_ = rover_turn_assist::OperatorStatus::SWEEP_RUNNING;
  sweep_scans_done_ = f->scans_done;
  sweep_scans_total_ = f->scans_expected;
  sweep_progress_ = f->scans_expected > 0 ? std::min(1.0, static_cast<double>(f->scans_done) / f->scans_expected) : 0.0;
  publishProgressText(teleop::sweepProgressText(f->scans_done, f->scans_expected));
}

void OperatorConsoleNode::later(std::function<void()> f)
{
  action_events_.addCallback(boost::make_shared<DeferredCall>(std::move(f)));
}

teleop::Decision OperatorConsoleNode::requestSweep()
{
  // Right after start-up the action client may not have met the driver yet (the spinner's other
  // threads keep connecting it meanwhile).
  sweep_client_->waitForServer(ros::Duration(config_.server_wait_s));
  std::lock_guard<std::mutex> lock(mutex_);
  if (!sweep_client_->isServerConnected())
  {
    publishStatus("sweep request failed: the sweep action is not available");
    return {false, "the sweep action is not available"};
  }
  // The driver's default sweep; progress shows above the rover and in the status, the outcome in the status.
  sweep_state_ = rover_turn_assist::OperatorStatus::SWEEP_REQUESTED;
  sweep_scans_done_ = sweep_scans_total_ = 0;
  sweep_progress_ = 0.0;
  sweep_client_->sendGoal(
      rover_turn_assist::SweepGoal(),
      [this](const actionlib::SimpleClientGoalState& state, const rover_turn_assist::SweepResultConstPtr& result) {
        later([this, state, result] { onSweepDone(state, result); });
      },
      actionlib::SimpleActionClient<rover_turn_assist::SweepAction>::SimpleActiveCallback(),
      [this](const rover_turn_assist::SweepFeedbackConstPtr& f) { later([this, f] { onSweepFeedback(f); }); });
  publishStatus("sweep requested");
  return {true, "sweep requested"};
}

bool OperatorConsoleNode::onExecuteService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const teleop::Decision d = execute(0);
  res.success = d.accepted;
  res.message = d.message;
  return true;
}

bool OperatorConsoleNode::onCancelService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const teleop::Decision d = cancel();
  res.success = d.accepted;
  res.message = d.message;
  return true;
}

bool OperatorConsoleNode::onSweepService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const teleop::Decision d = requestSweep();
  res.success = d.accepted;
  res.message = d.message;
  return true;
}

void OperatorConsoleNode::showPreviewMarker()
{
  if (!shown_marker_.empty())
    markers_->erase(shown_marker_);
  visualization_msgs::Marker arrow;
  arrow.type = visualization_msgs::Marker::ARROW;
  arrow.scale.x = 0.5;
  arrow.scale.y = 0.08;
  arrow.scale.z = 0.08;
  auto marker =
      menuMarker(preview_.header.frame_id, PREVIEW_PREFIX + std::to_string(preview_.id),
                 summary(preview_) + " - right-click: Execute / Cancel / Replan", 0.6f, arrow, 1.0f, 0.8f, 0.1f);
  marker.pose = poseFrom2D(preview_.goal, 0.05);
  markers_->insert(marker);
  preview_menu_.apply(*markers_, marker.name);
  markers_->applyChanges();
  shown_marker_ = marker.name;
}

void OperatorConsoleNode::showConsoleMarker()
{
  visualization_msgs::Marker sphere;
  sphere.type = visualization_msgs::Marker::SPHERE;
  sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.12;
  auto marker = menuMarker(config_.console_frame, CONSOLE_MARKER, "rover - right-click: Request new sweep / Cancel",
                           0.3f, sphere, 0.2f, 0.6f, 1.0f);
  marker.pose.position.z = 0.7;
  markers_->insert(marker);
  console_menu_.apply(*markers_, marker.name);
  markers_->applyChanges();
}

void OperatorConsoleNode::watchExecutor()
{
  const bool connected = action_client_->isServerConnected();
  std::lock_guard<std::mutex> lock(mutex_);
  if (connected != executor_connected_)
  {
    executor_connected_ = connected;
    publishStatus(connected ? "execute_maneuver connected"
                            : "execute_maneuver lost: previews cannot be executed until it is back");
  }
  else if (!connected && !executor_warned_ && (ros::WallTime::now() - started_).toSec() > config_.server_wait_s)
  {
    executor_warned_ = true;
    ROS_WARN("operator_console: execute_maneuver not available %.1f s after start: previews cannot be executed",
             config_.server_wait_s);
  }
}

void OperatorConsoleNode::publishStatus(const std::string& message, bool log_info)
{
  using Status = rover_turn_assist::OperatorStatus;
  Status s;
  s.header.stamp = ros::Time::now();
  const bool executing = logic_.state() == teleop::ConsoleState::Executing;
  switch (logic_.state())
  {
    case teleop::ConsoleState::Idle: s.state = Status::IDLE; break;
    case teleop::ConsoleState::Previewing: s.state = Status::PREVIEWING; break;
    case teleop::ConsoleState::Executing: s.state = Status::EXECUTING; break;
  }
  s.state_name = teleop::toString(logic_.state());
  s.auto_execute = logic_.autoExecute();
  s.preview_id = logic_.previewId();
  s.executing_id = logic_.executingId();
  s.finished_id = finished_id_;
  s.method = executing ? executing_.method : preview_.method;
  s.segment_index = segment_index_;
  s.segment_count = executing ? static_cast<std::uint32_t>(executing_.segments.size()) : 0u;
  s.progress = progress_;
  s.remaining_s = executing ? teleop::remainingS(progress_, executing_.metrics.duration_s) : 0.0;
  switch (logic_.lastOutcome())
  {
    case teleop::Outcome::None: s.outcome = Status::OUTCOME_NONE; break;
    case teleop::Outcome::Succeeded: s.outcome = Status::OUTCOME_SUCCEEDED; break;
    case teleop::Outcome::Failed: s.outcome = Status::OUTCOME_FAILED; break;
    case teleop::Outcome::Cancelled: s.outcome = Status::OUTCOME_CANCELLED; break;
  }
  s.outcome_name = teleop::toString(logic_.lastOutcome());
  s.outcome_message = logic_.lastMessage();
  s.final_position_error_m = final_position_error_m_;
  s.final_heading_error_rad = final_heading_error_rad_;
  s.executor_connected = executor_connected_;
  s.refusal_code = refusal_code_;
  s.refusal_reason = refusal_reason_;
  s.sweep_state = sweep_state_;
  s.sweep_id = sweep_id_;
  s.sweep_scans_done = sweep_scans_done_;
  s.sweep_scans_total = sweep_scans_total_;
  s.sweep_progress = sweep_progress_;
  s.message = message;
  status_pub_.publish(s);
  if (log_info)
    ROS_INFO("operator_console: %s", message.c_str());
  else
    ROS_DEBUG("operator_console: %s", message.c_str());
}

void OperatorConsoleNode::publishExecution()
{
  namespace mv = maneuvers;
  mv::Path path;
  for (const auto& s : executing_.segments)
    path.segments.push_back(ros_io::toSegment(s));
  const teleop::ExecutionView view = teleop::executionView(path, segment_index_, progress_);
  shown_progress_ = progress_;

  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  auto lines = [&](const std::string& ns, const std::vector<mv::Point2>& points, double width, float r, float g,
                   float b) {
    if (points.empty())
      return;
    visualization_msgs::Marker m;
    m.header.frame_id = executing_.header.frame_id;
    m.ns = ns;
    m.type = visualization_msgs::Marker::LINE_LIST;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.pose.position.z = 0.03;  // above the preview's lines
    m.scale.x = width;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 1.0f;
    for (const auto& p : points)
    {
      geometry_msgs::Point q;
      q.x = p.x_m;
      q.y = p.y_m;
      m.points.push_back(q);
    }
    markers.markers.push_back(m);
  };
  lines("driven", view.driven, 0.03, 0.55f, 0.55f, 0.55f);
  lines("current_segment", view.current, 0.06, 1.0f, 0.85f, 0.1f);
  lines("ahead_forward", view.ahead_forward, 0.02, 0.1f, 0.8f, 0.1f);
  lines("ahead_reverse", view.ahead_reverse, 0.02, 0.9f, 0.1f, 0.1f);
  execution_pub_.publish(markers);
}

void OperatorConsoleNode::publishProgressText(const std::string& text)
{
  visualization_msgs::Marker marker;
  marker.header.frame_id = config_.console_frame;
  marker.header.stamp = ros::Time();
  marker.ns = "operator_console";
  marker.id = 0;
  marker.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose.position.z = 0.9;
  marker.pose.orientation.w = 1.0;
  marker.scale.z = 0.12;
  marker.color.r = marker.color.g = marker.color.b = 1.0f;
  marker.color.a = 1.0f;
  marker.text = text;
  progress_pub_.publish(marker);
}
}  // namespace rover_turn_assist::nodes
