/// @file search_internal.h
/// Pieces the search's translation units share (not part of the public API).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"

namespace asm_planner
{
/// "N of M evaluated edges impassable (id n, id n, ...)": the impassable edges of an INFEASIBLE
/// search, tallied by component (`counts` indexed by component, in model order) so that the
/// components that cut it off show; no tally when none.
inline std::string impassableSummary(const AssemblyModel& model, uint64_t impassable,
                                     uint64_t evaluated, const std::vector<int>& counts)
{
  std::string tally;
  for (int c = 0; c < model.size() && c < static_cast<int>(counts.size()); ++c)
    if (counts[c] > 0)
      tally +=
          (tally.empty() ? "" : ", ") + model.component(c).id + " " + std::to_string(counts[c]);
  return std::to_string(impassable) + " of " + std::to_string(evaluated) +
         " evaluated edges impassable" + (tally.empty() ? "" : " (" + tally + ")");
}
}  // namespace asm_planner
