/// @file dead_ends.h
/// What the search learns from impassable edges: an installation that cannot be done into a
/// structure cannot be done into any structure holding it, so a state in which some missing
/// component has every approach cut off that way is a dead end. See README, "Search".
#pragma once

#include <cstdint>
#include <vector>

#include "asm_planner/state_table.h"

namespace asm_planner
{
/// Per (component, approach): the smallest installed sets known so far into which that
/// installation is impassable for a reason that more structure cannot take away
/// (EdgeCost::lasting: the approach pose, the installed component or the carrying drive blocked
/// by walls, obstacles or the structure, the drive not found with the storage emptied either;
/// evaluated at the goal's placement). A state holding such a set for every approach of a
/// missing component can never be completed. The premise is the planner's model: more
/// installed components are only more obstacles (see README, "Search"). Not thread-safe.
class DeadEnds
{
 public:
  /// `components` components of `approaches` approach poses each, states of `words` words.
  DeadEnds(int components, int approaches, int words);

  /// Installing `component` from `approach` into `state` is impassable for good. Keeps only
  /// minimal sets: one that holds a known set adds nothing, and known sets holding it go.
  void add(const Word* state, int component, int approach);

  /// A missing component of `state` every approach of which is cut off by a known set that
  /// `state` holds, or -1 (no dead end is known).
  int deadComponent(const Word* state) const;

  /// Sets kept (all components and approaches).
  std::size_t size() const;

 private:
  bool holds(const Word* big, const Word* small) const;

  int components_;
  int approaches_;
  int words_;
  /// sets_[c * approaches_ + a]: flattened installed sets, words_ each.
  std::vector<std::vector<Word>> sets_;
};

}  // namespace asm_planner
