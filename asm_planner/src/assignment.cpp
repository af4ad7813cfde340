#include "asm_planner/assignment.h"

#include <limits>

namespace asm_planner
{
void AssignmentDuals::reset(int n)
{
  u.assign(n + 1, 0.0);
  v.assign(n + 1, 0.0);
  p.assign(n + 1, 0);
}

double AssignmentDuals::value() const
{
  double total = 0.0;
  for (std::size_t i = 1; i < u.size(); ++i)
    total += u[i];
  for (std::size_t j = 1; j < v.size(); ++j)
    total += v[j];
  return total;
}

double completeAssignment(const std::vector<double>& cost, int n, AssignmentDuals& d)
{
  // Jonker-Volgenant style shortest augmenting paths with potentials (1-based internals).
  const double inf = std::numeric_limits<double>::infinity();
  thread_local std::vector<double> minv;
  thread_local std::vector<int> way;
  thread_local std::vector<char> used, matched;
  std::vector<double>& u = d.u;
  std::vector<double>& v = d.v;
  std::vector<int>& p = d.p;
  way.assign(n + 1, 0);
  matched.assign(n + 1, 0);
  for (int j = 1; j <= n; ++j)
    matched[p[j]] = 1;
  for (int i = 1; i <= n; ++i)
  {
    if (matched[i])
      continue;
    p[0] = i;
    int j0 = 0;
    minv.assign(n + 1, inf);
    used.assign(n + 1, 0);
    do
    {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j)
      {
        if (used[j])
          continue;
        const double cur = cost[static_cast<std::size_t>(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j])
        {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta)
        {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j)
      {
        if (used[j])
        {
          u[p[j]] += delta;
          v[j] -= delta;
        }
        else
        {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do
    {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  p[0] = 0;
  double total = 0.0;
  for (int j = 1; j <= n; ++j)
    total += cost[static_cast<std::size_t>(p[j] - 1) * n + (j - 1)];
  return total;
}

double minCostAssignment(const std::vector<double>& cost, int n)
{
  thread_local AssignmentDuals duals;
  duals.reset(n);
  return completeAssignment(cost, n, duals);
}

}  // namespace asm_planner
