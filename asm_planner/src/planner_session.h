/// @file planner_session.h
/// What planner_node keeps per goal across calls (model, graph, evaluators, observed obstacles,
/// graph counts) and per issued plan. ROS-free, but built only into planner_node.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/graph_counter.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/search.h"

namespace asm_planner
{
namespace node
{
/// Node-wide settings applied to every goal the node loads (~seed, ~weights/*).
struct GoalOverrides
{
  int seed = -1;                          ///< -1: the goal's planner.seed
  std::map<std::string, double> weights;  ///< the ~weights/* that are set (by name)
  bool drive_margin = false;              ///< ~drive_margin: drives keep DRIVE_MARGIN clearance
  double fixed_clearance = 0.0;           ///< ~fixed_clearance (DriveOptions::fixed_clearance)
  uint64_t lattice_states = 0;            ///< ~lattice_states (DriveOptions::lattice_states)
  /// ~replan_lattice_states: with the motion model and lattice_states 0, re-plans that find no
  /// plan try again with an evaluator whose DriveOptions::lattice_states is this (0: off)
  uint64_t replan_lattice_states = 0;
  /// ~replan_lattice_anywhere: with replan_lattice_states, a re-plan that the lattice past
  /// observed obstacles finds no plan for either tries a third time with the lattice anywhere
  bool replan_lattice_anywhere = false;
  /// ~return_lattice_states (DriveOptions::return_lattice_states)
  uint64_t return_lattice_states = DriveOptions().return_lattice_states;
};

/// Everything built from one goal (with the overrides and one cost model), kept across calls so
/// that repair and re-plan reuse the graph and the evaluator's cache.
struct GoalSession
{
  std::string key;  ///< sessionKey(): equal keys share a session
  std::string cost_model;
  GoalSpec goal;
  std::unique_ptr<AssemblyModel> model;
  std::unique_ptr<AssemblyGraph> graph;
  std::unique_ptr<GeometricProxyCost> proxy;
  std::unique_ptr<MotionEdgeEvaluator> motion;
  std::unique_ptr<MotionBoundCost> motion_bound;  ///< the optimistic model over `motion`
  /// The re-plans' lattice fallbacks over `motion`'s options (made at first use; see
  /// GoalOverrides::replan_lattice_states): past observed obstacles only, and anywhere
  /// (GoalOverrides::replan_lattice_anywhere).
  std::unique_ptr<LatticeFallback> lattice_near;
  std::unique_ptr<LatticeFallback> lattice_any;
  uint64_t replan_lattice_states = 0;    ///< GoalOverrides::replan_lattice_states
  bool replan_lattice_anywhere = false;  ///< GoalOverrides::replan_lattice_anywhere
  std::vector<ObstacleSpec> observed;    ///< proxy: obstacles reported (the proxy ignores them)
  bool counted = false;                  ///< counts / count_outcome hold the (cached) count
  Outcome count_outcome;
  GraphCounts counts;

  /// The evaluator searches use (motion, or the proxy).
  EdgeCostModel& costs() { return motion ? static_cast<EdgeCostModel&>(*motion) : *proxy; }
  /// The optimistic model of lazy and base searches (nullptr when costs() is the proxy).
  EdgeCostModel* optimistic() { return motion_bound.get(); }
  /// Evaluations computed / answered from the cache so far (the proxy counts none: no cache).
  uint64_t computed() { return costs().computedEvaluations(); }
  uint64_t reused() { return costs().reusedEvaluations(); }
  /// A re-plan's lattice fallback, told every obstacle `motion` knows (lattice_near, or with
  /// `anywhere` lattice_any); nullptr when off.
  LatticeFallback* replanFallback(bool anywhere);
  /// Obstacles reported by repair / re-plan requests so far.
  std::vector<ObstacleSpec> observedObstacles() const
  {
    return motion ? motion->observedObstacles() : observed;
  }
};

/// A plan the node issued, with what made it.
struct IssuedPlan
{
  Plan plan;
  std::shared_ptr<GoalSession> session;
  SearchOptions options;  ///< the search options repair and re-plan of this plan use
};

/// Parses a goal file (or, when `file` is empty, the inline YAML `yaml`, named "goal_yaml" in
/// messages), then applies the overrides and `internal_rule` ("" keeps the goal's). INVALID_GOAL
/// with the first error and the error count; every error goes into `errors`.
Outcome readGoal(const std::string& file, const std::string& yaml, const GoalOverrides& overrides,
                 const std::string& internal_rule, GoalSpec& goal,
                 std::vector<std::string>& errors);

/// Equal for the same goal content (graph, search mode and time limit aside) and cost model.
std::string sessionKey(const GoalSpec& goal, const std::string& cost_model);

/// Builds the model, graph and evaluators of a goal read by readGoal(). `cost_model` is "proxy"
/// or "motion" (motion options: the goal's, then the overrides' weights).
std::shared_ptr<GoalSession> makeSession(const GoalSpec& goal, const std::string& cost_model,
                                         const GoalOverrides& overrides);

}  // namespace node
}  // namespace asm_planner
