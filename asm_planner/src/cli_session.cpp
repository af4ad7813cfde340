#include "cli_session.h"

#include <iostream>

#include "cli_common.h"

namespace asm_planner
{
namespace cli
{
const char* SESSION_FLAGS_HELP =
    "  --graph base|extended    graph to search (default: the goal's planner.graph)\n"
    "  --search lazy|eager      extended graph: evaluate edges when the search wants them (lazy)\n"
    "                           or when their source is expanded (eager; default: planner.search)\n"
    "  --cost proxy|motion      edge evaluator: the straight-line proxy (default) or OMPL + FCL\n"
    "                           motion plans (every edge of the plan motion-checked)\n"
    "  --internal-rule unreachable|closed_cell|none  (default: planner.internal_rule)\n"
    "  --seed N                 seed of every random choice (default: planner.seed)\n"
    "  --time-limit S           search time limit in seconds (default: planner.time_limit)\n"
    "  --max-evaluations N      the deterministic limit: at most N edge evaluations (cached\n"
    "                           ones included), then TIMEOUT; the same answer on any machine\n"
    "                           while the time limit is not reached first (default 0: none)\n"
    "  --weight W               weighted A*: a plan at most W times the optimum (default 1:\n"
    "                           optimal); the JSON reports the proven lower bound cost_bound\n"
    "  --anytime                repeat with smaller weights down to 1 while time is left\n"
    "  --dead-ends              extended graph: drop states in which a missing component's\n"
    "                           every approach was found impassable for good (re-plans always\n"
    "                           do; default: off for plans)\n"
    "  --escalate-after F       a weighted run without a plan after this fraction (0-1) of\n"
    "                           the time left restarts with twice the weight (as\n"
    "                           planner_node's re-plans; default 0: off)\n"
    "  --base-fallback-after F  extended graph: no plan after this fraction (0-1) of the time\n"
    "                           limit, the base-graph method gets the rest (a feasible plan,\n"
    "                           unbounded; as planner_node's re-plans in the loop; 0: off)\n"
    "  --threads N              lazy motion search: evaluate N edges at once (default 1)\n"
    "  --drive-margin           motion: drives keep an 8 cm margin away from their ends (as\n"
    "                           planner_node's ~drive_margin in the whole loop)\n"
    "  --fixed-clearance M      motion, with --drive-margin: every pose keeps M metres from\n"
    "                           walls and obstacles, and drives keeping the margin from those\n"
    "                           only keep M from the structure and storage (~fixed_clearance;\n"
    "                           default 0: off)\n"
    "  --clearance-weight W     motion: cost of driving closer than clearance_soft (default:\n"
    "                           the goal's planner.weights.clearance_weight)\n"
    "  --lattice N              motion: a drive RRTConnect does not find is looked for by the\n"
    "                           skid-steer lattice search, at most N states (600000 is about\n"
    "                           0.3 s; DriveOptions::lattice_states; default 0: off)\n"
    "  --sweep-tolerance M      motion: motions are proven free between their samples to\n"
    "                           within M metres (DriveOptions::sweep_tolerance; default 0.001;\n"
    "                           0: the samples alone; planner_node uses the default)\n";

int parseSessionFlag(int argc, char** argv, int& i, SessionFlags& flags, std::string& error)
{
  const std::string arg = argv[i];
  auto value = [&](std::string& v) { return takeValue(argc, argv, i, v); };
  std::string v;
  auto one_of = [&](std::string& out, std::initializer_list<const char*> allowed)
  {
    if (!value(v))
    {
      error = arg + " needs a value";
      return -1;
    }
    for (const char* a : allowed)
      if (v == a)
      {
        out = v;
        return 1;
      }
    error = arg + ": '" + v + "' is not one of";
    for (const char* a : allowed)
      error += std::string(" ") + a;
    return -1;
  };
  if (arg == "--graph")
    return one_of(flags.graph, {"base", "extended"});
  if (arg == "--search")
    return one_of(flags.search, {"lazy", "eager"});
  if (arg == "--cost")
    return one_of(flags.cost, {"motion", "proxy"});
  if (arg == "--internal-rule")
    return one_of(flags.internal_rule, {"unreachable", "closed_cell", "none"});
  if (arg == "--seed")
  {
    if (!value(v) || !parseInt(v, flags.seed) || flags.seed < 0 || flags.seed > 0xffffffffL)
    {
      error = "--seed takes a non-negative integer";
      return -1;
    }
    return 1;
  }
  if (arg == "--dead-ends")
  {
    flags.dead_ends = true;
    return 1;
  }
  if (arg == "--anytime")
  {
    flags.anytime = true;
    return 1;
  }
  if (arg == "--escalate-after")
  {
    if (!value(v) || !parseDouble(v, flags.escalate_after) || !(flags.escalate_after >= 0.0) ||
        !(flags.escalate_after < 1.0))
    {
      error = "--escalate-after takes a number in [0, 1)";
      return -1;
    }
    return 1;
  }
  if (arg == "--base-fallback-after")
  {
    if (!value(v) || !parseDouble(v, flags.base_fallback_after) ||
        !(flags.base_fallback_after >= 0.0) || !(flags.base_fallback_after < 1.0))
    {
      error = "--base-fallback-after takes a number in [0, 1)";
      return -1;
    }
    return 1;
  }
  if (arg == "--weight")
  {
    if (!value(v) || !parseDouble(v, flags.weight) || !(flags.weight >= 1.0) ||
        flags.weight > MAX_WEIGHT)
    {
      error = "--weight takes a number between 1 and 100";
      return -1;
    }
    return 1;
  }
  if (arg == "--threads")
  {
    long n = 0;
    if (!value(v) || !parseInt(v, n) || n < 1 || n > 64)
    {
      error = "--threads takes an integer between 1 and 64";
      return -1;
    }
    flags.threads = static_cast<int>(n);
    return 1;
  }
  if (arg == "--drive-margin")
  {
    flags.drive_margin = true;
    return 1;
  }
  if (arg == "--fixed-clearance")
  {
    if (!value(v) || !parseDouble(v, flags.fixed_clearance) || !(flags.fixed_clearance >= 0) ||
        flags.fixed_clearance > 0.5)
    {
      error = "--fixed-clearance takes a number of metres between 0 and 0.5";
      return -1;
    }
    return 1;
  }
  if (arg == "--sweep-tolerance")
  {
    if (!value(v) || !parseDouble(v, flags.sweep_tolerance) || !(flags.sweep_tolerance >= 0) ||
        flags.sweep_tolerance > 0.01)
    {
      error = "--sweep-tolerance takes a number of metres between 0 and 0.01";
      return -1;
    }
    return 1;
  }
  if (arg == "--lattice")
  {
    if (!value(v) || !parseLatticeStates(v, flags.lattice_states))
    {
      error = "--lattice takes a number of lattice states between 0 and " +
              std::to_string(MAX_LATTICE_STATES);
      return -1;
    }
    return 1;
  }
  if (arg == "--clearance-weight")
  {
    if (!value(v) || !parseDouble(v, flags.clearance_weight) || !(flags.clearance_weight >= 0) ||
        flags.clearance_weight > 1e6)
    {
      error = "--clearance-weight takes a number between 0 and 1e6";
      return -1;
    }
    return 1;
  }
  if (arg == "--max-evaluations")
  {
    long n = 0;
    if (!value(v) || !parseInt(v, n) || n < 0)
    {
      error = "--max-evaluations takes a whole number of edge evaluations (0: none)";
      return -1;
    }
    flags.max_evaluations = static_cast<uint64_t>(n);
    return 1;
  }
  if (arg == "--time-limit")
  {
    if (!value(v) || !parseDouble(v, flags.time_limit) || flags.time_limit <= 0)
    {
      error = "--time-limit takes a positive number of seconds";
      return -1;
    }
    return 1;
  }
  return 0;
}

bool openSession(const std::string& goal_path, const SessionFlags& flags, bool json,
                 Session& session)
{
  GoalParseResult parsed = parseGoalFile(goal_path);
  if (!parsed.outcome.ok())
  {
    for (const GoalError& e : parsed.errors)
      std::cerr << e.str() << "\n";
    const std::string first =
        parsed.errors.empty() ? parsed.outcome.message : parsed.errors[0].str();
    if (parsed.errors.empty())
      std::cerr << first << "\n";
    if (json)
      std::cout << JsonLine()
                       .add("status", statusName(parsed.outcome.code))
                       .add("message", first)
                       .add("errors", parsed.errors.size())
                       .str()
                << std::endl;
    return false;
  }
  session.goal = parsed.goal;
  GoalSpec& goal = session.goal;
  if (flags.seed >= 0)
    goal.planner.seed = static_cast<unsigned>(flags.seed);
  if (flags.time_limit > 0)
    goal.planner.time_limit = flags.time_limit;
  if (!flags.graph.empty())
    goal.planner.graph = flags.graph;
  if (!flags.search.empty())
    goal.planner.search = flags.search;
  if (!flags.internal_rule.empty())
    goal.planner.internal_rule = flags.internal_rule;

  session.model = std::make_unique<AssemblyModel>(goal);
  session.graph = std::make_unique<AssemblyGraph>(*session.model,
                                                  internalRuleFromName(goal.planner.internal_rule));
  session.proxy = std::make_unique<GeometricProxyCost>(*session.model);
  if (flags.cost == "motion")
  {
    MotionCostOptions mo = motionCostOptions(goal);
    mo.drive.drive_margin = flags.drive_margin;
    mo.drive.fixed_clearance = flags.fixed_clearance;
    mo.drive.lattice_states = flags.lattice_states;
    mo.drive.sweep_tolerance = flags.sweep_tolerance;
    if (flags.clearance_weight >= 0)
      mo.clearance_weight = flags.clearance_weight;
    session.motion = std::make_unique<MotionEdgeEvaluator>(*session.model, mo);
    session.motion_bound = std::make_unique<MotionBoundCost>(*session.motion);
  }
  SearchOptions& o = session.options;
  o.graph = goal.planner.graph == "base" ? GraphKind::BASE : GraphKind::EXTENDED;
  o.mode = goal.planner.search == "eager" ? SearchMode::EAGER : SearchMode::LAZY;
  o.seed = goal.planner.seed;
  o.time_limit = goal.planner.time_limit;
  o.max_evaluations = flags.max_evaluations;
  o.weight = flags.weight;
  o.anytime = flags.anytime;
  o.dead_ends = flags.dead_ends;
  o.escalate_after = flags.escalate_after;
  o.base_fallback_after = flags.base_fallback_after;
  o.threads = flags.threads;
  return true;
}

}  // namespace cli
}  // namespace asm_planner
