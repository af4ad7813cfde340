// Planning benchmark: motion-evaluated search, lazy against eager (the paper's way), side by
// side on the scenarios; evaluations, times, ratios, the share of the graph's edges evaluated and
// the median edge evaluation, the weighted lazy search with its proven bound, and on the four
// squares the whole loop's setting (weight 2, 2 threads, drive margin, clearance weight 5) with
// the skid-steer lattice fallback on where RRTConnect finds nothing (the loop keeps it off).
// usage: benchmark_planning [--time-limit S] [--weight W] [--skip-four]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "asm_planner/goal_parser.h"
#include "asm_planner/graph_counter.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/search.h"

using namespace asm_planner;

namespace
{
struct Run
{
  PlanResult result;
  double median_ms = 0.0;
};

/// The whole loop's planner settings (launch_scripts/assemble.launch, demo.sh), with the
/// skid-steer lattice fallback on (the loop keeps it off: asm_planner/README.md, drive planner
/// step 6).
struct LoopSetting
{
  bool on = false;
  double weight = 2.0;
  int threads = 2;
  double clearance_weight = 5.0;
  uint64_t lattice_states = 600000;
};

Run plan(const GoalSpec& goal, SearchMode mode, GraphKind graph, double time_limit,
         double weight = 1.0, const LoopSetting& loop = LoopSetting())
{
  AssemblyModel model(goal);
  AssemblyGraph g(model);
  MotionCostOptions mo = motionCostOptions(goal);
  if (loop.on)
  {
    mo.drive.drive_margin = true;
    mo.drive.lattice_states = loop.lattice_states;
    mo.clearance_weight = loop.clearance_weight;
  }
  MotionEdgeEvaluator motion(model, mo);
  MotionBoundCost bound(motion);
  AssemblyPlanner planner(g, motion, &bound);
  SearchOptions o;
  o.mode = mode;
  o.graph = graph;
  o.time_limit = time_limit;
  o.weight = weight;
  o.threads = loop.on ? loop.threads : 1;
  planner.setup(o);
  Run r;
  r.result = planner.solve();
  r.median_ms = motion.medianEvaluationMs();
  return r;
}
}  // namespace

int main(int argc, char** argv)
{
  double time_limit = 600.0;
  double weight = 1.5;
  bool four = true;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--time-limit" && i + 1 < argc)
      time_limit = std::atof(argv[++i]);
    else if (a == "--weight" && i + 1 < argc)
      weight = std::atof(argv[++i]);
    else if (a == "--skip-four")
      four = false;
    else
    {
      std::fprintf(stderr,
                   "usage: benchmark_planning [--time-limit S] [--weight W] [--skip-four]\n");
      return 2;
    }
  }
  if (!(weight >= 1.0 && weight <= MAX_WEIGHT) || !(time_limit > 0.0))
  {
    std::fprintf(stderr, "benchmark_planning: --weight takes 1..100, --time-limit > 0\n");
    return 2;
  }
  std::printf(
      "| scenario | search | status | cost | expansions | edges evaluated | of extended edges | "
      "time s | median eval ms | eager/lazy evaluations | eager/lazy time | proven bound |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  struct Case
  {
    const char* name;
    bool eager;
  };
  for (const Case& c : {Case{"single_square", true}, Case{"two_squares", true},
                        Case{"four_square_lattice", false}, Case{"tight_four_square", false}})
  {
    if (!four && !c.eager)
      continue;
    const GoalParseResult parsed =
        parseGoalFile(std::string(ASM_PLANNER_SCENARIOS) + "/" + c.name + ".yaml");
    if (!parsed.outcome.ok())
    {
      std::printf("| %s | cannot read the goal |\n", c.name);
      continue;
    }
    AssemblyModel model(parsed.goal);
    GraphCounts counts;
    countGraph(AssemblyGraph(model), counts);
    const Run lazy = plan(parsed.goal, SearchMode::LAZY, GraphKind::EXTENDED, time_limit);
    auto row = [&](const char* mode, const Run& r, const std::string& ratios)
    {
      const SearchStats& s = r.result.stats;
      std::printf("| %s | %s | %s | %.2f | %llu | %llu | %.2f%% | %.2f | %.3f | %s | %.2f |\n",
                  c.name, mode, statusName(r.result.outcome.code),
                  r.result.outcome.ok() ? r.result.plan.cost : 0.0,
                  static_cast<unsigned long long>(s.expansions),
                  static_cast<unsigned long long>(s.edges_evaluated),
                  100.0 * s.edges_evaluated / static_cast<double>(counts.ext_edges), s.seconds,
                  r.median_ms, ratios.c_str(), s.cost_bound);
      std::fflush(stdout);
    };
    char weighted_name[48];
    std::snprintf(weighted_name, sizeof weighted_name, "lazy, weight %g", weight);
    if (!c.eager)
    {
      row("lazy", lazy, "- | -");
      row(weighted_name,
          plan(parsed.goal, SearchMode::LAZY, GraphKind::EXTENDED, time_limit, weight), "- | -");
      LoopSetting loop;
      loop.on = true;
      row("lazy, weight 2, lattice",
          plan(parsed.goal, SearchMode::LAZY, GraphKind::EXTENDED, time_limit, loop.weight, loop),
          "- | -");
      const Run base = plan(parsed.goal, SearchMode::LAZY, GraphKind::BASE, time_limit);
      row("base (iterations)", base,
          std::to_string(base.result.stats.iterations) + " iterations | -");
      continue;
    }
    const Run eager = plan(parsed.goal, SearchMode::EAGER, GraphKind::EXTENDED, time_limit);
    char ratios[64];
    std::snprintf(ratios, sizeof(ratios), "%.2f | %.2f",
                  eager.result.stats.edges_evaluated /
                      std::max(1.0, double(lazy.result.stats.edges_evaluated)),
                  eager.result.stats.seconds / std::max(1e-9, lazy.result.stats.seconds));
    row("lazy", lazy, ratios);
    row("eager", eager, "1 | 1");
    row(weighted_name, plan(parsed.goal, SearchMode::LAZY, GraphKind::EXTENDED, time_limit, weight),
        "- | -");
  }
  return 0;
}
