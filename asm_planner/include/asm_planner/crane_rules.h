/// @file crane_rules.h
/// When a step needs the crane (BraceStructure, RepositionStructure) and with which parameters:
/// pure functions of the structure state and the component, shared by the evaluators.
#pragma once

#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/plan.h"
#include "asm_planner/state_table.h"

namespace asm_planner
{
/// BraceStructure rule for installing `component` into `source` (nullptr: empty), target
/// T = source + component. A beam *hangs* in a state when exactly one of its end nodes is
/// installed. The brace is needed when the component is a beam hanging in T, when it is a node
/// installed at the free end of a beam hanging in `source`, or when T holds any other hanging
/// beam; the crane holds that beam (first match in this order, lowest index) at its free end:
/// `hook` is the beam's end point on the side of its missing (or just installed) node.
CraneStep braceStep(const AssemblyModel& model, const Word* source, int component);

/// RepositionStructure rule: needed when the step closes a cell (model.cells(): every beam of
/// the cell and every end node of those beams installed) that `source` did not close. The
/// closing beam is the component itself, or for a node the lowest-index beam of the closed cell
/// it touches. The braced structure is translated by the joint's nominal misalignment,
/// min(misalignment * closing beam length, crane.max_reposition), along the closing beam's axis
/// (dx, dy); `hook` is the centre of the footprint bounds of T.
CraneStep repositionStep(const AssemblyModel& model, const Word* source, int component,
                         double misalignment);

/// Planar bounding box of the installed components' boxes of `state` (nullptr or empty: an
/// empty rectangle at the origin), plus `extra` (a component index or -1).
Rect structureBounds(const AssemblyModel& model, const Word* state, int extra = -1);

/// A lower bound on the BraceStructure steps every sequence from `state` to the goal needs: a
/// node joins the structure only through a beam hanging from its neighbour (so installing it
/// needs the brace), and that beam hung when it was installed. Every missing node costs one,
/// plus one when no installed beam reaches it yet; 2 (nodes - 1) from the empty structure.
/// It drops by at most one per step, and only on steps that brace.
int bracesStillNeeded(const AssemblyModel& model, const Word* state);

}  // namespace asm_planner
