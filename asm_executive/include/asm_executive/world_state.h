/// @file world_state.h
/// What the executive knows about the world: updated by behaviour results, read by the recovery
/// levels (the state a repair or re-plan starts from) and saved as progress.
#pragma once

#include <set>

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

/// The executive's world model.
struct WorldState
{
  std::set<int> installed;  ///< component indices of the current structure
  int carried = -1;         ///< component the robot holds, or -1
  int braced = -1;          ///< component the crane braces, or -1
  bool has_robot_pose = false;
  Pose2D robot_pose;  ///< last pose a behaviour reported (world)
  RecoveryCounters recoveries;

  /// True when the crane braces a component.
  bool isBraced() const { return braced >= 0; }
  /// True when the robot holds a component.
  bool isCarrying() const { return carried >= 0; }
};

}  // namespace asm_executive
