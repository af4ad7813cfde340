/// @file graph_counter.h
/// Counting mode: walks the whole base graph goal-to-start by disassembly and counts vertices,
/// edges and start-to-goal traces (dynamic programming over states, no enumeration of traces).
/// Extended-graph figures follow from the base walk (see README, "Extended graph").
#pragma once

#include <cstdint>
#include <string>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/outcome.h"

namespace asm_planner
{
/// Figures of one structure's graphs.
struct GraphCounts
{
  int components = 0;
  int approach_positions = 0;
  uint64_t vertices = 0;      ///< base graph: states reachable from the goal by disassembly
  uint64_t edges = 0;         ///< base graph: installation steps between those states
  long double traces = 0;     ///< base graph: start-to-goal sequences
  uint64_t ext_vertices = 0;  ///< extended: (state, robot position) pairs
  uint64_t ext_edges = 0;
  long double ext_traces = 0;
  double seconds = 0.0;         ///< wall time of the walk
  std::size_t table_bytes = 0;  ///< memory held by the state table and per-state counters
};

/// Counts the graphs. TIMEOUT when more than `max_states` states (0: no limit) would be needed,
/// with the figures reached so far left out.
Outcome countGraph(const AssemblyGraph& graph, GraphCounts& counts, uint64_t max_states = 0);

/// A count as text: exact below 1e15, else like "1.1e13".
std::string formatCount(long double value);

}  // namespace asm_planner
