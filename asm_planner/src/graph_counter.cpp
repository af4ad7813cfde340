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
  const uint64_t k = static_cast<uint64_t>(graph.model().approachCount());
  counts = GraphCounts();
  counts.components = n;
  counts.approach_positions = static_cast<int>(k);

  // One table per level (states of j components): the walk goes down level by level and the
  // trace count back up, so each level needs only its own ids and its neighbour's.
  std::vector<StateTable> levels;
  levels.reserve(n + 1);
  for (int j = 0; j <= n; ++j)
    levels.emplace_back(n);
  std::vector<Word> s(words), t(words);
  graph.goalState(s.data());
  levels[n].intern(s.data());
  std::vector<uint32_t> outdeg(1, 0), next_outdeg;
  std::vector<int> comps;
  std::size_t peak_bytes = 0;
  uint64_t states = 1;
  for (int size = n; size >= 0; --size)
  {
    StateTable& level = levels[size];
    next_outdeg.assign(0, 0);
    for (uint32_t id = 0; id < level.size(); ++id)
    {
      std::copy(level.state(id), level.state(id) + words, s.begin());
      if (size > 0)
        graph.removable(s.data(), comps);
      else
        comps.clear();
      // Extended graph: a vertex is (S, where the robot stands) = (S, approach pose of the
      // component installed last), plus (empty, start); each of them has outdeg * k out-edges.
      const uint64_t at_s = k * comps.size() + (size == 0 ? 1 : 0);
      counts.ext_vertices += at_s;
      counts.ext_edges += at_s * outdeg[id] * k;
      counts.edges += comps.size();
      for (int c : comps)
      {
        t = s;
        clearBit(t.data(), c);
        bool inserted = false;
        const uint32_t pid = levels[size - 1].intern(t.data(), &inserted);
        if (inserted)
        {
          next_outdeg.push_back(0);
          if (max_states && ++states > max_states)
            return Outcome::failure(
                StatusCode::TIMEOUT,
                "graph larger than the limit of " + std::to_string(max_states) + " states");
        }
        ++next_outdeg[pid];
      }
    }
    outdeg.swap(next_outdeg);
    std::size_t bytes = outdeg.capacity() * 4 + next_outdeg.capacity() * 4;
    for (const StateTable& l : levels)
      bytes += l.memoryBytes();
    peak_bytes = std::max(peak_bytes, bytes);
    counts.vertices += level.size();
  }

  // Traces: ways(S) = sum of ways(S - c) over its in-edges; the empty state has one.
  std::vector<long double> below(1, 1.0L), here;
  for (int size = 1; size <= n; ++size)
  {
    const StateTable& level = levels[size];
    here.assign(level.size(), 0.0L);
    for (uint32_t id = 0; id < level.size(); ++id)
    {
      std::copy(level.state(id), level.state(id) + words, s.begin());
      graph.removable(s.data(), comps);
      for (int c : comps)
      {
        t = s;
        clearBit(t.data(), c);
        here[id] += below[levels[size - 1].find(t.data())];
      }
    }
    below.swap(here);
    levels[size - 1] = StateTable(n);  // frees its memory
  }
  counts.traces = below.empty() ? 0.0L : below[0];
  counts.ext_traces = counts.traces * std::pow(static_cast<long double>(k), n);
  counts.table_bytes = peak_bytes;
  counts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Outcome::success();
}

}  // namespace asm_planner
