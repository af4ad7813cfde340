// rosrun asm_planner repair GOAL.yaml PLAN.yaml --step K [--obstacle "x y sx sy"] [--robot "x y
// yaw"]
//          [--subtask S] [--behaviour B] [--progress P] [--carrying] [--structure-offset "dx dy"]
//          [--json] [--out FILE]
// rosrun asm_planner replan GOAL.yaml PLAN.yaml --step K [--carrying] [--braced]
//          [--installed ID,ID,...] [--robot "x y yaw"] [--obstacle "x y sx sy"]
//          [--structure-offset "dx dy"] [--allow-failed] [--setup-only] [--json] [--out FILE]
// One source for both tools: ASM_RECOVERY_TOOL is "repair" or "replan".
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "asm_planner/file_io.h"
#include "asm_planner/recovery.h"
#include "asm_planner/svg.h"
#include "cli_common.h"
#include "cli_session.h"

using namespace asm_planner;

namespace
{
const bool REPAIR = std::string(ASM_RECOVERY_TOOL) == "repair";

/// "ReturnComponent n2_1 along (x, y, yaw) (x, y, yaw) ...".
std::string setupText(const SetupTask& t)
{
  std::ostringstream s;
  s << t.type << " " << t.component_id;
  if (!t.path.empty())
    s << " along";
  for (const Pose2D& p : t.path)
    s << " (" << p.x << ", " << p.y << ", " << p.yaw << ")";
  return s.str();
}

std::string usage()
{
  std::string u =
      REPAIR
          ? "usage: repair GOAL.yaml PLAN.yaml --step K [options]\n"
            "  Finds another parameterisation of step K (1-based) of PLAN.yaml: another\n"
            "  approach pose or path with the same end state, or NO_REPAIR.\n"
          : "usage: replan GOAL.yaml PLAN.yaml --step K [options]\n"
            "  Plans from the state before step K (1-based) to the goal with step K's edge\n"
            "  impassable, prefixed by the setup tasks that return the robots to a clean state.\n";
  u += "  --obstacle \"x y sx sy [yaw]\"  an obstacle observed at (x, y), sx x sy, rotated by yaw\n"
       "                         (default 0; repeatable)\n"
       "  --robot \"x y yaw\"      where the robot stopped (default: where the step started;\n"
       "                         with --carrying, the middle of the step's carrying drive)\n"
       "  --carrying             the robot holds the step's component\n"
       "  --structure-offset \"dx dy\"  where the structure stands: moved by (dx, dy) from the\n"
       "                         goal's placement by the last RepositionStructure (default 0 0);\n"
       "                         the drives from where the robot stands are planned round it\n";
  if (REPAIR)
    u += "  --subtask S            RetrieveComponent, BraceStructure, RepositionStructure or\n"
         "                         InstallComponent (default RetrieveComponent, or "
         "InstallComponent\n"
         "                         with --carrying)\n"
         "  --behaviour B          Goto, Align, Manipulate, Brace or Reposition (default Goto)\n"
         "  --progress P           fraction of the sub-task done, 0..1 (default 0)\n";
  else
    u += "  --braced               the crane braces the structure (the step's brace)\n"
         "  --installed ID,ID,...  the structure as it stands (default: the state before step K;\n"
         "                         step K's component, not installed, is the impassable edge's)\n"
         "  --allow-failed         step K's edge is not marked impassable: the executive's second\n"
         "                         try when every other way on is INFEASIBLE\n"
         "  --setup-only           only the setup tasks to a safe state, no search (as the\n"
         "                         executive asks once no re-plan is left)\n"

         "  --lattice-fallback N   motion, without --lattice: a re-plan that finds no plan\n"
         "                         tries again with the skid-steer lattice on, at most N states\n"
         "                         past observed obstacles only (as planner_node's\n"
         "                         ~replan_lattice_states; default 0: off)\n"
         "  --lattice-anywhere     with --lattice-fallback: when that finds no plan either, a\n"
         "                         third try with the lattice anywhere, every drive keeping\n"
         "                         the margin (none tight against the structure; as\n"
         "                         planner_node's ~replan_lattice_anywhere)\n"
         "  --no-dead-ends         the search keeps the states in which a missing component's\n"
         "                         every approach was found impassable for good (as\n"
         "                         planner_node's ~replan_dead_ends false)\n"
         "  --lattice-evaluations N  with --lattice-fallback: each lattice try's evaluation\n"
         "                         budget (as ~replan_lattice_max_evaluations; default 0: the\n"
         "                         --max-evaluations)\n";
  u += "  --json                 end stdout with one JSON line\n"
       "  --out FILE             write the repaired / re-planned plan as YAML\n";
  u += cli::SESSION_FLAGS_HELP;
  u += "exit status: 0 success, 1 NO_REPAIR / INFEASIBLE / TIMEOUT, 2 invalid input\n";
  return u;
}

bool parseNumbers(const std::string& text, std::size_t count, std::vector<double>& out)
{
  return cli::parseNumbers(text, out) && out.size() == count;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string goal_path, plan_path, out_path;
  bool json = false, carrying = false, braced = false, have_robot = false;
  StructureOffset structure_offset;
  bool setup_only = false;
  bool allow_failed = false;
  std::vector<SetupTask> safe_setup;
  long step = 0;
  double progress = 0.0;
  std::string subtask, behaviour = "Goto";
  Pose2D robot;
  std::vector<ObstacleSpec> obstacles;
  std::string installed_ids;
  bool have_installed = false;
  uint64_t lattice_fallback = 0;
  bool lattice_anywhere = false;
  bool dead_ends = true;
  uint64_t lattice_evaluations = 0;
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
    auto value = [&](std::string& v) { return cli::takeValue(argc, argv, i, v); };
    std::string v;
    std::vector<double> nums;
    if (arg == "--help" || arg == "-h")
    {
      std::cout << usage();
      return cli::EXIT_OK;
    }
    if (arg == "--json")
      json = true;
    else if (arg == "--carrying")
      carrying = true;
    else if (arg == "--braced" && !REPAIR)
      braced = true;
    else if (arg == "--installed" && !REPAIR)
    {
      if (!value(installed_ids))
        return cli::invalidRequest(json, "--installed takes a comma-separated list of ids");
      have_installed = true;
    }
    else if (arg == "--allow-failed" && !REPAIR)
      allow_failed = true;
    else if (arg == "--setup-only" && !REPAIR)
      setup_only = true;
    else if (arg == "--structure-offset")
    {
      if (!value(v) || !parseNumbers(v, 2, nums))
        return cli::invalidRequest(json, "--structure-offset takes \"dx dy\" (m)");
      structure_offset = StructureOffset{nums[0], nums[1]};
    }
    else if (arg == "--lattice-anywhere" && !REPAIR)
      lattice_anywhere = true;
    else if (arg == "--no-dead-ends" && !REPAIR)
      dead_ends = false;
    else if (arg == "--lattice-evaluations" && !REPAIR)
    {
      long n = 0;
      if (!value(v) || !cli::parseInt(v, n) || n < 0)
        return cli::invalidRequest(
            json,
            "--lattice-evaluations takes a whole number of edge evaluations (0: those of "
            "--max-evaluations)");
      lattice_evaluations = static_cast<uint64_t>(n);
    }
    else if (arg == "--lattice-fallback" && !REPAIR)
    {
      if (!value(v) || !cli::parseLatticeStates(v, lattice_fallback))
        return cli::invalidRequest(json,
                                   "--lattice-fallback takes a number of lattice states between "
                                   "0 and " +
                                       std::to_string(MAX_LATTICE_STATES));
    }
    else if (arg == "--step")
    {
      if (!value(v) || !cli::parseInt(v, step) || step < 1)
        return cli::invalidRequest(json, "--step takes a step number (1, 2, ...)");
    }
    else if (arg == "--obstacle")
    {
      ObstacleSpec o;
      if (!value(v) || !cli::parseObstacle(v, obstacles.size(), o))
        return cli::invalidRequest(json, cli::OBSTACLE_FLAG_ERROR);
      obstacles.push_back(o);
    }
    else if (arg == "--robot")
    {
      if (!value(v) || !parseNumbers(v, 3, nums))
        return cli::invalidRequest(json, "--robot takes \"x y yaw\"");
      robot = Pose2D{nums[0], nums[1], nums[2]};
      have_robot = true;
    }
    else if (REPAIR && arg == "--subtask")
    {
      if (!value(subtask))
        return cli::invalidRequest(json, "--subtask needs a value");
    }
    else if (REPAIR && arg == "--behaviour")
    {
      if (!value(behaviour) ||
          (behaviour != "Goto" && behaviour != "Align" && behaviour != "Manipulate" &&
           behaviour != "Brace" && behaviour != "Reposition"))
        return cli::invalidRequest(
            json, "--behaviour takes Goto, Align, Manipulate, Brace or Reposition");
    }
    else if (REPAIR && arg == "--progress")
    {
      if (!value(v) || !cli::parseDouble(v, progress) || progress < 0 || progress > 1)
        return cli::invalidRequest(json, "--progress takes a number in [0, 1]");
    }
    else if (arg == "--out")
    {
      if (!value(out_path) || out_path.empty())
        return cli::invalidRequest(json, "--out takes a file name");
    }
    else if (!arg.empty() && arg[0] == '-')
      return cli::invalidRequest(json, "unknown option " + arg + "\n" + usage());
    else if (goal_path.empty())
      goal_path = arg;
    else if (plan_path.empty())
      plan_path = arg;
    else
      return cli::invalidRequest(json, "too many arguments\n" + usage());
  }
  if (goal_path.empty() || plan_path.empty() || step < 1)
    return cli::invalidRequest(json,
                               "a goal file, a plan file and --step K are required\n" + usage());

  if (lattice_fallback > 0 && (flags.cost != "motion" || flags.lattice_states > 0))
    return cli::invalidRequest(json, "--lattice-fallback needs --cost motion and no --lattice");
  if ((lattice_anywhere || lattice_evaluations > 0) && lattice_fallback == 0)
    return cli::invalidRequest(
        json, "--lattice-anywhere and --lattice-evaluations need --lattice-fallback N");
  cli::Session session;
  if (!cli::openSession(goal_path, flags, json, session))
    return cli::EXIT_INVALID;
  const AssemblyModel& model = *session.model;
  Plan plan;
  const Outcome read = readPlanYaml(plan_path, model, plan);
  if (!read.ok())
    return cli::invalidRequest(json, read.message);
  // A plan that brings its search's evaluations: the repair / re-plan knows what planner_node
  // would know after that search.
  const Outcome evaluations = loadPlanEvaluations(plan, plan_path, session.motion.get());
  if (!evaluations.ok())
    return cli::invalidRequest(json, evaluations.message);
  if (step > static_cast<long>(plan.steps.size()))
    return cli::invalidRequest(json, "--step " + std::to_string(step) + ": the plan has " +
                                         std::to_string(plan.steps.size()) + " steps");
  const PlanStep& failed = plan.steps[step - 1];
  std::vector<int> installed = failed.source;
  if (have_installed)
  {
    installed.clear();
    std::string error;
    if (!cli::parseComponentIds(model, "--installed", installed_ids, installed, error))
      return cli::invalidRequest(json, error);
    if (std::find(installed.begin(), installed.end(), failed.component) != installed.end())
      return cli::invalidRequest(json, "--installed: step " + std::to_string(step) +
                                           "'s component " + model.component(failed.component).id +
                                           " cannot be installed");
    std::sort(installed.begin(), installed.end());
  }
  if (!have_robot)
  {
    robot = failed.robot_from;
    if (carrying && !failed.install_path.empty())
      robot = failed.install_path[failed.install_path.size() / 2];
    else if (carrying)
      robot = model.component(failed.component).pick;
  }

  // The planner node keeps its evaluations across calls; this one-shot tool rebuilds them by
  // planning the goal again first, so that the figures below show what a repair reuses (cache
  // hits only when the plan file brought its search's evaluations).
  EdgeCostModel& costs = session.costs();
  {
    AssemblyPlanner warm(*session.graph, costs, session.optimistic());
    warm.setup(session.options);
    warm.solve();
  }
  const uint64_t warm_edges = costs.computedEvaluations();

  // Re-plans drop dead ends, as planner_node's (~replan_dead_ends); the warm plan above is the
  // plan's search, as the session's flags say.
  SearchOptions recovery_options = session.options;
  recovery_options.dead_ends = !REPAIR && dead_ends;
  RecoveryPlanner recovery(*session.graph, costs, session.optimistic(), recovery_options);
  // As planner_node's fallbacks: the lattice past observed obstacles, then (if asked) anywhere.
  std::vector<std::unique_ptr<LatticeFallback>> fallbacks;
  for (const bool anywhere : {false, true})
  {
    if (lattice_fallback == 0 || (anywhere && !lattice_anywhere))
      continue;
    fallbacks.push_back(std::make_unique<LatticeFallback>(model, session.motion->options(),
                                                          lattice_fallback, anywhere));
    recovery.addReplanFallback(ReplanFallback{fallbacks.back()->costs.get(),
                                              fallbacks.back()->bound.get(), 0.0,
                                              lattice_evaluations, fallbacks.back()->name});
  }
  Outcome outcome;
  Plan result_plan;
  RecoveryStats stats;
  uint64_t expansions = 0;
  if (REPAIR)
  {
    FailureReport f;
    f.step = static_cast<int>(step - 1);
    f.subtask = subtask.empty() ? (carrying ? "InstallComponent" : "RetrieveComponent") : subtask;
    f.behaviour = behaviour;
    f.failure = obstacles.empty() ? "" : "BLOCKED";
    f.has_robot_pose = true;
    f.robot_pose = robot;
    f.carrying = carrying;
    f.progress = progress;
    f.obstacles = obstacles;
    f.structure_offset = structure_offset;
    const RepairResult r = recovery.repair(plan, f);
    outcome = r.outcome;
    result_plan = r.plan;
    stats = r.stats;
  }
  else
  {
    ReplanRequest req;
    req.installed = installed;
    req.has_robot_pose = true;
    req.robot_pose = robot;
    req.carried = carrying ? failed.component : -1;
    if (carrying)
    {
      req.retrace = failed.install_path;  // as the executive sends it
      req.retrace_approach = failed.approach;
    }
    req.braced = braced && failed.brace.needed ? failed.brace.component : -1;
    if (!allow_failed)
      req.impassable.push_back(ImpassableEdge{installed, failed.component, -1});
    req.obstacles = obstacles;
    req.structure_offset = structure_offset;
    req.setup_only = setup_only;
    const ReplanResult r = recovery.replan(req);
    safe_setup = r.safe_setup;
    outcome = r.outcome;
    result_plan = r.plan;
    stats = r.stats;
    expansions = r.search.expansions;
  }

  int exit_code = cli::EXIT_OK;
  if (outcome.ok())
  {
    std::cout << outcome.message << "\n";
    for (const SetupTask& t : result_plan.setup)
      std::cout << "  setup: " << setupText(t) << "\n";
    std::cout << planToText(result_plan, model);
    std::string error;
    if (!out_path.empty() && !writeFileWhole(out_path, planToYaml(result_plan, model), error))
      return cli::invalidRequest(json, error);
  }
  else
  {
    std::cerr << statusName(outcome.code) << ": " << outcome.message << "\n";
    for (const SetupTask& t : safe_setup)
      std::cout << "  safe setup: " << setupText(t) << "\n";
    exit_code = outcome.code == StatusCode::INVALID_REQUEST ? cli::EXIT_INVALID : cli::EXIT_NO_PLAN;
  }
  if (json)
  {
    cli::JsonLine line;
    line.add("status", statusName(outcome.code))
        .add("message", outcome.message)
        .add("step", static_cast<int64_t>(step))
        .add("component", failed.component_id)
        .add("plan_steps", result_plan.steps.size())
        .add("setup_tasks", result_plan.setup.size())
        .add("plan_cost", outcome.ok() ? result_plan.cost : 0.0)
        .add("edges_evaluated", static_cast<int64_t>(stats.edges_evaluated))
        .add("edges_reused", static_cast<int64_t>(stats.edges_reused))
        .add("warmup_edges_evaluated", static_cast<int64_t>(warm_edges))
        .add("planning_time_s", stats.seconds);
    if (!REPAIR)
      line.add("expansions", static_cast<int64_t>(expansions));
    if (REPAIR && outcome.ok())
      line.add("approach", result_plan.steps[step - 1].approach);
    std::cout << line.str() << std::endl;
  }
  return exit_code;
}
