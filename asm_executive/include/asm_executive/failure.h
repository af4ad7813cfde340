/// @file failure.h
/// Typed failures: the exception objects that rise through the task tree (as in TDL).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "asm_executive/types.h"

namespace asm_executive
{
/// What went wrong. Behaviours report the physical types; the executive adds TIMEOUT (behaviour
/// timeouts), ABORTED (operator) and INTERNAL.
enum class FailureType
{
  BLOCKED,              ///< Goto: the path is blocked (an obstacle ahead)
  STALLED,              ///< Goto: no progress (wheel slip, skid-steer drift)
  MARKERS_NOT_VISIBLE,  ///< Align: required markers not (or no longer) in view
  GRASP_FAILED,         ///< Manipulate: the grasp did not close on the component
  MISALIGNED,           ///< Align / Manipulate: residual error above tolerance
  BRACE_FAILED,         ///< Brace / ReleaseBrace: the crane could not hold (or let go)
  REPOSITION_FAILED,    ///< Reposition: the crane could not move the structure
  CONNECTION_FAILED,    ///< Manipulate: a connection was not made
  COLLISION_STOP,       ///< any motion: stopped to avoid an impending collision
  TIMEOUT,              ///< the behaviour ran longer than its timeout
  PREEMPTED,            ///< the behaviour's server was preempted by someone else
  DROPPED,              ///< the carried component was dropped
  ESTOP,                ///< emergency stop
  UNAVAILABLE,          ///< the behaviour's server is not available
  PLANNER_UNAVAILABLE,  ///< the planner could not be reached
  ABORTED,              ///< the operator aborted the assembly
  INTERNAL,             ///< a bug or an unexpected state of the executive
};

/// Upper-case name of a failure type ("BLOCKED", ...).
const char* failureTypeName(FailureType type);
/// Parses a failureTypeName; false when unknown.
bool parseFailureType(const std::string& name, FailureType& type);
/// Every failure type, in declaration order.
const std::vector<FailureType>& allFailureTypes();

/// An obstacle a behaviour observed (new knowledge for repair and re-plan).
struct Obstacle
{
  std::string id;
  double x = 0.0, y = 0.0;            ///< centre (world)
  double size_x = 0.0, size_y = 0.0;  ///< edge lengths before rotation
  double yaw = 0.0;
  double height = 1.0;
};

/// A failure as it rises through the tree. Each level fills what it knows: the behaviour task
/// its name, the pose and the behaviour's progress; the sub-task its name; AssembleComponent the
/// step. Handlers append to `history` what they tried.
struct Failure
{
  FailureType type = FailureType::INTERNAL;
  std::string message;
  std::string behaviour;  ///< Goto, Align, Manipulate, Brace, Reposition, ReturnComponent, ...
  std::string
      subtask;    ///< RetrieveComponent, BraceStructure, RepositionStructure, InstallComponent
  int step = -1;  ///< 0-based index into the current plan's steps (-1: not in a step)
  std::string component_id;
  bool has_robot_pose = false;
  Pose2D robot_pose;              ///< where the robot stopped (world)
  double progress = 0.0;          ///< fraction of the failed *behaviour* done, 0 .. 1
  double subtask_progress = 0.0;  ///< fraction of the sub-task done, 0 .. 1
  bool carrying = false;          ///< the robot held the step's component when it failed
  /// Where the structure stood (WorldState::structure_dx, structure_dy).
  double structure_dx = 0.0;
  double structure_dy = 0.0;
  std::optional<Obstacle> obstacle;  ///< an observed obstacle, when the behaviour saw one
  bool operator_only = false;        ///< set by an EscalateHandler: skip repair and re-plan
  std::vector<std::string> history;  ///< what the recovery levels tried, oldest first

  /// A failure of `type` with `message`.
  static Failure make(FailureType type, std::string message);
  /// "BLOCKED in Goto of InstallComponent, step 2 (c2): path blocked [history...]".
  std::string describe() const;
};

}  // namespace asm_executive
