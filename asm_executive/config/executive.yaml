# executive_node parameters (load into the node's private namespace). Every value here is the
# default the node uses when the parameter is missing.

# --- connections ---------------------------------------------------------------------------
actions:                      # behaviour action servers (relative names resolve in the node's namespace)
  goto: sim/goto
  align: sim/align
  manipulate: sim/manipulate
  brace: sim/brace            # also ReleaseBrace (goal.release = true)
  reposition: sim/reposition
services:                     # planner_node services
  plan: planner_node/plan
  repair: planner_node/repair
  replan: planner_node/replan
  graph_stats: planner_node/graph_stats
planner_timeout: 10.0         # s to wait for a missing planner service; then PLANNER_UNAVAILABLE
plan_time_limit: 30.0         # s: time_limit of plan / replan requests (a goal's time_limit > 0 overrides it for plan)
behaviour_server_timeout: 5.0 # s a behaviour waits for its action server; then it fails UNAVAILABLE
rate: 50.0                    # Hz: tick rate of the task tree (ROS time)
progress_file: ""             # saved after every step; an existing file at goal start is resumed by re-planning ("": none)
operator: true                # level 4 through ~operator_request / ~operator_decision (false: unrecovered failures fail the goal)

# --- recovery policy (asm_executive::ExecutiveConfig) --------------------------------------
# Level 1: retries per failure type, merged over these defaults (types not listed: 0).
retry_limits:
  BLOCKED: 2
  STALLED: 2
  MARKERS_NOT_VISIBLE: 3
  MISALIGNED: 2
  GRASP_FAILED: 2
  COLLISION_STOP: 1
  TIMEOUT: 1
  BRACE_FAILED: 1
  REPOSITION_FAILED: 1
  CONNECTION_FAILED: 1
# Per-behaviour replacement of retry_limits, e.g. {Goto: {BLOCKED: 4}}; Kinds: Goto, Align,
# Manipulate, Brace, Reposition, ReturnComponent, ReleaseBrace.
behaviour_retry_limits: {}
retry_delay: 0.0              # s before a level-1 retry
timeouts: {}                  # behaviour timeouts in s per kind, e.g. {Goto: 120}; exceeded: halt, TIMEOUT
max_repairs_per_step: 2       # level 2 attempts per step
max_replans: 3                # level 3 attempts per assembly
operator_mode: false          # true: every failure past level 1 goes straight to the operator
operator_only: [ESTOP, PREEMPTED, UNAVAILABLE, DROPPED]   # types that skip repair and re-plan (DROPPED: not picked up where it fell)
pickup_attempts: 3            # a component dropped in transit is grasped where it fell and the behaviour run again, up to this many times
crane_parallel: false         # crane sub-tasks concurrent with RetrieveComponent
dock_align: true              # drives stop at the run-in point, Align, then dock (corrects drift first)
pre_align_distance: 1.5       # ... and Align on the way too, this far before the run-in point (if in view; 0: off)
align_interval: 3.0           # ... and at waypoints every this many metres of path (if in view; 0: off)
relocalise_on_retry: true     # before a retry of a blocked drive or a blind Align: an optional Align on every marker of the plan
look_around: true             # a relocalising Align before a drive's retry that sees nothing: turn left, right, about and look again (without a load)
look_back_distance: 0.4       # ... a run-in (or run-in-less end) Align that saw nothing backs out this far, looks, drives back, before each retry (0: off)
align_before_grasp: true      # RetrieveComponent: Align on the component's markers before the grasp (false: Goto, grasp)
redock_distance: 0.15         # before a grasp or install: the base that an Align found further than this (m) from the drive's end drives back to it (0: off)
redock_yaw: 0.2               # ... or turned more than this (rad) from it
