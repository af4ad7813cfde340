/// @file recovery.h
/// Plan repair and re-planning (the paper's levels 2 and 3), reusing the planner's evaluator
/// and its cached evaluations.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asm_planner/search.h"

namespace asm_planner
{
/// What the executive learned from a failed step.
struct FailureReport
{
  int step = -1;  ///< 0-based index into the plan's steps
  std::string
      subtask;  ///< RetrieveComponent, BraceStructure, RepositionStructure, InstallComponent
  std::string behaviour;  ///< Goto, Align, Manipulate, Brace, Reposition, ... ("" when unknown)
  std::string failure;    ///< the behaviour's failure type (BLOCKED, STALLED, ...)
  bool has_robot_pose = false;
  Pose2D robot_pose;                    ///< where the robot stopped (world)
  bool carrying = false;                ///< the robot holds the step's component
  double progress = 0.0;                ///< fraction of the sub-task done when it failed, 0 .. 1
  std::vector<ObstacleSpec> obstacles;  ///< observed obstacles (new knowledge)
  /// Where the structure stands (the last RepositionStructure's offset): the repaired drives
  /// are planned round it there (EdgeQuery::structure). At most the crane's max_reposition.
  StructureOffset structure_offset;
};

/// Evaluator work done by a recovery call.
struct RecoveryStats
{
  uint64_t edges_evaluated = 0;  ///< evaluations computed
  uint64_t edges_reused = 0;     ///< evaluations answered from the cache
  double seconds = 0.0;
};

/// Repair: SUCCESS with the plan re-parameterised from the failed step on, NO_REPAIR with the
/// reason, or INVALID_REQUEST.
struct RepairResult
{
  Outcome outcome;
  Plan plan;
  RecoveryStats stats;
};

/// The state a re-plan starts from.
struct ReplanRequest
{
  std::vector<int> installed;  ///< component indices of the current structure
  bool has_robot_pose = false;
  Pose2D robot_pose;  ///< default: the goal's start pose
  int carried = -1;   ///< component the robot holds, or -1
  int braced = -1;    ///< component the crane braces, or -1
  std::vector<ImpassableEdge> impassable;
  std::vector<ObstacleSpec> obstacles;
  /// The carrying drive the robot was on when it stopped (the failed step's install path, from
  /// the pick pose; empty: none), and the approach it carried `carried` for. When the
  /// ReturnComponent finds no path of its own, it drives back along this one (see
  /// EdgeCostModel::evaluateRetrace): a robot that drove a beam into a corridor too narrow to
  /// turn in can always back out the way it came.
  std::vector<Pose2D> retrace;
  int retrace_approach = 0;
  /// Where the structure stands (the last RepositionStructure's offset): the setup tasks'
  /// drives, and the first step's from where the robot stands, are planned round it there
  /// (EdgeQuery::structure). The later steps assume the goal's placement, as every plan does.
  /// At most the crane's max_reposition from it.
  StructureOffset structure_offset;
  /// Only the setup tasks, no search: SUCCESS with ReplanResult::safe_setup (and the plan's
  /// setup) and no steps, INFEASIBLE when the carried component cannot be returned. What an
  /// executive that may not re-plan any more runs before it asks the operator.
  bool setup_only = false;
};

/// Re-plan: SUCCESS with setup tasks and steps from the current state to the goal.
struct ReplanResult
{
  Outcome outcome;
  Plan plan;
  /// The setup tasks alone (ReturnComponent of the carried component, ReleaseBrace), also when
  /// the search found no plan: what brings the robot to a safe state before an operator is
  /// asked. Empty when none is needed, the request was refused, or ReturnComponent has no path.
  std::vector<SetupTask> safe_setup;
  SearchStats search;
  RecoveryStats stats;
};

/// A re-plan fallback (RecoveryPlanner::addReplanFallback): another evaluator a re-plan that
/// found no plan is made again on.
struct ReplanFallback
{
  /// The evaluator: it must know the obstacles the main one knows (a request's own are given to
  /// every evaluator) and outlive the planner.
  EdgeCostModel* costs = nullptr;
  EdgeCostModel* optimistic = nullptr;  ///< its optimistic model (nullptr: none)
  /// s it may take (<= 0: the options' limit), never more than what is left of the options'
  /// limit after the tries before it (none left: not tried, and the outcome says so).
  double time_limit = 0.0;
  /// Its SearchOptions::max_evaluations, the deterministic limit (0: the options').
  uint64_t max_evaluations = 0;
  std::string name;  ///< what it is in messages ("with ...")
};

/// Repairs and re-plans against one graph and evaluator (shared with the planner that made the
/// plan, so cached evaluations are reused).
class RecoveryPlanner
{
 public:
  RecoveryPlanner(const AssemblyGraph& graph, EdgeCostModel& costs, EdgeCostModel* optimistic,
                  const SearchOptions& options);

  /// Another parameterisation of the failed step (another approach pose or path, the same end
  /// state), consistent with the rest of the plan under everything now known.
  RepairResult repair(const Plan& plan, const FailureReport& failure);
  /// A new sequence from the request's state to the goal, prefixed by the setup tasks. With
  /// fallbacks added, a re-plan that ends TIMEOUT or INFEASIBLE is made again on each in turn
  /// until one finds a plan: its SUCCESS says which and what the tries before it found; a
  /// failure of all keeps the first outcome, with each fallback's reason appended.
  ReplanResult replan(const ReplanRequest& request);
  /// Adds a fallback, tried after the ones added before it on a re-plan that no earlier try
  /// found a plan for (see ReplanFallback). No fallback by default.
  void addReplanFallback(ReplanFallback fallback);

 private:
  Outcome checkObstacles(const std::vector<ObstacleSpec>& obstacles) const;
  /// INVALID_REQUEST unless finite and within the crane's max_reposition.
  Outcome checkStructureOffset(const StructureOffset& offset) const;
  ReplanResult replanOn(EdgeCostModel& costs, EdgeCostModel* optimistic, double time_limit,
                        uint64_t max_evaluations, bool dead_ends, const ReplanRequest& request);

  const AssemblyGraph& graph_;
  EdgeCostModel& costs_;
  EdgeCostModel* optimistic_;
  SearchOptions options_;
  std::vector<ReplanFallback> fallbacks_;
};

}  // namespace asm_planner
