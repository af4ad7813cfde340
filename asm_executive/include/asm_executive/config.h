/// @file config.h
/// Executive configuration (later filled from rosparam by the ROS shell).
#pragma once

#include <map>
#include <set>
#include <string>

#include "asm_executive/behaviour.h"
#include "asm_executive/handlers.h"

namespace asm_executive
{
/// Recovery policy and timing of the executive.
struct ExecutiveConfig
{
  /// Level 1: retries per failure type for every behaviour (see defaultRetryLimits()).
  RetryLimits retry_limits = defaultRetryLimits();
  /// Level 1: per-behaviour overrides; a kind listed here uses only its own limits.
  std::map<BehaviourKind, RetryLimits> behaviour_retry_limits;
  /// Level 1: seconds to wait before a retry.
  double retry_delay = 0.0;
  /// Behaviour timeouts in seconds (missing or <= 0: none).
  std::map<BehaviourKind, double> timeouts;
  /// Level 2: repair requests per step before the failure goes to re-planning.
  int max_repairs_per_step = 2;
  /// Level 3: re-plan requests per assembly before the failure goes to the operator.
  int max_replans = 3;
  /// Level 4: when true, every failure that escapes the behaviour retries goes straight to the
  /// operator (no automatic repair or re-plan): the operator decides each time.
  bool operator_mode = false;
  /// Failure types that skip repair and re-plan and go to the operator (or fail the assembly):
  /// the planner cannot fix an emergency stop, a foreign preemption or a missing server.
  /// DROPPED reaches them only when the component could not be picked up where it fell (see
  /// pickup_attempts): the planner fetches components from their slots, and it lies elsewhere.
  std::set<FailureType> operator_only = {FailureType::ESTOP, FailureType::PREEMPTED,
                                         FailureType::UNAVAILABLE, FailureType::DROPPED};
  /// Level 1: how many times a component dropped in transit is grasped where it fell and the
  /// interrupted behaviour run again, on one behaviour (each pick-up with the grasp's retries).
  /// 0: never (the drop goes on up).
  int pickup_attempts = 3;
  /// When true, BraceStructure / RepositionStructure run concurrently with RetrieveComponent
  /// (serial constraints: Brace before Reposition, both and Retrieve before Install).
  bool crane_parallel = false;
  /// When true, RetrieveComponent runs Align (the component's own markers) between its Goto and
  /// the grasp. False: Goto then grasp; the grasp tolerates the drift, and InstallComponent's
  /// Align corrects the odometry before the install. At a storage slot only one face of the
  /// component looks at the camera, so the simulator (2 markers needed) refuses that Align.
  bool align_before_grasp = true;
  /// Drives of three or more waypoints stop one waypoint short (the planner's run-in point),
  /// Align there on the step's markers, then drive the last segment from the corrected pose:
  /// odometry drift is corrected before the robot docks at a slot or at the structure.
  /// Off in the core's defaults (one Goto per drive); executive_node turns it on
  /// (config/executive.yaml).
  bool dock_align = false;
  /// With dock_align: a drive whose path reaches its run-in point over more than this distance
  /// (m) also stops at its last waypoint at least this far before the run-in point and Aligns
  /// there, if the markers are in view (a failed Align there is ignored). The drift of the long
  /// drive is then corrected before the robot comes near the structure, not only at the run-in
  /// point, where a lateral error swings a carried beam into its neighbours. <= 0: off.
  double pre_align_distance = 0.0;
  /// With dock_align: optional Aligns also at the waypoints of a drive where this much path (m)
  /// was driven since the last one (the drift grows with distance and turns). <= 0: off.
  double align_interval = 0.0;
  /// Before each retry of a Goto (or ReturnComponent) that ended BLOCKED or COLLISION_STOP, of a
  /// ReturnComponent whose put-down failed (GRASP_FAILED: the slot out of reach), and of an
  /// Align that ended MARKERS_NOT_VISIBLE, an optional Align on every marker of the plan
  /// (whatever is in view where the base stands): such a base has often drifted off its path,
  /// and the retry (and a repair after it) then starts from where it really is. Off in the
  /// core's defaults; executive_node turns it on.
  bool relocalise_on_retry = false;
  /// With relocalise_on_retry, for a drive without a load: when that Align sees no marker, the
  /// base turns in place a quarter turn left, a quarter turn right of where it faced, then about,
  /// with an optional Align after each turn, until one sees a marker (turns it cannot make are
  /// skipped). A base blocked facing away from every marker kept its wrong belief through
  /// every retry, repair and re-plan (campaign run 34: 35 cm off, 18 blind Aligns). Not with a
  /// load: a carried beam swept round was never checked. Off in the core's defaults;
  /// executive_node turns it on.
  bool look_around = false;
  /// With dock_align: before each retry of the Align at a run-in point that saw none of its
  /// markers, the base backs out this far (m) along the docking line, Aligns on any marker in
  /// view there (optional) and drives back to the run-in point; the same straight back from the
  /// end of a drive without a run-in point, before the retries of the Align there. A base that
  /// drifted too close to its markers, or beside them, has them out of its camera's view. <= 0: off
  /// (the retry Aligns on the spot, after relocalise_on_retry's Align).
  double look_back_distance = 0.0;
  /// Before the grasp at a slot (with align_before_grasp) and before the install: when the pose
  /// the final Align corrected lies further than this (m) from the drive's end, or is turned
  /// more than redock_yaw from it, the base drives straight back to the end (and Aligns there,
  /// optional) before it manipulates. Optional: a drive there that fails is ignored. The
  /// manipulation was planned from that pose, not from wherever the drift left the base.
  /// <= 0: off (the core's default; executive_node turns it on).
  double redock_distance = 0.0;
  /// See redock_distance (rad; <= 0: the heading is not checked).
  double redock_yaw = 0.0;

  /// The retry limits of `kind`.
  const RetryLimits& retryLimitsFor(BehaviourKind kind) const;
  /// The timeout of `kind` (0: none).
  double timeoutFor(BehaviourKind kind) const;
  /// BLOCKED 2, STALLED 2, MARKERS_NOT_VISIBLE 3, MISALIGNED 2, GRASP_FAILED 2, COLLISION_STOP 1,
  /// TIMEOUT 1, BRACE_FAILED 1, REPOSITION_FAILED 1, CONNECTION_FAILED 1; the rest 0.
  static RetryLimits defaultRetryLimits();
  /// Multi-line description (for logs and the README).
  std::string describe() const;
};

}  // namespace asm_executive
