/// @file search_internal.h
/// Pieces the search's translation units share (not part of the public API).
#pragma once

#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"

namespace asm_planner
{
/// "id n, id n, ..." of the components with impassable edges (`counts` indexed by component),
/// in model order: which components cut an INFEASIBLE search off. Empty when none.
inline std::string impassableTally(const AssemblyModel& model, const std::vector<int>& counts)
{
  std::string tally;
  for (int c = 0; c < model.size() && c < static_cast<int>(counts.size()); ++c)
    if (counts[c] > 0)
      tally +=
          (tally.empty() ? "" : ", ") + model.component(c).id + " " + std::to_string(counts[c]);
  return tally;
}
}  // namespace asm_planner
