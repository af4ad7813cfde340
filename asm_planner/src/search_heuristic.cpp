// The search's admissible heuristic: install bounds, the state bound, and the retrieve
// assignment (exact for few missing components; from the expanded parent's optimal dual for
// many, see AssemblyPlanner::expand).
#include <algorithm>
#include <cmath>
#include <limits>

#include "asm_planner/assignment.h"
#include "asm_planner/search.h"

namespace asm_planner
{
namespace
{
/// Most missing components for which every generated node gets its exact assignment (beyond:
/// the parent's dual, a lower bound of it).
constexpr int ASSIGNMENT_LIMIT = 48;
/// Assignment cost of a component retrieved from its own approach pose: never chosen.
constexpr double FORBIDDEN = 1e9;
/// Expanded nodes whose optimal duals are kept for warm starts of their children.
constexpr std::size_t EXPANSION_CACHE = 64;
}  // namespace

void AssemblyPlanner::prepareHeuristic()
{
  const int n = graph_.components();
  const int k = graph_.model().approachCount();
  nearest_.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (int from = 0; from < n; ++from)
    for (int c = 0; c < n; ++c)
    {
      double best = std::numeric_limits<double>::infinity();
      for (int a = 0; a < k; ++a)
        best = std::min(best, costs_.retrieveLowerBound(from * k + a, c));
      nearest_[static_cast<std::size_t>(from) * n + c] = best;
    }
}

double AssemblyPlanner::installPart(const Word* state, int position,
                                    std::vector<int>& missing) const
{
  const int n = graph_.components();
  missing.clear();
  double h = 0.0;
  for (int c = 0; c < n; ++c)
  {
    if (testBit(state, c))
      continue;
    missing.push_back(c);
    h += position == ANY_POSITION ? costs_.lowerBound(c) : costs_.installLowerBound(c);
  }
  if (position != ANY_POSITION && !missing.empty())
    h += costs_.stateLowerBound(state);
  return h;
}

void AssemblyPlanner::retrieveMatrix(const std::vector<int>& missing, int position,
                                     std::vector<double>& cost) const
{
  // Rows: the missing components and one free row; columns: the current position and the
  // missing components (the robot retrieves each missing component from a different place).
  const int n = graph_.components();
  const int m = static_cast<int>(missing.size());
  const int size = m + 1;
  cost.assign(static_cast<std::size_t>(size) * size, 0.0);
  for (int r = 0; r < m; ++r)
  {
    const int c = missing[r];
    double* row = &cost[static_cast<std::size_t>(r) * size];
    row[0] = retrieveBound(position, c);
    for (int j = 0; j < m; ++j)
      row[j + 1] = j == r ? FORBIDDEN : nearest_[static_cast<std::size_t>(missing[j]) * n + c];
  }
}

double AssemblyPlanner::heuristic(const Word* state, int position) const
{
  if (!options_.use_heuristic)
    return 0.0;
  thread_local std::vector<int> missing;
  const double h = installPart(state, position, missing);
  if (position == ANY_POSITION || missing.empty())
    return h;  // base graph: its edges cost their lower bounds, so this is exact
  // Tighter: every missing component is retrieved from a different place — where the robot
  // stands now, or an approach pose of another missing component (each used once).
  thread_local std::vector<double> cost;
  retrieveMatrix(missing, position, cost);
  return h + minCostAssignment(cost, static_cast<int>(missing.size()) + 1);
}

void AssemblyPlanner::inheritDuals(const Expansion& parent, int component,
                                   const std::vector<double>& cost, AssignmentDuals& duals) const
{
  // The parent's optimal dual without the row and column of the component just installed,
  // column 0 re-priced (the robot moved) and the at most two rows left single unmatched:
  // feasible and tight where matched, so completeAssignment() re-matches in O(m^2) per row.
  const int pm = static_cast<int>(parent.missing.size());
  const int size = pm;  // the child has pm - 1 missing components, plus the free row
  const int removed = static_cast<int>(
      std::find(parent.missing.begin(), parent.missing.end(), component) - parent.missing.begin());
  // Parent 1-based rows: 1..pm components, pm + 1 free; columns: 1 position, 2..pm + 1.
  auto row_of = [&](int parent_row)
  { return parent_row - 1 > removed ? parent_row - 1 : parent_row; };
  duals.reset(size);
  for (int i = 1; i <= pm + 1; ++i)
    if (i != removed + 1)
      duals.u[row_of(i)] = parent.duals.u[i];
  for (int j = 2; j <= pm + 1; ++j)
  {
    if (j == removed + 2)
      continue;
    const int nj = j - 2 > removed ? j - 1 : j;
    duals.v[nj] = parent.duals.v[j];
    const int r = parent.duals.p[j];
    if (r != removed + 1)
      duals.p[nj] = row_of(r);
  }
  double v0 = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= size; ++i)
    v0 = std::min(v0, cost[static_cast<std::size_t>(i - 1) * size] - duals.u[i]);
  duals.v[1] = v0;
}

const AssemblyPlanner::Expansion* AssemblyPlanner::expand(uint32_t node_index, const Word* state,
                                                          int position)
{
  if (!options_.use_heuristic || position == ANY_POSITION)
    return nullptr;
  Expansion e;
  installPart(state, position, e.missing);
  if (e.missing.empty())
    return nullptr;
  thread_local std::vector<double> cost;
  retrieveMatrix(e.missing, position, cost);
  const int size = static_cast<int>(e.missing.size()) + 1;
  const Node& node = nodes_[node_index];
  auto parent = node.parent == StateTable::NONE ? expansions_.end() : expansions_.find(node.parent);
  if (parent != expansions_.end() && parent->second.missing.size() == e.missing.size() + 1)
    inheritDuals(parent->second, node.component, cost, e.duals);
  else
    e.duals.reset(size);
  completeAssignment(cost, size, e.duals);
  if (expansion_order_.size() >= EXPANSION_CACHE)
  {
    expansions_.erase(expansion_order_.front());
    expansion_order_.pop_front();
  }
  expansion_order_.push_back(node_index);
  return &(expansions_[node_index] = std::move(e));
}

double AssemblyPlanner::childHeuristic(const Expansion& parent, const Word* child_state,
                                       int component, int child_position) const
{
  thread_local std::vector<int> missing;
  const double h = installPart(child_state, child_position, missing);
  if (missing.empty())
    return h;
  if (static_cast<int>(missing.size()) <= ASSIGNMENT_LIMIT)
  {
    // Few missing: the child's exact assignment, warm-started from the parent's optimal dual.
    thread_local std::vector<double> cost;
    thread_local AssignmentDuals duals;
    retrieveMatrix(missing, child_position, cost);
    inheritDuals(parent, component, cost, duals);
    return h + completeAssignment(cost, static_cast<int>(missing.size()) + 1, duals);
  }
  // The parent's optimal dual without the installed component's row and column, and a new
  // potential for column 0 (the robot now stands at child_position): feasible for the child's
  // assignment, so its value bounds the child's optimum from below.
  const int pm = static_cast<int>(parent.missing.size());
  const int removed = static_cast<int>(
      std::find(parent.missing.begin(), parent.missing.end(), component) - parent.missing.begin());
  const AssignmentDuals& d = parent.duals;
  double value = 0.0;
  double v0 = -d.u[pm + 1];  // the free row costs 0 everywhere
  for (int r = 0; r < pm; ++r)
  {
    if (r == removed)
      continue;
    value += d.u[r + 1];
    v0 = std::min(v0, retrieveBound(child_position, parent.missing[r]) - d.u[r + 1]);
  }
  value += d.u[pm + 1];
  for (int j = 2; j <= pm + 1; ++j)
    if (j != removed + 2)
      value += d.v[j];
  return h + value + v0;
}

}  // namespace asm_planner
