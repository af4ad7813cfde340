/// @file assignment.h
/// Minimum-cost assignment (Hungarian method), used by the search's heuristic.
#pragma once

#include <vector>

namespace asm_planner
{
/// Minimum total cost of a perfect matching of rows to columns of the n x n row-major matrix
/// `cost`. O(n^3); `cost` entries must be finite.
double minCostAssignment(const std::vector<double>& cost, int n);

}  // namespace asm_planner
