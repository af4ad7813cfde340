/// @file assembly_graph.h
/// The symbolic assembly graph, generated on demand: vertices are valid partial structures,
/// an edge S -> S + c installs one component. See asm_planner/README.md for the rules.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/state_table.h"

namespace asm_planner
{
/// When a component counts as internal (cannot be reached, so cannot be removed / installed).
enum class InternalRule
{
  /// The default. A component is internal when the robot cannot reach any side of it: the
  /// regions (cells, and the outside) are joined through missing beams, and a component is
  /// reachable while one of its regions (a beam's two sides; the cells around a node, or the
  /// outside for a node on the border) is joined to the outside.
  UNREACHABLE,
  /// A beam bounding two or more cells is internal while any of its cells is closed (holds
  /// all of its beams); nodes never are. Gives the paper's two-square figures, but no lattice
  /// with an inner cell (3x3 and larger) can be built under it: the last beam of an inner cell
  /// always closes one of its cells.
  SHARED_BEAM_CLOSED_CELL,
  /// Nothing is internal: every valid sequence is allowed.
  NONE,
};

/// The rule named as in goal files: "unreachable", "closed_cell" or "none" (the parser accepts
/// no other; anything else gives the default, UNREACHABLE).
InternalRule internalRuleFromName(const std::string& name);

/// Validity and successor/predecessor generation over bitset states. Stateless after
/// construction, so one graph may serve several threads.
///
/// A state is valid when it is empty, holds one component (a lone node or a lone beam), or is
/// connected, where a beam touches its end nodes: a beam may hang from one installed node.
class AssemblyGraph
{
 public:
  explicit AssemblyGraph(const AssemblyModel& model, InternalRule rule = InternalRule::UNREACHABLE);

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
  /// Edge s -> s + c exists (s must be valid): c missing, s + c valid, c not internal in s + c,
  /// and s + c no dead end (no missing component of it is already internal, i.e. could never be
  /// added), so every state the forward search reaches can still be completed.
  bool canAdd(const Word* s, int c) const;
  /// Edge s - c -> s exists (s must be valid): c installed, not internal, s - c valid.
  bool canRemove(const Word* s, int c) const;
  /// A missing component of s that could never be added under rule() (already enclosed), or -1:
  /// s is then a dead end, from which no sequence reaches the goal.
  int stranded(const Word* s) const;
  /// Every c with canAdd(s, c), ascending.
  void addable(const Word* s, std::vector<int>& out) const;
  /// Every c with canRemove(s, c), ascending; one linear pass (articulation points).
  void removable(const Word* s, std::vector<int>& out) const;

  /// Regions (0 .. cells-1, and cells() for the outside) joined to the outside in state s.
  void reachableRegions(const Word* s, std::vector<char>& reachable) const;

 private:
  bool cellClosed(const Word* s, int cell) const;
  bool internalGiven(const std::vector<char>& reachable, int c) const;

  /// Per component: the regions it faces (UNREACHABLE rule).
  std::vector<std::vector<int>> regions_of_;
  /// Per beam: the two regions it separates (-1 for none).
  std::vector<std::array<int, 2>> sides_;
  int strandedGiven(const Word* s, const std::vector<char>& reachable) const;
  /// Per region (cells, then the outside): the beams with a side in it.
  std::vector<std::vector<int>> region_beams_;

  const AssemblyModel& model_;
  InternalRule rule_;
  int words_;
};

}  // namespace asm_planner
