/// @file planner_interface.h
/// What the executive asks of the planner (levels 2 and 3). Implemented later by a ROS service
/// client of planner_node; by fakes in the tests. The executive never links planner code.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "asm_executive/failure.h"
#include "asm_executive/types.h"

namespace asm_executive
{
/// An edge of the assembly graph the re-plan must not use.
struct ImpassableEdge
{
  std::vector<int> state;  ///< installed components of the edge's source state (ascending)
  int component = -1;
  int approach = -1;  ///< -1: every approach
};

/// Answer to a repair request.
struct RepairAnswer
{
  OutcomeCode code = OutcomeCode::NO_REPAIR;
  std::string message;
  std::optional<StepParams> step;     ///< SUCCESS: the failed step, re-parameterised
  std::vector<StepParams> following;  ///< SUCCESS: the later steps re-parameterised (empty: same)
};

/// The state a re-plan starts from.
struct ReplanQuery
{
  std::vector<int> installed;  ///< current structure (ascending)
  bool has_robot_pose = false;
  Pose2D robot_pose;
  int carried = -1;  ///< component the robot holds, or -1
  int braced = -1;   ///< component the crane braces, or -1
  std::vector<ImpassableEdge> impassable;
  std::vector<Obstacle> obstacles;  ///< observed since the plan was made
  /// The carrying drive the robot was on (the failed step's install path) and the approach it
  /// carried for: a ReturnComponent with no path of its own backs out along it.
  std::vector<Pose2D> retrace;
  int retrace_approach = 0;
  /// Where the structure stands (WorldState::structure_dx, dy): the setup tasks' drives, and
  /// the first step's from where the robot stands, are planned round it there.
  double structure_dx = 0.0;
  double structure_dy = 0.0;
  /// Only the setup tasks that bring the robot to a safe state (ReplanAnswer::safe_setup), no
  /// search and no new plan: asked once no re-plan is left, before the operator is.
  bool setup_only = false;
};

/// Answer to a re-plan request.
struct ReplanAnswer
{
  OutcomeCode code = OutcomeCode::INFEASIBLE;
  std::string message;
  std::vector<SetupTaskParams> setup;  ///< SUCCESS: run first (ReturnComponent, ReleaseBrace)
  std::vector<StepParams> steps;       ///< SUCCESS: the new sequence to the goal
  /// Whatever the code: the setup tasks alone, which bring the robot to a safe state (the
  /// carried component back in its slot, the brace released); empty when none is needed or
  /// the planner found no way to return the component.
  std::vector<SetupTaskParams> safe_setup;
};

/// The planner as the executive sees it. Calls are synchronous; an implementation bounds them
/// with a timeout and answers TIMEOUT (with a message) when the planner cannot be reached.
/// The implementation tracks which plan the step indices refer to (the one it last produced or
/// was told about).
class PlannerInterface
{
 public:
  virtual ~PlannerInterface() = default;
  /// Another parameterisation of step `step` of the current plan after `failure`.
  virtual RepairAnswer repair(int step, const Failure& failure) = 0;
  /// A new sequence from `query`'s state to the goal, with the setup tasks it needs first.
  virtual ReplanAnswer replan(const ReplanQuery& query) = 0;
};

}  // namespace asm_executive
