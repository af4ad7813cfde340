/// @file lattice.h
/// Generator of W x H square-lattice goals: (W+1)(H+1) nodes, W(H+1)+H(W+1) beams, in a room
/// sized to fit with a storage area holding one slot per component.
#pragma once

#include <string>

#include "asm_planner/goal.h"
#include "asm_planner/outcome.h"

namespace asm_planner
{
/// Options of `rosrun asm_planner lattice W H [options]`.
struct LatticeOptions
{
  int width = 1;               ///< cells along x (>= 1)
  int height = 1;              ///< cells along y (>= 1)
  double spacing = 2.0;        ///< node centre to node centre (m)
  double node_height = 0.5;    ///< z of the node centres in the structure frame (m)
  double margin = 3.0;         ///< free floor between the structure and the walls (m)
  double storage_depth = 2.0;  ///< depth of the storage strip along the room's south wall (m)
  int obstacles = 0;           ///< number of seeded random box obstacles placed in free floor
  /// ManipulatorSpec::carry_height of the goal (m; 0: carried low, as the paper's robot). Above
  /// the nodes' tops, a beam held crosswise passes over the rows of nodes between which it
  /// cannot be carried (spacing minus a node is shorter than a beam), so lattices larger than
  /// a few cells can be built.
  double carry_height = 0.0;
  unsigned seed = 0;  ///< seed of the obstacle placement
  std::string name;   ///< goal name (default "lattice_WxH")
};

/// Builds a lattice goal. INVALID_REQUEST when an option is out of range (message names it).
Outcome makeLatticeGoal(const LatticeOptions& options, GoalSpec& goal);

}  // namespace asm_planner
