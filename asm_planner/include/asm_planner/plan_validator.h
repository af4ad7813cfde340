/// @file plan_validator.h
/// Independent check of a plan against the symbolic rules, sharing no code with the search
/// beyond the graph's edge predicate.
#pragma once

#include "asm_planner/assembly_graph.h"
#include "asm_planner/outcome.h"
#include "asm_planner/plan.h"

namespace asm_planner
{
/// SUCCESS when every step adds exactly one component, its source is the previous step's
/// target (the first's is `plan.initial`), every intermediate state is a valid partial
/// structure reached by an allowed edge, and the last state is the goal. Otherwise
/// INVALID_REQUEST naming the first offending step.
Outcome validatePlan(const AssemblyGraph& graph, const Plan& plan);

}  // namespace asm_planner
