/// @file assembly_graph.h
/// The symbolic assembly graph, generated on demand: vertices are valid partial structures,
/// an edge S -> S + c installs one component. See asm_planner/README.md for the rules.
#pragma once

#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/state_table.h"

namespace asm_planner
{
/// When a component counts as internal (cannot be reached, so cannot be removed / installed).
enum class InternalRule
{
  /// A beam bounding two or more cells is internal while any of its cells is closed (holds
  /// all of its beams). Nodes are never internal. The default.
  SHARED_BEAM_CLOSED_CELL,
  /// Nothing is internal: every valid sequence is allowed.
  NONE,
};

/// Validity and successor/predecessor generation over bitset states. Stateless after
/// construction, so one graph may serve several threads.
///
/// A state is valid when it is empty, holds one component (a lone node or a lone beam), or is
/// connected, where a beam touches its end nodes: a beam may hang from one installed node.
class AssemblyGraph
{
public:
  explicit AssemblyGraph(const AssemblyModel& model,
                         InternalRule rule = InternalRule::SHARED_BEAM_CLOSED_CELL);

  const AssemblyModel& model() const { return model_; }
  InternalRule rule() const { return rule_; }
  int components() const { return model_.size(); }
  int words() const { return words_; }

  /// Writes the full structure (every bit set) into `s` (words() words).
  void goalState(Word* s) const;
  /// Writes the empty structure.
  void emptyState(Word* s) const;
  bool isGoal(const Word* s) const;

  /// Valid partial structure (empty, single component or connected).
  bool isValid(const Word* s) const;
  /// Component c (installed in s) is enclosed by the rest of s under rule().
  bool isInternal(const Word* s, int c) const;
  /// Edge s -> s + c exists (s must be valid): c missing, s + c valid, c not internal in s + c.
  bool canAdd(const Word* s, int c) const;
  /// Edge s - c -> s exists (s must be valid): c installed, not internal, s - c valid.
  bool canRemove(const Word* s, int c) const;
  /// Every c with canAdd(s, c), ascending.
  void addable(const Word* s, std::vector<int>& out) const;
  /// Every c with canRemove(s, c), ascending; one linear pass (articulation points).
  void removable(const Word* s, std::vector<int>& out) const;

private:
  bool cellClosed(const Word* s, int cell) const;

  const AssemblyModel& model_;
  InternalRule rule_;
  int words_;
};

}  // namespace asm_planner
