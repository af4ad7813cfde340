#include "asm_planner/plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace asm_planner
{
namespace
{
std::string idList(const std::vector<int>& comps, const AssemblyModel& model)
{
  std::string out;
  for (int c : comps)
    out += (out.empty() ? "" : " ") + model.component(c).id;
  return out.empty() ? "(empty)" : out;
}

}  // namespace

std::string planToText(const Plan& plan, const AssemblyModel& model)
{
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "plan for '%s': %zu steps, cost %.3f (%s graph, %s, %s costs, seed %u)\n",
                plan.goal_name.c_str(), plan.steps.size(), plan.cost, plan.graph.c_str(),
                plan.search.c_str(), plan.cost_model.c_str(), plan.seed);
  out << buf;
  if (!plan.initial.empty())
    out << "  from installed: " << idList(plan.initial, model) << "\n";
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
  {
    const PlanStep& s = plan.steps[i];
    std::snprintf(buf, sizeof(buf),
                  "  %3zu. %-10s %-4s approach %d at (%6.2f, %6.2f, %5.2f)  cost %7.3f "
                  "[storage %.2f + install %.2f + manip %.2f]\n",
                  i + 1, s.component_id.c_str(),
                  model.component(s.component).kind == ComponentKind::NODE ? "node" : "beam",
                  s.approach, s.approach_pose.x, s.approach_pose.y, s.approach_pose.yaw, s.cost,
                  s.drive_to_storage, s.drive_to_install, s.manipulation);
    out << buf;
  }
  return out.str();
}

void fillStepParameters(PlanStep& step, const AssemblyModel& model)
{
  const Component& comp = model.component(step.component);
  step.component_id = comp.id;
  step.storage = comp.storage;
  if (step.approach >= 0 && step.approach < model.approachCount())
    step.approach_pose = comp.approaches[step.approach];
  step.connections.clear();
  step.align_markers.clear();
  for (int m = 0; m < MARKERS_PER_COMPONENT; ++m)
    step.align_markers.push_back(comp.index * MARKERS_PER_COMPONENT + m);
  for (int nb : model.neighbours(step.component))
  {
    if (!std::binary_search(step.source.begin(), step.source.end(), nb))
      continue;
    step.connections.push_back(model.component(nb).id);
    for (int m = 0; m < MARKERS_PER_COMPONENT; ++m)
      step.align_markers.push_back(nb * MARKERS_PER_COMPONENT + m);
  }
  // World -> structure frame.
  const Pose2D& pl = model.goal().placement;
  const double c = std::cos(pl.yaw), s = std::sin(pl.yaw);
  const double dx = comp.center[0] - pl.x, dy = comp.center[1] - pl.y;
  step.install_pose = {{c * dx + s * dy, -s * dx + c * dy, comp.center[2],
                        std::remainder(comp.yaw - pl.yaw, 2.0 * M_PI)}};
}

}  // namespace asm_planner
