// rosrun asm_planner plan GOAL.yaml [--graph base|extended] [--search lazy|eager] [--count]
//                                   [--json] [--out plan.yaml] [--svg plan.svg] [--seed N] ...
#include <filesystem>
#include <iostream>
#include <string>

#include "asm_planner/file_io.h"
#include "asm_planner/graph_counter.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/svg.h"
#include "cli_common.h"
#include "cli_session.h"

using namespace asm_planner;

namespace
{
const std::string USAGE =
    std::string(
        "usage: plan GOAL.yaml [options]\n"
        "  Plans the assembly of GOAL.yaml and prints the plan; every edge the plan uses\n"
        "  was evaluated by the motion planner before the plan is printed.\n"
        "  --count      also walk the whole graph: vertices, edges, traces (up to 5,000,000\n"
        "               states; larger graphs are reported as not counted)\n"
        "  --json       end stdout with one JSON line of the results\n"
        "  --out FILE   write the plan as YAML (whole or not at all)\n"
        "  --svg FILE   write a top view of the plan as SVG\n"
        "  --evaluations-out FILE  with --out and --cost motion: also write the search's edge\n"
        "               and drive evaluations, named in the plan file; planner_node then starts\n"
        "               from the plan file knowing them, as if it had searched itself\n") +
    cli::SESSION_FLAGS_HELP +
    "exit status: 0 plan found, 1 no plan (INFEASIBLE, TIMEOUT), 2 invalid input\n";

/// Extended-graph edges for edges_total: counted when the graph has at most this many states.
constexpr uint64_t EDGES_TOTAL_STATE_LIMIT = 300000;
/// --count walks at most this many states (the four squares have 65,566 extended vertices; a
/// 6 x 6 lattice has more than memory holds): past it the figures are reported as not counted.
constexpr uint64_t COUNT_STATE_LIMIT = 5000000;
}  // namespace

int main(int argc, char** argv)
{
  std::string goal_path, out_path, svg_path, evaluations_path;
  bool json = false, count = false;
  cli::SessionFlags flags;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    std::string error;
    const int shared = cli::parseSessionFlag(argc, argv, i, flags, error);
    if (shared < 0)
      return cli::invalidRequest(json, error);
    if (shared > 0)
      continue;
    if (arg == "--help" || arg == "-h")
    {
      std::cout << USAGE;
      return cli::EXIT_OK;
    }
    if (arg == "--json")
      json = true;
    else if (arg == "--count")
      count = true;
    else if (arg == "--out" || arg == "--svg" || arg == "--evaluations-out")
    {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty())
        return cli::invalidRequest(json, arg + " takes a file name");
      (arg == "--out" ? out_path : arg == "--svg" ? svg_path : evaluations_path) = argv[++i];
    }
    else if (!arg.empty() && arg[0] == '-')
      return cli::invalidRequest(json, "unknown option " + arg + "\n" + USAGE);
    else if (goal_path.empty())
      goal_path = arg;
    else
      return cli::invalidRequest(json, "more than one goal file given\n" + USAGE);
  }
  if (goal_path.empty())
    return cli::invalidRequest(json, "no goal file given\n" + USAGE);

  if (!evaluations_path.empty() && out_path.empty())
    return cli::invalidRequest(json, "--evaluations-out needs --out (the plan file names it)");
  cli::Session session;
  if (!cli::openSession(goal_path, flags, json, session))
    return cli::EXIT_INVALID;
  if (!evaluations_path.empty() && !session.motion)
    return cli::invalidRequest(json, "--evaluations-out needs --cost motion");
  const AssemblyModel& model = *session.model;
  const AssemblyGraph& graph = *session.graph;

  // Always counted (for edges_total), within a state limit unless --count asks for all of it.
  GraphCounts counts;
  bool counted = false;
  {
    const Outcome co =
        countGraph(graph, counts, count ? COUNT_STATE_LIMIT : EDGES_TOTAL_STATE_LIMIT);
    counted = co.ok();
    if (count && !co.ok() && co.code != StatusCode::TIMEOUT)
      return cli::invalidRequest(json, "counting failed: " + co.message);
  }
  if (count && !counted)
    std::printf("graph figures for '%s': not counted (more than %llu states)\n",
                session.goal.name.c_str(), static_cast<unsigned long long>(COUNT_STATE_LIMIT));
  if (count && counted)
  {
    std::printf("graph figures for '%s' (%d components, %d approach positions each, %s rule):\n",
                session.goal.name.c_str(), counts.components, counts.approach_positions,
                session.goal.planner.internal_rule.c_str());
    std::printf("  base:     %llu vertices, %llu edges, %s traces\n",
                static_cast<unsigned long long>(counts.vertices),
                static_cast<unsigned long long>(counts.edges), formatCount(counts.traces).c_str());
    std::printf("  extended: %llu vertices, %llu edges, %s traces\n",
                static_cast<unsigned long long>(counts.ext_vertices),
                static_cast<unsigned long long>(counts.ext_edges),
                formatCount(counts.ext_traces).c_str());
    std::printf("  counted in %.3f s\n", counts.seconds);
  }

  AssemblyPlanner planner(graph, session.costs(), session.optimistic());
  planner.setup(session.options);
  PlanResult result = planner.solve();
  if (result.outcome.ok())
  {
    Outcome valid = validatePlan(graph, result.plan);
    bool samples_alone = false;  // a path check failing after --sweep-tolerance 0
    if (valid.ok())
    {
      // The path check allows the overlap the drive planner's sweep check allowed.
      valid = validatePlanPaths(model, result.plan, 0.05, true, 1.5, flags.sweep_tolerance);
      samples_alone = !valid.ok() && flags.sweep_tolerance == 0.0;
    }
    if (samples_alone)  // the drives were not proven free between their samples
      result.outcome = Outcome::failure(
          StatusCode::INFEASIBLE,
          "--sweep-tolerance 0 checked the drives at their samples alone, and the path check "
          "(at its own samples) refuses the plan: " +
              valid.message);
    else if (!valid.ok())  // a planner bug, never a user error: refuse to print a bad plan
      result.outcome = Outcome::failure(
          StatusCode::INFEASIBLE, "internal error: the plan failed validation: " + valid.message);
  }
  int exit_code = cli::EXIT_OK;
  if (result.outcome.ok())
  {
    std::cout << planToText(result.plan, model);
    std::string error;
    if (!evaluations_path.empty())
    {
      // Written before the plan file, which names it (relative to its folder when beside it).
      const Outcome saved = session.motion->saveEvaluations(evaluations_path);
      if (!saved.ok())
        return cli::invalidRequest(json, saved.message);
      std::cout << saved.message << "\n";
      namespace fs = std::filesystem;
      const fs::path e = fs::absolute(evaluations_path), o = fs::absolute(out_path);
      result.plan.evaluations =
          e.parent_path() == o.parent_path() ? e.filename().string() : e.string();
    }
    if (!out_path.empty() && !writeFileWhole(out_path, planToYaml(result.plan, model), error))
      return cli::invalidRequest(json, error);
    if (!svg_path.empty() && !writeFileWhole(svg_path, planToSvg(result.plan, model), error))
      return cli::invalidRequest(json, error);
    if (!out_path.empty())
      std::cout << "plan written to " << out_path << "\n";
    if (!svg_path.empty())
      std::cout << "top view written to " << svg_path << "\n";
  }
  else
  {
    std::cerr << statusName(result.outcome.code) << ": " << result.outcome.message << "\n";
    exit_code = cli::EXIT_NO_PLAN;
  }
  const SearchStats& st = result.stats;
  // Without an optimistic model (proxy costs) every edge is evaluated when generated: eager.
  const char* search_name = session.options.graph == GraphKind::BASE ? "iterative"
                            : session.optimistic() ? modeName(session.options.mode)
                                                   : "eager";
  std::printf("search: %s graph, %s, %s costs: %llu expansions, %llu edges evaluated, %.3f s\n",
              graphName(session.options.graph), search_name, session.costs().name().c_str(),
              static_cast<unsigned long long>(st.expansions),
              static_cast<unsigned long long>(st.edges_evaluated), st.seconds);

  if (json)
  {
    cli::JsonLine line;
    line.add("status", statusName(result.outcome.code))
        .add("message", result.outcome.message)
        .add("goal", session.goal.name)
        .add("graph", graphName(session.options.graph))
        .add("search", search_name)
        .add("cost_model", session.costs().name())
        .add("internal_rule", session.goal.planner.internal_rule)
        .add("seed", static_cast<int64_t>(session.options.seed))
        .add("components", model.size())
        .add("plan_steps", result.plan.steps.size())
        .add("plan_cost", result.outcome.ok() ? result.plan.cost : 0.0)
        .add("expansions", static_cast<int64_t>(st.expansions))
        .add("edges_evaluated", static_cast<int64_t>(st.edges_evaluated))
        .add("edges_impassable", static_cast<int64_t>(st.edges_impassable))
        .add("dead_ends", static_cast<int64_t>(st.dead_ends))
        .add("iterations", st.iterations)
        .add("weight", st.weight)
        .add("runs", st.runs)
        .add("cost_bound", st.cost_bound)
        .add("planning_time_s", st.seconds);
    if (session.motion)
      line.add("edges_computed", static_cast<int64_t>(session.motion->evaluations()))
          .add("edges_reused", static_cast<int64_t>(session.motion->cacheHits()))
          .add("edge_eval_median_ms", session.motion->medianEvaluationMs());
    if (counted)
      line.add("edges_total",
               static_cast<int64_t>(session.options.graph == GraphKind::BASE ? counts.edges
                                                                             : counts.ext_edges));
    else
      line.addRaw("edges_total", "null");
    if (count && !counted)
      for (const char* k :
           {"vertices", "edges", "traces", "ext_vertices", "ext_edges", "ext_traces"})
        line.addRaw(k, "null");
    if (count && counted)
      line.add("vertices", static_cast<int64_t>(counts.vertices))
          .add("edges", static_cast<int64_t>(counts.edges))
          .addRaw("traces", formatCount(counts.traces))
          .add("ext_vertices", static_cast<int64_t>(counts.ext_vertices))
          .add("ext_edges", static_cast<int64_t>(counts.ext_edges))
          .addRaw("ext_traces", formatCount(counts.ext_traces))
          .add("count_time_s", counts.seconds);
    std::cout << line.str() << std::endl;
  }
  return exit_code;
}
