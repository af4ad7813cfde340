/// @file svg.h
/// Top-view SVG drawings of a goal and of a plan: room, walls, obstacles, storage, crane
/// workspace, the target structure, the robot start and, per step, the drives, the approach
/// pose, the installed component and crane markers. Pure functions returning text; the output
/// is deterministic (fixed number formatting) and well-formed XML.
#pragma once

#include <string>

#include "asm_planner/assembly_model.h"
#include "asm_planner/plan.h"

namespace asm_planner
{
/// How planToSvg / goalToSvg draw.
struct SvgOptions
{
  double scale = 50.0;          ///< pixels per metre (values <= 0 or non-finite: 50)
  double margin = 30.0;         ///< pixels around the drawn world extent (< 0: 0)
  bool show_paths = true;       ///< draw the retrieve (dashed) and install (solid) drives
  bool show_approaches = true;  ///< draw each step's approach-pose footprint
  bool show_ids = true;         ///< label target components with their ids (small text)
  std::string title;            ///< replaces the goal name in the title when not empty
};

/// Top view of `plan` on the goal of `model` (y up). Steps are numbered from 1 and coloured from
/// a fixed palette that cycles by step. A step's drives are drawn as polylines through its
/// waypoints; with empty waypoint lists (cheap cost models), as straight segments
/// robot_from -> pick pose -> approach pose. Braced steps get an X at the crane hook.
std::string planToSvg(const Plan& plan, const AssemblyModel& model, const SvgOptions& options = {});

/// Top view of the goal of `model` alone: room, obstacles, storage, crane workspace, the target
/// structure and the robot start.
std::string goalToSvg(const AssemblyModel& model, const SvgOptions& options = {});

}  // namespace asm_planner
