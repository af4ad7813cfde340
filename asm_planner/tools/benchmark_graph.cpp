// Graph benchmark: for lattices 1x1 .. 3x3 prints graph sizes, counting time and peak memory,
// under the default internal rule and the closed-cell rule. Each lattice runs in a child process
// so that its peak resident memory is its own.
// usage: benchmark_graph [--max-states N] [--rule unreachable|closed_cell|none] [WxH ...]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "asm_planner/graph_counter.h"
#include "asm_planner/lattice.h"
#include "asm_planner/search.h"

using namespace asm_planner;

namespace
{
int runOne(int w, int h, InternalRule rule, unsigned long long max_states, int fd)
{
  LatticeOptions lo;
  lo.width = w;
  lo.height = h;
  GoalSpec goal;
  if (!makeLatticeGoal(lo, goal).ok())
    return 3;
  AssemblyModel model(goal);
  AssemblyGraph graph(model, rule);
  GraphCounts c;
  const Outcome o = countGraph(graph, c, max_states);
  GeometricProxyCost costs(model);
  AssemblyPlanner planner(graph, costs);
  SearchOptions so;
  so.time_limit = 120;
  planner.setup(so);
  const PlanResult plan = planner.solve();
  char buf[512];
  if (o.ok())
    std::snprintf(buf, sizeof(buf), "%dx%d|%d|%llu|%llu|%s|%llu|%llu|%s|%.3f|%.3f|%s", w, h,
                  model.size(), (unsigned long long)c.vertices, (unsigned long long)c.edges,
                  formatCount(c.traces).c_str(), (unsigned long long)c.ext_vertices,
                  (unsigned long long)c.ext_edges, formatCount(c.ext_traces).c_str(), c.seconds,
                  plan.stats.seconds, statusName(plan.outcome.code));
  else
    std::snprintf(buf, sizeof(buf), "%dx%d|%d|>%llu states (not counted)|-|-|-|-|-|-|%.3f|%s", w, h,
                  model.size(), max_states, plan.stats.seconds, statusName(plan.outcome.code));
  const std::string s = buf;
  return write(fd, s.data(), s.size()) == static_cast<ssize_t>(s.size()) ? 0 : 4;
}
}  // namespace

int main(int argc, char** argv)
{
  unsigned long long max_states = 40000000ull;
  std::vector<std::pair<std::string, InternalRule>> rules;
  std::vector<std::pair<int, int>> sizes;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    int w = 0, h = 0;
    if (a == "--max-states" && i + 1 < argc)
      max_states = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--rule" && i + 1 < argc)
    {
      const std::string r = argv[++i];
      if (r != "unreachable" && r != "closed_cell" && r != "none")
      {
        std::fprintf(stderr, "--rule takes unreachable, closed_cell or none\n");
        return 2;
      }
      rules.emplace_back(r, r == "closed_cell" ? InternalRule::SHARED_BEAM_CLOSED_CELL
                            : r == "none"      ? InternalRule::NONE
                                               : InternalRule::UNREACHABLE);
    }
    else if (std::sscanf(a.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0)
      sizes.emplace_back(w, h);
    else
    {
      std::fprintf(stderr,
                   "usage: benchmark_graph [--max-states N] [--rule unreachable|closed_cell|none] "
                   "[WxH ...]\n");
      return 2;
    }
  }
  if (sizes.empty())
    sizes = {{1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 3}};
  if (rules.empty())
    rules = {{"unreachable", InternalRule::UNREACHABLE},
             {"closed_cell", InternalRule::SHARED_BEAM_CLOSED_CELL}};
  std::printf(
      "| rule | lattice | components | base V | base E | base traces | ext V | ext E | ext traces | "
      "count s | A* (proxy) s | A* | peak MB "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (const auto& [rule_name, rule] : rules)
    for (const auto& [w, h] : sizes)
    {
      int fds[2];
      if (pipe(fds) != 0)
        return 1;
      const pid_t pid = fork();
      if (pid == 0)
      {
        close(fds[0]);
        _exit(runOne(w, h, rule, max_states, fds[1]));
      }
      close(fds[1]);
      std::string out;
      char buf[512];
      ssize_t r;
      while ((r = read(fds[0], buf, sizeof(buf))) > 0)
        out.append(buf, static_cast<std::size_t>(r));
      close(fds[0]);
      int status = 0;
      struct rusage ru;
      wait4(pid, &status, 0, &ru);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      {
        std::printf("| %s | %dx%d | failed (status %d) |\n", rule_name.c_str(), w, h, status);
        continue;
      }
      std::string row = "| " + rule_name + " | ";
      for (char ch : out)
        row += ch == '|' ? std::string(" | ") : std::string(1, ch);
      std::printf("%s | %.1f |\n", row.c_str(), ru.ru_maxrss / 1024.0);
      std::fflush(stdout);
    }
  return 0;
}
