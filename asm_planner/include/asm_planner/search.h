/// @file search.h
/// A* over the base or the extended assembly graph, successors generated on demand, with three
/// ways to use the edge evaluator (see README, "Search"):
/// - extended + LAZY: lazy weighted A* — an edge carries its optimistic cost until its target is
///   popped, then it is evaluated; impassable edges are dropped and the search goes on;
/// - extended + EAGER: the paper's way, every edge evaluated when its source is expanded;
/// - BASE: the paper's first method — search the base graph with optimistic costs, instantiate
///   the candidate sequence step by step, mark a failing edge impassable and search again.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/assignment.h"
#include "asm_planner/cost_models.h"
#include "asm_planner/outcome.h"
#include "asm_planner/plan.h"

namespace asm_planner
{
/// Which graph the search walks.
enum class GraphKind
{
  BASE,      ///< structure states; the approach pose of a step is chosen when instantiating
  EXTENDED,  ///< structure state + where the robot stands
};

/// When edges of the extended graph are evaluated.
enum class SearchMode
{
  LAZY,
  EAGER,
};

/// An edge the search must not use: installing `component` into `state` (from `approach`, or
/// from any approach when -1).
struct ImpassableEdge
{
  std::vector<int> state;  ///< installed components of the source state (ascending)
  int component = -1;
  int approach = -1;
};

/// Options of one search.
struct SearchOptions
{
  GraphKind graph = GraphKind::EXTENDED;
  SearchMode mode = SearchMode::LAZY;
  double time_limit = 60.0;  ///< seconds; <= 0 is rejected
  /// The deterministic limit (as DriveOptions::max_iterations is the drive planner's): the
  /// most edge evaluations (calls of the evaluator, cached ones included) the whole solve()
  /// makes before it answers TIMEOUT. The fractions escalate_after and base_fallback_after
  /// apply to it as to the time limit. With it set and the time limit well beyond what it
  /// takes, the answer does not depend on the machine's speed or load. 0: none (the time
  /// limit alone).
  uint64_t max_evaluations = 0;
  unsigned seed = 0;          ///< breaks ties between equal-cost candidates
  bool use_heuristic = true;  ///< false: Dijkstra (h = 0)
  int max_iterations = 1000;  ///< BASE: most candidate sequences instantiated (then TIMEOUT)
  std::vector<ImpassableEdge> impassable;
  /// Re-plan: the robot starts at `start_pose` instead of the goal's start pose.
  bool use_start_pose = false;
  Pose2D start_pose;
  /// Re-plan, with use_start_pose: where the structure stands when the robot sets off from
  /// `start_pose` (EdgeQuery::structure of the first steps' evaluations).
  StructureOffset start_structure;
  /// Weighted A*: f = g + weight * h. 1 is optimal; w > 1 returns a plan costing at most w times
  /// the optimum (bounded suboptimal). Must be finite and in [1, MAX_WEIGHT].
  double weight = 1.0;
  /// Anytime (restarting weighted A*): search with `weight`, then again with a smaller weight
  /// (1 + (w - 1) / 2, down to 1) while time is left, keeping the best plan; evaluations are
  /// cached by the evaluator, so later runs reuse them. The result's cost_bound is the best
  /// lower bound any run proved.
  bool anytime = false;
  /// Escalation (the other way round, for answers that must come in time, e.g. re-plans): a
  /// weighted run that has no plan after this fraction of the time left is stopped and the
  /// search starts again with twice the weight (up to MAX_WEIGHT, which gets all the time
  /// left), reusing the evaluator's cache. 0: off. In [0, 1); not with `anytime`. The result's
  /// weight is the last run's, its cost_bound the best any run proved.
  double escalate_after = 0.0;
  /// Fallback (for answers that must come in time, e.g. re-plans): an extended-graph search
  /// with no plan after this fraction of the time limit stops, and the paper's base-graph
  /// method (GraphKind::BASE: the cheapest symbolic order, instantiated step by step, a failing
  /// step's edge marked impassable, again; its symbolic search with weight at least 2) gets the
  /// time left. Its plan is feasible (every edge evaluated), not bounded by `weight`: the
  /// result's weight is then cost / cost_bound (the extended search's bound; 0 when it proved
  /// none). A base-graph INFEASIBLE proves nothing (it drops whole base edges), so the answer
  /// stays the extended search's TIMEOUT. 0: off. In [0, 1).
  double base_fallback_after = 0.0;
  /// Lazy search: how many unevaluated edges at the top of the open list are evaluated together,
  /// one thread each, when the evaluator is expensive (EdgeCostModel::parallelSafe()). A fixed
  /// number, not the machine's core count, so the same inputs give the same plan anywhere.
  int threads = 1;
  /// Extended graph: drop the nodes whose structure holds one into which some missing
  /// component's every approach was found impassable for good (EdgeCost::lasting; DeadEnds).
  /// Their subtrees can never reach the goal in the planner's model, so the search backs out
  /// of an order as soon as it dooms a component, not after trying every completion. The
  /// premise can fail (a drive RRTConnect misses in one structure it may find in a larger one),
  /// so an INFEASIBLE that dropped dead ends still hands over to base_fallback_after's method,
  /// with the share of the budget it gets after a TIMEOUT (the rest stays the caller's).
  /// `replan` turns it on, planner_node's re-plans with ~replan_dead_ends (their lattice
  /// fallbacks never); off by default, so that the first plans of the scenarios stay as they were
  /// (on, the four-square plan costs 0.2 % more and takes a fifth of the evaluations).
  bool dead_ends = false;
};

/// Largest weight SearchOptions::weight accepts.
constexpr double MAX_WEIGHT = 100.0;

/// Work done by a search.
struct SearchStats
{
  uint64_t expansions = 0;
  uint64_t generated = 0;
  uint64_t edges_evaluated = 0;   ///< calls of the edge evaluator
  uint64_t edges_impassable = 0;  ///< of which impassable
  /// Nodes dropped unexpanded (or unevaluated) as dead ends: their structure holds one into
  /// which some missing component's every approach is impassable for good (DeadEnds).
  uint64_t dead_ends = 0;
  int iterations = 1;   ///< BASE: candidate sequences tried
  int runs = 1;         ///< anytime, escalation: weighted A* runs
  double weight = 1.0;  ///< the plan costs at most this times the optimum (anytime: the last run's)
  /// A proven lower bound on the optimal plan cost over the same graph and evaluator: the
  /// smallest unweighted f = g + h left in the open list when the search stopped (or the plan's
  /// cost when nothing cheaper is left). 0 when unknown. With weight 1 it equals the plan cost.
  double cost_bound = 0.0;
  double seconds = 0.0;
};

/// A search result: SUCCESS with a plan, INFEASIBLE, TIMEOUT or INVALID_REQUEST.
struct PlanResult
{
  Outcome outcome;
  Plan plan;
  SearchStats stats;
};

/// A* planner. setup() fixes the options, solve() searches, clear() forgets the search data.
/// `costs` evaluates edges; `optimistic` (which must never exceed `costs` on any edge) is used
/// for unevaluated edges by LAZY and BASE; without it both behave like EAGER on `costs`.
class AssemblyPlanner
{
 public:
  AssemblyPlanner(const AssemblyGraph& graph, EdgeCostModel& costs,
                  EdgeCostModel* optimistic = nullptr);

  void setup(const SearchOptions& options);
  const SearchOptions& options() const { return options_; }
  /// Plans from `initial` (nullptr: empty structure) with the robot at `start_position`.
  PlanResult solve(const Word* initial = nullptr, int start_position = START_POSITION);
  void clear();

  /// Admissible, consistent heuristic. Extended graph: the missing components' install bounds
  /// plus their retrieve bounds, each retrieved from a different place the robot can still
  /// stand (where it is now, or an approach pose of another missing component): a minimum-cost
  /// assignment, or for more than 48 missing components a feasible dual of that assignment
  /// (row then column minima). Base
  /// graph: the sum of the missing components' lower bounds.
  double heuristic(const Word* state, int position) const;

 private:
  struct Node
  {
    uint32_t state;
    int32_t position;
    uint32_t parent;
    int32_t component;
    int32_t approach;
    double g;
    double h;  ///< heuristic of (state, position)
    bool evaluated;
  };
  /// An expanded node with many missing components: its missing list and the optimal dual of
  /// its retrieve assignment, from which its children's heuristics follow.
  struct Expansion
  {
    std::vector<int> missing;
    AssignmentDuals duals;
  };
  /// Install bounds plus the state bound of the missing components (listed into `missing`).
  double installPart(const Word* state, int position, std::vector<int>& missing) const;
  /// The retrieve assignment's cost matrix ((m + 1) x (m + 1)) at `position`.
  void retrieveMatrix(const std::vector<int>& missing, int position,
                      std::vector<double>& cost) const;
  /// Expanding a node (extended graph): solves its retrieve assignment (warm-started from its
  /// parent's when cached) and caches it for its children.
  const Expansion* expand(uint32_t node_index, const Word* state, int position);
  /// Warm start of a child's assignment (matrix `cost`) from its parent's optimal dual.
  void inheritDuals(const Expansion& parent, int component, const std::vector<double>& cost,
                    AssignmentDuals& duals) const;
  /// The heuristic of a child of an expanded node: its exact assignment warm-started from the
  /// node's optimal dual (O(m^2)), or beyond the exact limit that dual itself (O(m)).
  double childHeuristic(const Expansion& parent, const Word* child_state, int component,
                        int child_position) const;
  /// What a search (or a part of one) may spend: wall-clock seconds and edge evaluations
  /// (infinite: SearchOptions::max_evaluations is 0).
  struct Budget
  {
    double seconds = 0.0;
    double evaluations = 0.0;
    /// This fraction of both.
    Budget part(double fraction) const { return {seconds * fraction, evaluations * fraction}; }
    /// What is left after `spent_s` seconds and `spent_evaluations` evaluations.
    Budget after(double spent_s, uint64_t spent_evaluations) const
    {
      return {seconds - spent_s, evaluations - static_cast<double>(spent_evaluations)};
    }
    bool spent() const { return seconds <= 0.0 || evaluations <= 0.0; }
    /// "the time limit of 60 s" or "the budget of 4000 edge evaluations (time limit 60 s)".
    std::string describe() const;
  };
  /// SearchOptions::escalate_after: weighted runs with doubling weights until one answers.
  PlanResult searchEscalating(const Word* initial, int start_position, const Budget& budget,
                              const std::vector<ImpassableEdge>& impassable);
  /// One weighted A* run (SearchOptions::anytime repeats it).
  PlanResult searchWeighted(const Word* initial, int start_position, const Budget& budget,
                            const std::vector<ImpassableEdge>& impassable, double weight);

  /// One A* run over the graph of options_.graph; BASE runs use only the optimistic model.
  PlanResult search(const Word* initial, int start_position, const Budget& budget,
                    const std::vector<ImpassableEdge>& impassable);
  /// BASE: repeat search + instantiate until a candidate instantiates, within `budget`.
  PlanResult solveBase(const Word* initial, int start_position, const Budget& budget);
  /// SearchOptions::base_fallback_after: the extended search, then the base-graph method.
  PlanResult searchWithFallback(const Word* initial, int start_position, const Budget& budget);
  PlanResult extract(uint32_t goal_node, const SearchStats& stats) const;
  bool isImpassable(const Word* source, int component, int approach,
                    const std::vector<ImpassableEdge>& impassable) const;
  /// The query of an edge, with the re-plan start pose when the robot is at START_POSITION.
  EdgeQuery query(const Word* source, int component, int approach, int position) const;
  double retrieveBound(int position, int component) const;
  Pose2D robotPose(int position) const;

  void prepareHeuristic();

  const AssemblyGraph& graph_;
  EdgeCostModel& costs_;
  /// nearest_[from * n + c]: smallest retrieve bound to c from any approach pose of `from`.
  std::vector<double> nearest_;
  std::unordered_map<uint32_t, Expansion> expansions_;
  std::deque<uint32_t> expansion_order_;
  EdgeCostModel* optimistic_;
  SearchOptions options_;
  StateTable states_;
  std::vector<Node> nodes_;
};

const char* graphName(GraphKind kind);
const char* modeName(SearchMode mode);

/// Fills a step's parameters from an evaluation (costs, paths, crane steps).
void applyEvaluation(PlanStep& step, const EdgeCost& e);

}  // namespace asm_planner
