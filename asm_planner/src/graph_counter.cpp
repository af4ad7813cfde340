#include "asm_planner/graph_counter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace asm_planner
{
std::string formatCount(long double value)
{
  char buf[64];
  if (value < 1e15L)
    std::snprintf(buf, sizeof(buf), "%.0Lf", value);
  else
    std::snprintf(buf, sizeof(buf), "%.2Le", value);
  std::string s = buf;
  // "1.10e+13" -> "1.1e13"
  const auto e = s.find('e');
  if (e != std::string::npos)
  {
    std::string mant = s.substr(0, e);
    std::string expo = s.substr(e + 1);
    while (mant.size() > 1 && mant.back() == '0')
      mant.pop_back();
    if (mant.back() == '.')
      mant.pop_back();
    if (!expo.empty() && expo[0] == '+')
      expo.erase(0, 1);
    while (expo.size() > 1 && expo[0] == '0')
      expo.erase(0, 1);
    s = mant + "e" + expo;
  }
  return s;
}

Outcome countGraph(const AssemblyGraph& graph, GraphCounts& counts, uint64_t max_states)
{
  const auto t0 = std::chrono::steady_clock::now();
  const int n = graph.components();
  const int words = graph.words();
  const int k = graph.model().approachCount();
  counts = GraphCounts();
  counts.components = n;
  counts.approach_positions = k;

  StateTable table(n);
  std::vector<Word> s(words), t(words);
  graph.goalState(s.data());
  // Levels by size: levels[j] holds the ids of the states with j components.
  std::vector<std::vector<uint32_t>> levels(n + 1);
  levels[n].push_back(table.intern(s.data()));
  std::vector<uint32_t> indeg{0}, outdeg{0};
  std::vector<int> comps;
  for (int size = n; size > 0; --size)
  {
    for (uint32_t id : levels[size])
    {
      std::copy(table.state(id), table.state(id) + words, s.begin());
      graph.removable(s.data(), comps);
      indeg[id] = static_cast<uint32_t>(comps.size());
      counts.edges += comps.size();
      for (int c : comps)
      {
        t = s;
        clearBit(t.data(), c);
        bool inserted = false;
        const uint32_t pid = table.intern(t.data(), &inserted);
        if (inserted)
        {
          levels[size - 1].push_back(pid);
          indeg.push_back(0);
          outdeg.push_back(0);
          if (max_states && table.size() > max_states)
            return Outcome::failure(StatusCode::TIMEOUT,
                                    "graph larger than the limit of " + std::to_string(max_states) +
                                        " states");
        }
        ++outdeg[pid];
      }
    }
  }
  counts.vertices = table.size();

  // Traces: ways(S) = sum of ways(S - c) over its in-edges; the empty state has one.
  std::vector<long double> ways(table.size(), 0.0L);
  for (uint32_t id : levels[0])
    ways[id] = 1.0L;
  for (int size = 1; size <= n; ++size)
  {
    for (uint32_t id : levels[size])
    {
      std::copy(table.state(id), table.state(id) + words, s.begin());
      graph.removable(s.data(), comps);
      long double w = 0.0L;
      for (int c : comps)
      {
        t = s;
        clearBit(t.data(), c);
        w += ways[table.find(t.data())];
      }
      ways[id] = w;
    }
  }
  counts.traces = ways[levels[n][0]];

  // Extended graph: a vertex is (S, where the robot stands) = (S, approach k of the component
  // installed last), plus (empty, start). Each in-edge of S gives k vertices; each of those has
  // outdeg(S) * k out-edges. Every installation picks one of k approach poses.
  const uint32_t empty_id = levels[0].empty() ? StateTable::NONE : levels[0][0];
  for (std::size_t id = 0; id < table.size(); ++id)
  {
    const uint64_t at_s = static_cast<uint64_t>(k) * indeg[id] + (id == empty_id ? 1 : 0);
    counts.ext_vertices += at_s;
    counts.ext_edges += at_s * outdeg[id] * static_cast<uint64_t>(k);
  }
  counts.ext_traces = counts.traces * std::pow(static_cast<long double>(k), n);
  counts.table_bytes = table.memoryBytes() + (indeg.capacity() + outdeg.capacity()) * 4 +
                       ways.capacity() * sizeof(long double);
  counts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Outcome::success();
}

}  // namespace asm_planner
