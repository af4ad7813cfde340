/// @file plan_requests.cpp
#include "asm_sim/plan_requests.h"

namespace asm_sim
{
GotoRequest retrieveGoto(const asm_planner::PlanStep& step)
{
  GotoRequest r;
  r.waypoints = step.retrieve_path;
  return r;
}

GotoRequest installGoto(const asm_planner::PlanStep& step)
{
  GotoRequest r;
  r.waypoints = step.install_path;
  return r;
}

AlignRequest stepAlign(const asm_planner::PlanStep& step, int min_visible)
{
  AlignRequest r;
  r.markers = step.align_markers;
  r.min_visible = min_visible;
  return r;
}

ManipulateRequest stepGrasp(const asm_planner::PlanStep& step)
{
  ManipulateRequest r;
  r.action = ManipulateAction::GRASP;
  r.component = step.component;
  r.approach = step.approach;
  return r;
}

ManipulateRequest stepPlace(const asm_planner::PlanStep& step)
{
  ManipulateRequest r;
  r.action = ManipulateAction::PLACE;
  r.component = step.component;
  r.approach = step.approach;
  r.pose = step.install_pose;
  r.connections = step.connections;
  return r;
}

BraceRequest stepBrace(const asm_planner::PlanStep& step)
{
  BraceRequest r;
  r.component = step.brace.needed ? step.brace.component : -1;
  return r;
}

RepositionRequest stepReposition(const asm_planner::PlanStep& step)
{
  RepositionRequest r;
  if (step.reposition.needed)
  {
    r.dx = step.reposition.dx;
    r.dy = step.reposition.dy;
  }
  return r;
}
}  // namespace asm_sim
