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

/// Checks every Goto path of the plan (retrieve and install drives, setup tasks) with planar
/// boxes, independently of the motion planner's FCL world: the robot footprint (with the carried
/// component on install drives) must stay inside the room and off every obstacle and every
/// component installed in the step's source state, at every pose of the motion: the poses
/// every `resolution` metres of footprint travel, and between them (a pose checked grown by g
/// covers every pose within g of footprint travel; an interval its ends do not cover is halved
/// down to 0.5 mm). A pose may overlap by `tolerance`, what the drive planner's sweep check
/// allows (pass the planner's DriveOptions::sweep_tolerance); 0, as that option's "the samples
/// alone", checks the samples alone, at true size.
/// Skid-steer (the Goto contract, see SegmentMotion in drive_planner.h): along each segment the
/// base turns in place onto the segment (backwards when both waypoint yaws face away from it and
/// it is at most `max_reverse` long), drives straight, and turns in place to the next waypoint's
/// yaw; holonomic: position and yaw interpolated together. INVALID_REQUEST naming the step, the
/// drive and the point otherwise.
Outcome validatePlanPaths(const AssemblyModel& model, const Plan& plan, double resolution = 0.05,
                          bool skid_steer = true, double max_reverse = 1.5,
                          double tolerance = 0.001);

}  // namespace asm_planner
