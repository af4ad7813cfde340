#include "asm_planner/assembly_graph.h"

#include <algorithm>

namespace asm_planner
{
InternalRule internalRuleFromName(const std::string& name)
{
  if (name == "closed_cell")
    return InternalRule::SHARED_BEAM_CLOSED_CELL;
  if (name == "none")
    return InternalRule::NONE;
  return InternalRule::UNREACHABLE;
}

AssemblyGraph::AssemblyGraph(const AssemblyModel& model, InternalRule rule)
    : model_(model), rule_(rule), words_(model.size() > 0 ? (model.size() + 63) / 64 : 1)
{
  const int outside = static_cast<int>(model.cells().size());
  const int n = model.size();
  regions_of_.assign(n, {});
  sides_.assign(n, {{-1, -1}});
  for (int c = 0; c < n; ++c)
  {
    if (model.component(c).kind != ComponentKind::BEAM)
      continue;
    const std::vector<int>& cells = model.cellsOf(c);
    // A beam bounding fewer than two cells faces the outside on its free side(s).
    sides_[c] = {{cells.size() > 0 ? cells[0] : outside, cells.size() > 1 ? cells[1] : outside}};
    regions_of_[c] = {sides_[c][0], sides_[c][1]};
  }
  for (int c = 0; c < n; ++c)
  {
    if (model.component(c).kind != ComponentKind::NODE)
      continue;
    std::vector<int>& r = regions_of_[c];
    for (int b : model.neighbours(c))
      r.insert(r.end(), regions_of_[b].begin(), regions_of_[b].end());
    if (model.neighbours(c).size() < 2)
      r.push_back(outside);
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  region_beams_.assign(outside + 1, {});
  for (int b = 0; b < n; ++b)
    if (sides_[b][0] >= 0)
    {
      region_beams_[sides_[b][0]].push_back(b);
      if (sides_[b][1] != sides_[b][0])
        region_beams_[sides_[b][1]].push_back(b);
    }
}

void AssemblyGraph::reachableRegions(const Word* s, std::vector<char>& reachable) const
{
  const int outside = static_cast<int>(model_.cells().size());
  reachable.assign(outside + 1, 0);
  reachable[outside] = 1;
  // Breadth-first from the outside through the missing beams: O(components).
  thread_local std::vector<int> todo;
  todo.assign(1, outside);
  while (!todo.empty())
  {
    const int r = todo.back();
    todo.pop_back();
    for (int b : region_beams_[r])
    {
      if (testBit(s, b))
        continue;
      const int other = sides_[b][0] == r ? sides_[b][1] : sides_[b][0];
      if (!reachable[other])
      {
        reachable[other] = 1;
        todo.push_back(other);
      }
    }
  }
}

bool AssemblyGraph::internalGiven(const std::vector<char>& reachable, int c) const
{
  for (int r : regions_of_[c])
    if (reachable[r])
      return false;
  return !regions_of_[c].empty();
}

void AssemblyGraph::goalState(Word* s) const
{
  emptyState(s);
  for (int i = 0; i < components(); ++i)
    setBit(s, i);
}

void AssemblyGraph::emptyState(Word* s) const
{
  std::fill(s, s + words_, Word(0));
}

bool AssemblyGraph::isGoal(const Word* s) const
{
  return popcount(s, words_) == components();
}

bool AssemblyGraph::isValid(const Word* s) const
{
  const int n = components();
  int first = -1;
  int count = 0;
  for (int i = 0; i < n; ++i)
  {
    if (testBit(s, i))
    {
      if (first < 0)
        first = i;
      ++count;
    }
  }
  for (int w = 0; w < words_; ++w)  // bits past the last component make a state invalid
  {
    const int lo = w * 64;
    for (int b = 0; b < 64; ++b)
      if (lo + b >= n && ((s[w] >> b) & 1u))
        return false;
  }
  if (count <= 1)
    return true;
  std::vector<char> seen(n, 0);
  std::vector<int> todo{first};
  seen[first] = 1;
  int reached = 1;
  while (!todo.empty())
  {
    const int v = todo.back();
    todo.pop_back();
    for (int u : model_.neighbours(v))
    {
      if (!seen[u] && testBit(s, u))
      {
        seen[u] = 1;
        ++reached;
        todo.push_back(u);
      }
    }
  }
  return reached == count;
}

bool AssemblyGraph::cellClosed(const Word* s, int cell) const
{
  for (int b : model_.cells()[cell].beams)
    if (!testBit(s, b))
      return false;
  return true;
}

bool AssemblyGraph::isInternal(const Word* s, int c) const
{
  if (rule_ == InternalRule::NONE)
    return false;
  if (rule_ == InternalRule::UNREACHABLE)
  {
    thread_local std::vector<char> reachable;
    reachableRegions(s, reachable);
    return internalGiven(reachable, c);
  }
  const std::vector<int>& cells = model_.cellsOf(c);
  if (cells.size() < 2)
    return false;
  for (int cell : cells)
    if (cellClosed(s, cell))
      return true;
  return false;
}

bool AssemblyGraph::canAdd(const Word* s, int c) const
{
  if (c < 0 || c >= components() || testBit(s, c))
    return false;
  bool empty = true;
  for (int w = 0; w < words_ && empty; ++w)
    empty = s[w] == 0;
  if (!empty)
  {
    bool touches = false;
    for (int u : model_.neighbours(c))
      touches = touches || testBit(s, u);
    if (!touches)
      return false;
  }
  if (rule_ == InternalRule::NONE)
    return true;
  thread_local std::vector<Word> t;
  t.assign(s, s + words_);
  setBit(t.data(), c);
  if (rule_ == InternalRule::UNREACHABLE)
  {
    thread_local std::vector<char> reachable;
    reachableRegions(t.data(), reachable);
    return !internalGiven(reachable, c) && strandedGiven(t.data(), reachable) < 0;
  }
  // Internal in s + c: one of c's cells holds every beam but c.
  if (model_.cellsOf(c).size() >= 2)
    for (int cell : model_.cellsOf(c))
      if (cellClosed(t.data(), cell))
        return false;
  return stranded(t.data()) < 0;
}

int AssemblyGraph::strandedGiven(const Word* s, const std::vector<char>& reachable) const
{
  for (int m = 0; m < components(); ++m)
    if (!testBit(s, m) && internalGiven(reachable, m))
      return m;
  return -1;
}

int AssemblyGraph::stranded(const Word* s) const
{
  if (rule_ == InternalRule::NONE)
    return -1;
  if (rule_ == InternalRule::UNREACHABLE)
  {
    thread_local std::vector<char> reachable;
    reachableRegions(s, reachable);
    return strandedGiven(s, reachable);
  }
  // Closed-cell rule: a missing shared beam whose other beams of a cell are all installed would
  // close that cell.
  thread_local std::vector<Word> t;
  t.assign(s, s + words_);
  for (int m = 0; m < components(); ++m)
  {
    if (testBit(t.data(), m) || model_.cellsOf(m).size() < 2)
      continue;
    setBit(t.data(), m);
    bool closes = false;
    for (int cell : model_.cellsOf(m))
      closes = closes || cellClosed(t.data(), cell);
    clearBit(t.data(), m);
    if (closes)
      return m;
  }
  return -1;
}

bool AssemblyGraph::canRemove(const Word* s, int c) const
{
  if (c < 0 || c >= components() || !testBit(s, c) || isInternal(s, c))
    return false;
  std::vector<Word> t(s, s + words_);
  clearBit(t.data(), c);
  return isValid(t.data());
}

void AssemblyGraph::addable(const Word* s, std::vector<int>& out) const
{
  out.clear();
  for (int c = 0; c < components(); ++c)
    if (canAdd(s, c))
      out.push_back(c);
}

void AssemblyGraph::removable(const Word* s, std::vector<int>& out) const
{
  out.clear();
  const int n = components();
  thread_local std::vector<int> installed, disc, low, parent, next_edge, stack;
  thread_local std::vector<char> cut;
  installed.clear();
  for (int i = 0; i < n; ++i)
    if (testBit(s, i))
      installed.push_back(i);
  const int m = static_cast<int>(installed.size());
  cut.assign(n, 0);
  if (m >= 3)
  {
    // Iterative Tarjan: removing a non-articulation component keeps s connected.
    disc.assign(n, -1);
    low.assign(n, 0);
    parent.assign(n, -1);
    next_edge.assign(n, 0);
    const int root = installed[0];
    int time = 0;
    int root_children = 0;
    stack.clear();
    stack.push_back(root);
    disc[root] = low[root] = time++;
    while (!stack.empty())
    {
      const int v = stack.back();
      const std::vector<int>& nb = model_.neighbours(v);
      if (next_edge[v] < static_cast<int>(nb.size()))
      {
        const int u = nb[next_edge[v]++];
        if (!testBit(s, u))
          continue;
        if (disc[u] < 0)
        {
          parent[u] = v;
          disc[u] = low[u] = time++;
          if (v == root)
            ++root_children;
          stack.push_back(u);
        }
        else if (u != parent[v])
        {
          low[v] = std::min(low[v], disc[u]);
        }
        continue;
      }
      stack.pop_back();
      const int p = parent[v];
      if (p >= 0)
      {
        low[p] = std::min(low[p], low[v]);
        if (p != root && low[v] >= disc[p])
          cut[p] = 1;
      }
    }
    if (root_children >= 2)
      cut[root] = 1;
  }
  thread_local std::vector<char> reachable;
  if (rule_ == InternalRule::UNREACHABLE)
    reachableRegions(s, reachable);
  for (int c : installed)
  {
    if (cut[c])
      continue;
    const bool internal =
        rule_ == InternalRule::UNREACHABLE ? internalGiven(reachable, c) : isInternal(s, c);
    if (!internal)
      out.push_back(c);
  }
}

}  // namespace asm_planner
