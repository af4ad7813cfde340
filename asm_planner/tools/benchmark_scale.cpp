// rosrun asm_planner benchmark_scale [--sizes 2,4,6,10] [--weight W] [--cost proxy|motion]
//                                    [--carry-height M] [--threads N]
//                                    [--time-limit S] [--seed N]
// Plans `lattice N N` goals (weighted A*, the proxy evaluator by default) and prints, per size:
// components, plan time, edges evaluated, peak memory, plan cost, the proven lower bound and
// their ratio; then a repair and a re-plan of the plan's middle step with their times. Every
// size runs in a child process, so the peak memory (max RSS) is that size's own. Not a test.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "asm_planner/lattice.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/recovery.h"
#include "asm_planner/search.h"

using namespace asm_planner;

namespace
{
struct Row
{
  int ok = 0;
  int components = 0;
  double seconds = 0.0;
  long long evaluated = 0;
  double cost = 0.0;
  double bound = 0.0;
  double repair_s = -1.0;
  double replan_s = -1.0;
  char status[32] = {0};
};

double since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Row run(int size, double weight, const std::string& cost_name, double time_limit, unsigned seed,
        double carry_height, int threads)
{
  Row row;
  LatticeOptions lo;
  lo.width = lo.height = size;
  lo.carry_height = carry_height;
  GoalSpec goal;
  if (!makeLatticeGoal(lo, goal).ok())
  {
    std::snprintf(row.status, sizeof row.status, "BAD_LATTICE");
    return row;
  }
  goal.planner.seed = seed;
  AssemblyModel model(goal);
  AssemblyGraph graph(model);
  GeometricProxyCost proxy(model);
  std::unique_ptr<MotionEdgeEvaluator> motion;
  std::unique_ptr<MotionBoundCost> bound;
  if (cost_name == "motion")
  {
    motion = std::make_unique<MotionEdgeEvaluator>(model);
    bound = std::make_unique<MotionBoundCost>(*motion);
  }
  EdgeCostModel& costs = motion ? static_cast<EdgeCostModel&>(*motion) : proxy;
  SearchOptions o;
  o.weight = weight;
  o.time_limit = time_limit;
  o.seed = seed;
  o.threads = threads;
  AssemblyPlanner planner(graph, costs, bound.get());
  planner.setup(o);
  const PlanResult r = planner.solve();
  row.components = model.size();
  row.seconds = r.stats.seconds;
  row.evaluated = static_cast<long long>(r.stats.edges_evaluated);
  std::snprintf(row.status, sizeof row.status, "%s", statusName(r.outcome.code));
  if (!r.outcome.ok())
    return row;
  if (!validatePlan(graph, r.plan).ok())
  {
    std::snprintf(row.status, sizeof row.status, "INVALID_PLAN");
    return row;
  }
  row.ok = 1;
  row.cost = r.plan.cost;
  row.bound = r.stats.cost_bound;

  // Recovery at the middle step: a repair after a blocked install drive, and a re-plan from the
  // state before it with that edge impassable.
  RecoveryPlanner recovery(graph, costs, bound.get(), o);
  const int k = static_cast<int>(r.plan.steps.size()) / 2;
  const PlanStep& step = r.plan.steps[k];
  FailureReport failure;
  failure.step = k;
  failure.subtask = "InstallComponent";
  failure.behaviour = "Goto";
  failure.failure = "BLOCKED";
  auto t0 = std::chrono::steady_clock::now();
  recovery.repair(r.plan, failure);
  row.repair_s = since(t0);
  ReplanRequest request;
  request.installed = step.source;
  request.has_robot_pose = true;
  request.robot_pose = step.robot_from;
  request.impassable.push_back(ImpassableEdge{step.source, step.component, step.approach});
  t0 = std::chrono::steady_clock::now();
  const ReplanResult replanned = recovery.replan(request);
  row.replan_s = replanned.outcome.ok() ? since(t0) : -since(t0);
  return row;
}

std::vector<int> parseSizes(const std::string& text)
{
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1 || v > 64)
      return {};
    out.push_back(static_cast<int>(v));
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  std::vector<int> sizes{2, 4, 6, 10};
  double weight = 1.5;
  double time_limit = 300.0;
  std::string cost = "proxy";
  unsigned seed = 0;
  double carry_height = 0.0;
  int threads = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--sizes" && has)
      sizes = parseSizes(argv[++i]);
    else if (a == "--weight" && has)
      weight = std::atof(argv[++i]);
    else if (a == "--time-limit" && has)
      time_limit = std::atof(argv[++i]);
    else if (a == "--cost" && has)
      cost = argv[++i];
    else if (a == "--seed" && has)
      seed = static_cast<unsigned>(std::atol(argv[++i]));
    else if (a == "--carry-height" && has)
      carry_height = std::atof(argv[++i]);
    else if (a == "--threads" && has)
      threads = std::atoi(argv[++i]);
    else
    {
      std::fprintf(stderr,
                   "usage: benchmark_scale [--sizes 2,4,6,10] [--weight W] [--cost proxy|motion] "
                   "[--time-limit S] [--seed N] [--carry-height M] [--threads N]\n(unknown or "
                   "incomplete argument '%s')\n",
                   a.c_str());
      return 2;
    }
  }
  if (sizes.empty() || !(weight >= 1.0 && weight <= MAX_WEIGHT) || !(time_limit > 0.0) ||
      (cost != "proxy" && cost != "motion") || !(carry_height >= 0.0 && carry_height <= 1.5) ||
      threads < 1 || threads > 64)
  {
    std::fprintf(
        stderr,
        "benchmark_scale: --sizes takes N,N,... (1..64), --weight 1..100, "
        "--time-limit > 0, --cost proxy or motion, --carry-height 0..1.5, --threads 1..64\n");
    return 2;
  }
  std::printf(
      "lattice planning, weighted A* (weight %g), %s costs, carry height %g m, %d thread(s), "
      "extended graph; one child process per size\n",
      weight, cost.c_str(), carry_height, threads);
  std::printf("%-6s %6s %9s %10s %9s %11s %11s %7s %9s %9s  %s\n", "size", "comps", "plan_s",
              "evaluated", "peak_MB", "cost", "bound", "ratio", "repair_s", "replan_s", "status");
  int failures = 0;
  for (int size : sizes)
  {
    int fd[2];
    if (pipe(fd) != 0)
      return 1;
    const pid_t pid = fork();
    if (pid == 0)
    {
      close(fd[0]);
      const Row row = run(size, weight, cost, time_limit, seed, carry_height, threads);
      const ssize_t written = write(fd[1], &row, sizeof row);
      _exit(written == static_cast<ssize_t>(sizeof row) ? 0 : 1);
    }
    close(fd[1]);
    Row row;
    const bool got = read(fd[0], &row, sizeof row) == static_cast<ssize_t>(sizeof row);
    close(fd[0]);
    int wstatus = 0;
    struct rusage usage;
    wait4(pid, &wstatus, 0, &usage);
    if (!got)
      std::snprintf(row.status, sizeof row.status, "CRASHED");
    failures += row.ok ? 0 : 1;
    std::printf("%-6s %6d %9.3f %10lld %9.1f %11.1f %11.1f %7.3f %9.3f %9.3f  %s\n",
                (std::to_string(size) + "x" + std::to_string(size)).c_str(), row.components,
                row.seconds, row.evaluated, usage.ru_maxrss / 1024.0, row.cost, row.bound,
                row.bound > 0 ? row.cost / row.bound : 0.0, row.repair_s, row.replan_s, row.status);
    std::fflush(stdout);
  }
  std::printf(
      "(ratio: cost / proven lower bound; repair / re-plan at the middle step, a "
      "negative time: no plan)\n");
  return failures == 0 ? 0 : 1;
}
