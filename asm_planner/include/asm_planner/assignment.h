/// @file assignment.h
/// Minimum-cost assignment (Hungarian method), used by the search's heuristic.
#pragma once

#include <vector>

namespace asm_planner
{
/// Potentials and a partial matching of an n x n assignment problem, 1-based as the solver
/// keeps them: u[1..n] for rows, v[1..n] for columns, p[j] the row matched to column j (0: none).
/// Index 0 of each vector is the solver's scratch entry.
struct AssignmentDuals
{
  std::vector<double> u;
  std::vector<double> v;
  std::vector<int> p;

  /// Zero potentials and no matching for an n x n problem.
  void reset(int n);
  /// The dual objective sum(u) + sum(v): a lower bound on every perfect matching's cost while
  /// the potentials are feasible (cost(i, j) >= u[i] + v[j]).
  double value() const;
};

/// Minimum total cost of a perfect matching of rows to columns of the n x n row-major matrix
/// `cost`. O(n^3); `cost` entries must be finite.
double minCostAssignment(const std::vector<double>& cost, int n);

/// Completes a partial matching by shortest augmenting paths, O(n^2) per unmatched row.
/// `duals` must be feasible for `cost` with every matched pair tight (as reset() or a previous
/// solve of a matrix differing only in unmatched rows and columns leaves them). Returns the
/// optimal cost; `duals` then holds an optimal dual and the matching.
double completeAssignment(const std::vector<double>& cost, int n, AssignmentDuals& duals);

}  // namespace asm_planner
