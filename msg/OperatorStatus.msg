# operator_console_node's state (topic operator_status, latched, published on every change).
std_msgs/Header header
uint8 IDLE=0
uint8 PREVIEWING=1
uint8 EXECUTING=2
uint8 state
string state_name                # idle, previewing, executing
bool auto_execute                # previews are executed without confirmation
uint32 preview_id                # the preview awaiting a decision (0: none)
uint32 executing_id              # the maneuver executing, or the last one executed (0: none yet)
uint32 finished_id               # the last maneuver whose execution ended, any outcome (0: none yet)
string method                    # of the executing maneuver, else of the preview
uint32 segment_index             # segment being driven, 0-based
uint32 segment_count             # segments of the executing maneuver
float64 progress                 # fraction of its length driven, 0..1
float64 remaining_s              # driving time left at the planned speed [s]
uint8 OUTCOME_NONE=0
uint8 OUTCOME_SUCCEEDED=1
uint8 OUTCOME_FAILED=2
uint8 OUTCOME_CANCELLED=3
uint8 outcome                    # of the last execution that ended
string outcome_name              # none, succeeded, failed, cancelled
string outcome_message
float64 final_position_error_m   # the bridge's, after the last execution [m]
float64 final_heading_error_rad  # [rad]
bool executor_connected          # execute_maneuver's server is up
uint8 refusal_code               # the last goal's maneuver_refusal error_code (0: the last goal got a preview, or none refused)
string refusal_reason            # its reason in plain words
uint8 SWEEP_IDLE=0
uint8 SWEEP_REQUESTED=1          # a sweep goal was sent (action `sweep`), no feedback yet
uint8 SWEEP_RUNNING=2            # the sweep action reports its scans
uint8 sweep_state
uint32 sweep_id                  # the last completed sweep (SweepInfo.sweep_id; 0: none seen)
uint32 sweep_scans_done          # scans of the running sweep so far
uint32 sweep_scans_total         # scans the running sweep will take (0: not known)
float64 sweep_progress           # fraction of the running sweep done, 0..1 (1 when it finished)
string message                   # what just happened, in words
