/// @file cli_session.h
/// What every planning CLI sets up from a goal file: the model, the graph and the evaluators.
#pragma once

#include <cstdint>

#include <memory>
#include <string>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/search.h"

namespace asm_planner
{
namespace cli
{
/// Options shared by plan, repair and replan.
struct SessionFlags
{
  std::string graph;   ///< "" (goal's), base, extended
  std::string search;  ///< "" (goal's), lazy, eager
  /// proxy or motion. The proxy stays the default until the motion-evaluated lazy search meets
  /// its speed targets on the four-square lattice (issue 3).
  std::string cost = "proxy";
  std::string internal_rule;       ///< "" (goal's), unreachable, closed_cell, none
  long seed = -1;                  ///< -1: the goal's
  double time_limit = -1.0;        ///< <= 0: the goal's
  uint64_t max_evaluations = 0;    ///< SearchOptions::max_evaluations (0: none)
  double weight = 1.0;             ///< weighted A* (1: optimal)
  bool anytime = false;            ///< restarting weighted A* down to weight 1 while time is left
  bool dead_ends = false;          ///< SearchOptions::dead_ends
  double escalate_after = 0;       ///< SearchOptions::escalate_after (0: off)
  double base_fallback_after = 0;  ///< SearchOptions::base_fallback_after (0: off)
  int threads = 1;                 ///< lazy search: edges evaluated together (one thread each)
  bool drive_margin = false;     ///< motion: drives keep DRIVE_MARGIN where they can (as the loop)
  double fixed_clearance = 0.0;  ///< motion, with drive_margin: DriveOptions::fixed_clearance
  uint64_t lattice_states = 0;   ///< motion: DriveOptions::lattice_states
  double sweep_tolerance = DriveOptions().sweep_tolerance;  ///< DriveOptions::sweep_tolerance
  double clearance_weight = -1.0;  ///< motion: cost weight of low clearance; < 0: the goal's
};

/// A loaded goal with everything needed to search it.
struct Session
{
  GoalSpec goal;
  std::unique_ptr<AssemblyModel> model;
  std::unique_ptr<AssemblyGraph> graph;
  std::unique_ptr<GeometricProxyCost> proxy;
  std::unique_ptr<MotionEdgeEvaluator> motion;
  std::unique_ptr<MotionBoundCost> motion_bound;
  SearchOptions options;

  /// The evaluator the search uses (motion, or the proxy with --cost proxy).
  EdgeCostModel& costs() { return motion ? static_cast<EdgeCostModel&>(*motion) : *proxy; }
  /// The optimistic model for lazy and base searches (nullptr when costs() is the proxy).
  EdgeCostModel* optimistic() { return motion_bound.get(); }
};

/// Parses one of the shared flags at argv[i] (advancing i past its value). Returns 1 when it was
/// one, 0 when it is not a shared flag, -1 with `error` set when its value is bad.
int parseSessionFlag(int argc, char** argv, int& i, SessionFlags& flags, std::string& error);

/// Help text of the shared flags.
extern const char* SESSION_FLAGS_HELP;

/// Loads a goal file. On failure prints every error to stderr, prints the JSON line when
/// `json`, and returns false (the caller exits with EXIT_INVALID).
bool openSession(const std::string& goal_path, const SessionFlags& flags, bool json,
                 Session& session);

}  // namespace cli
}  // namespace asm_planner
