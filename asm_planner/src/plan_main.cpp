// rosrun asm_planner plan GOAL.yaml [--graph base|extended] [--count] [--json] [--out plan.yaml]
//                                   [--seed N] [--time-limit S]
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "asm_planner/goal_parser.h"
#include "asm_planner/graph_counter.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/search.h"
#include "cli_common.h"

using namespace asm_planner;

namespace
{
const char* USAGE =
    "usage: plan GOAL.yaml [--graph base|extended] [--count] [--json] [--out PLAN.yaml]\n"
    "            [--seed N] [--time-limit S]\n"
    "  Plans the assembly of GOAL.yaml with A* over the assembly graph and prints the plan.\n"
    "  --graph      base or extended (default: the goal's planner.graph, else extended)\n"
    "  --count      also walk the whole graph and print vertices, edges and traces\n"
    "  --json       end stdout with one JSON line of the results\n"
    "  --out FILE   write the plan as YAML (written whole or not at all)\n"
    "  --seed N     tie-breaking seed (default: planner.seed)\n"
    "  --time-limit S  search time limit in seconds (default: planner.time_limit)\n"
    "exit status: 0 plan found, 1 no plan (INFEASIBLE / TIMEOUT), 2 invalid input\n";

int invalid(bool json, const std::string& status, const std::string& message)
{
  std::cerr << message << "\n";
  if (json)
    std::cout << cli::JsonLine().add("status", status).add("message", message).str() << std::endl;
  return cli::EXIT_INVALID;
}

bool writeWhole(const std::string& path, const std::string& text, std::string& error)
{
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f || !(f << text) || !(f.flush()))
    {
      error = "cannot write " + path + ": " + std::strerror(errno);
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    error = "cannot write " + path + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string goal_path, out_path, graph_flag;
  bool json = false, count = false;
  long seed = -1;
  double time_limit = -1.0;
  bool have_time_limit = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= argc)
        return false;
      v = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h")
    {
      std::cout << USAGE;
      return cli::EXIT_OK;
    }
    else if (arg == "--json")
      json = true;
    else if (arg == "--count")
      count = true;
    else if (arg == "--graph")
    {
      if (!value(graph_flag) || (graph_flag != "base" && graph_flag != "extended"))
        return invalid(json, "INVALID_REQUEST", "--graph takes base or extended\n" + std::string(USAGE));
    }
    else if (arg == "--out")
    {
      if (!value(out_path) || out_path.empty())
        return invalid(json, "INVALID_REQUEST", "--out takes a file name\n" + std::string(USAGE));
    }
    else if (arg == "--seed")
    {
      if (!value(v) || !cli::parseInt(v, seed) || seed < 0 || seed > 0xffffffffL)
        return invalid(json, "INVALID_REQUEST", "--seed takes a non-negative integer");
    }
    else if (arg == "--time-limit")
    {
      if (!value(v) || !cli::parseDouble(v, time_limit) || time_limit <= 0)
        return invalid(json, "INVALID_REQUEST", "--time-limit takes a positive number of seconds");
      have_time_limit = true;
    }
    else if (!arg.empty() && arg[0] == '-')
      return invalid(json, "INVALID_REQUEST", "unknown option " + arg + "\n" + USAGE);
    else if (goal_path.empty())
      goal_path = arg;
    else
      return invalid(json, "INVALID_REQUEST", "more than one goal file given\n" + std::string(USAGE));
  }
  if (goal_path.empty())
    return invalid(json, "INVALID_REQUEST", std::string("no goal file given\n") + USAGE);

  GoalParseResult parsed = parseGoalFile(goal_path);
  if (!parsed.outcome.ok())
  {
    for (const GoalError& e : parsed.errors)
      std::cerr << e.str() << "\n";
    const std::string first = parsed.errors.empty() ? parsed.outcome.message : parsed.errors[0].str();
    if (json)
      std::cout << cli::JsonLine()
                       .add("status", statusName(parsed.outcome.code))
                       .add("message", first)
                       .add("errors", parsed.errors.size())
                       .str()
                << std::endl;
    return cli::EXIT_INVALID;
  }
  const GoalSpec& goal = parsed.goal;
  AssemblyModel model(goal);
  AssemblyGraph graph(model);

  SearchOptions options;
  const std::string graph_name = graph_flag.empty() ? goal.planner.graph : graph_flag;
  options.graph = graph_name == "base" ? GraphKind::BASE : GraphKind::EXTENDED;
  options.seed = seed >= 0 ? static_cast<unsigned>(seed) : goal.planner.seed;
  options.time_limit = have_time_limit ? time_limit : goal.planner.time_limit;

  cli::JsonLine line;
  GraphCounts counts;
  if (count)
  {
    const Outcome co = countGraph(graph, counts);
    if (!co.ok())
      return invalid(json, statusName(co.code), "counting failed: " + co.message);
    std::printf("graph figures for '%s' (%d components, %d approach positions each):\n",
                goal.name.c_str(), counts.components, counts.approach_positions);
    std::printf("  base:     %llu vertices, %llu edges, %s traces\n",
                static_cast<unsigned long long>(counts.vertices),
                static_cast<unsigned long long>(counts.edges), formatCount(counts.traces).c_str());
    std::printf("  extended: %llu vertices, %llu edges, %s traces\n",
                static_cast<unsigned long long>(counts.ext_vertices),
                static_cast<unsigned long long>(counts.ext_edges),
                formatCount(counts.ext_traces).c_str());
    std::printf("  counted in %.3f s\n", counts.seconds);
  }

  GeometricProxyCost costs(model);
  AssemblyPlanner planner(graph, costs);
  planner.setup(options);
  PlanResult result = planner.solve();
  int exit_code = cli::EXIT_OK;
  if (result.outcome.ok())
  {
    const Outcome valid = validatePlan(graph, result.plan);
    if (!valid.ok())
    {
      // A planner bug, never a user error: report it loudly rather than print a bad plan.
      result.outcome = Outcome::failure(StatusCode::INFEASIBLE, "internal error: the plan failed validation: " + valid.message);
    }
  }
  if (result.outcome.ok())
  {
    std::cout << planToText(result.plan, model);
    if (!out_path.empty())
    {
      std::string error;
      if (!writeWhole(out_path, planToYaml(result.plan, model), error))
        return invalid(json, "INVALID_REQUEST", error);
      std::cout << "plan written to " << out_path << "\n";
    }
  }
  else
  {
    std::cerr << statusName(result.outcome.code) << ": " << result.outcome.message << "\n";
    exit_code = cli::EXIT_NO_PLAN;
  }
  std::printf("search: %s graph, %llu expansions, %llu edges evaluated, %.3f s\n",
              graphName(options.graph), static_cast<unsigned long long>(result.stats.expansions),
              static_cast<unsigned long long>(result.stats.edges_evaluated), result.stats.seconds);

  if (json)
  {
    line.add("status", statusName(result.outcome.code))
        .add("message", result.outcome.message)
        .add("goal", goal.name)
        .add("graph", graphName(options.graph))
        .add("seed", static_cast<int64_t>(options.seed))
        .add("components", model.size())
        .add("plan_steps", result.plan.steps.size())
        .add("plan_cost", result.outcome.ok() ? result.plan.cost : 0.0)
        .add("expansions", static_cast<int64_t>(result.stats.expansions))
        .add("edges_evaluated", static_cast<int64_t>(result.stats.edges_evaluated))
        .add("planning_time_s", result.stats.seconds);
    if (count)
    {
      line.add("vertices", static_cast<int64_t>(counts.vertices))
          .add("edges", static_cast<int64_t>(counts.edges))
          .addRaw("traces", formatCount(counts.traces))
          .add("ext_vertices", static_cast<int64_t>(counts.ext_vertices))
          .add("ext_edges", static_cast<int64_t>(counts.ext_edges))
          .addRaw("ext_traces", formatCount(counts.ext_traces))
          .add("count_time_s", counts.seconds);
    }
    std::cout << line.str() << std::endl;
  }
  return exit_code;
}
