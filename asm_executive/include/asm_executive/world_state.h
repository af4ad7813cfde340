/// @file world_state.h
/// What the executive knows about the world: updated by behaviour results, read by the recovery
/// levels (the state a repair or re-plan starts from) and saved as progress.
#pragma once

#include <set>
#include <string>

#include "asm_executive/types.h"

namespace asm_executive
{
/// How often each recovery level was invoked (attempts, and those that recovered).
struct RecoveryCounters
{
  int contingency = 0;  ///< level 1: behaviour retries
  int repair = 0;       ///< level 2: planner repair requests
  int repair_succeeded = 0;
  int replan = 0;  ///< level 3: planner re-plan requests
  int replan_succeeded = 0;
  int operator_requests = 0;  ///< level 4: operator decisions asked for
  /// The failure the latest recovery (of any level) acted on, described; "" before the first.
  std::string last_failure;
};

/// A gripper operation the robot was asked for and has not answered yet: the write-ahead
/// record a restarted executive checks against what the gripper holds (reconcileInFlight(),
/// progress.h). Set before the goal goes out (Executive::setJournal saves it first), cleared
/// when the behaviour answers; a halted behaviour leaves it set (its outcome is unknown).
struct InFlight
{
  enum class Op
  {
    NONE,
    GRASP,    ///< Manipulate GRASP (from the slot, or a dropped or misplaced component)
    INSTALL,  ///< Manipulate INSTALL
    PLACE,    ///< ReturnComponent (the drive to the slot, then the put-down)
  };
  Op op = Op::NONE;
  int component = -1;

  bool active() const { return op != Op::NONE; }
};

/// Name of an in-flight operation ("NONE", "GRASP", "INSTALL", "PLACE").
const char* inFlightOpName(InFlight::Op op);
/// Parses inFlightOpName's output; false when unknown.
bool parseInFlightOp(const std::string& name, InFlight::Op& op);

/// The executive's world model.
struct WorldState
{
  std::set<int> installed;  ///< component indices of the current structure
  int carried = -1;         ///< component the robot holds, or -1
  int braced = -1;          ///< component the crane braces, or -1
  bool has_robot_pose = false;
  Pose2D robot_pose;  ///< last pose a behaviour reported (world)
  /// Where the structure stands: moved by (structure_dx, structure_dy) from the goal's
  /// placement by the last RepositionStructure that succeeded (m, world; the crane holds it
  /// shifted by the closing joint's misalignment, and it stays there).
  double structure_dx = 0.0;
  double structure_dy = 0.0;
  RecoveryCounters recoveries;
  InFlight in_flight;  ///< the gripper operation sent and not answered yet

  /// True when the crane braces a component.
  bool isBraced() const { return braced >= 0; }
  /// True when the robot holds a component.
  bool isCarrying() const { return carried >= 0; }
};

}  // namespace asm_executive
