/// @file plan_requests.h
/// The behaviour requests of one plan step (asm_planner::PlanStep), as the executive sends them:
/// Goto waypoints, Align markers, the grasp / install parameters and the crane's.
#pragma once

#include "asm_planner/plan.h"
#include "asm_sim/sim_types.h"

namespace asm_sim
{
/// Goto along the step's retrieve path (to the pick pose).
GotoRequest retrieveGoto(const asm_planner::PlanStep& step);
/// Goto along the step's install path (carrying, to the approach pose).
GotoRequest installGoto(const asm_planner::PlanStep& step);
/// Align with the step's markers (component * 4 + side).
AlignRequest stepAlign(const asm_planner::PlanStep& step, int min_visible = 2);
/// Grasp of the step's component, held for the step's approach.
ManipulateRequest stepGrasp(const asm_planner::PlanStep& step);
/// Install of the step's component at its install pose (structure frame), with its connections.
ManipulateRequest stepPlace(const asm_planner::PlanStep& step);
/// Brace of the step's crane component (component -1 when the step needs no brace).
BraceRequest stepBrace(const asm_planner::PlanStep& step);
/// Reposition of the step (0, 0 when it needs none).
RepositionRequest stepReposition(const asm_planner::PlanStep& step);
}  // namespace asm_sim
