/// @file operator_interface.h
/// Sliding autonomy (level 4): the operator decides what happens after a failure the automatic
/// levels could not recover from. Requests are asynchronous: the executive keeps ticking (and
/// stays haltable) while the decision is pending.
#pragma once

#include <string>
#include <vector>

#include "asm_executive/failure.h"
#include "asm_executive/types.h"

namespace asm_executive
{
/// What the operator is told.
struct DecisionContext
{
  int request_id = 0;  ///< increases with every request of one executive
  std::string reason;  ///< why the operator is asked ("re-plan failed: INFEASIBLE ...")
  Failure failure;     ///< the failure, with the history of what was tried
  int step = -1;       ///< the failed step (-1: a setup task failed)
  std::string component_id;
  std::vector<int> installed;  ///< current structure
  int carried = -1;
  int braced = -1;
  bool has_robot_pose = false;
  Pose2D robot_pose;
};

/// The operator's answer.
enum class DecisionKind
{
  PENDING,       ///< not answered yet
  RETRY,         ///< run the failed step (or setup task) again from where it failed
  DONE_BY_HAND,  ///< the operator finished by hand: `installed` is the structure now; re-plan
  ABORT,         ///< stop: the assembly fails
};

/// "PENDING", "RETRY", "DONE_BY_HAND", "ABORT".
const char* decisionKindName(DecisionKind kind);

/// A decision.
struct Decision
{
  DecisionKind kind = DecisionKind::PENDING;
  std::vector<int> installed;  ///< DONE_BY_HAND: the structure after the manual work
  int carried = -1;            ///< DONE_BY_HAND: what the robot still holds (-1: nothing)
  int braced = -1;             ///< DONE_BY_HAND: what the crane still braces (-1: nothing)
  std::string note;

  /// PENDING.
  static Decision pending() { return {}; }
  /// RETRY.
  static Decision retry();
  /// DONE_BY_HAND with the resulting structure (robots left clean unless told otherwise).
  static Decision doneByHand(std::vector<int> installed, int carried = -1, int braced = -1);
  /// ABORT.
  static Decision abort(std::string note = {});
};

/// The operator console (a ROS topic pair later; a fake in tests).
class OperatorInterface
{
 public:
  virtual ~OperatorInterface() = default;
  /// Asks for a decision. Must not block.
  virtual void request(const DecisionContext& context) = 0;
  /// The decision on the last request, PENDING until answered. Must not block.
  virtual Decision poll() = 0;
  /// The request is withdrawn (the executive was halted).
  virtual void cancel() {}
};

}  // namespace asm_executive
