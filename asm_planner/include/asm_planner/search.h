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
#include <string>
#include <vector>

#include "asm_planner/assembly_graph.h"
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
  double time_limit = 60.0;   ///< seconds; <= 0 is rejected
  unsigned seed = 0;          ///< breaks ties between equal-cost candidates
  bool use_heuristic = true;  ///< false: Dijkstra (h = 0)
  int max_iterations = 1000;  ///< BASE: most candidate sequences instantiated
  std::vector<ImpassableEdge> impassable;
  /// Re-plan: the robot starts at `start_pose` instead of the goal's start pose.
  bool use_start_pose = false;
  Pose2D start_pose;
};

/// Work done by a search.
struct SearchStats
{
  uint64_t expansions = 0;
  uint64_t generated = 0;
  uint64_t edges_evaluated = 0;   ///< calls of the edge evaluator
  uint64_t edges_impassable = 0;  ///< of which impassable
  int iterations = 1;             ///< BASE: candidate sequences tried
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
  /// assignment, or for more than 48 missing components the nearest such place each. Base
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
    bool evaluated;
  };

  /// One A* run over the graph of options_.graph; BASE runs use only the optimistic model.
  PlanResult search(const Word* initial, int start_position, double deadline_s,
                    const std::vector<ImpassableEdge>& impassable);
  /// BASE: repeat search + instantiate until a candidate instantiates.
  PlanResult solveBase(const Word* initial, int start_position);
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
  /// Per component: every robot position (of another component) sorted by retrieve bound.
  std::vector<std::vector<std::pair<double, int>>> predecessors_;
  /// nearest_[from * n + c]: smallest retrieve bound to c from any approach pose of `from`.
  std::vector<double> nearest_;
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
