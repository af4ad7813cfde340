#include "asm_planner/plan.h"

#include <cstdio>
#include <sstream>

#include <yaml-cpp/yaml.h>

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

void emitPose(YAML::Emitter& y, const Pose2D& p)
{
  y << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << p.x << YAML::Key << "y"
    << YAML::Value << p.y << YAML::Key << "yaw" << YAML::Value << p.yaw << YAML::EndMap;
}

void emitIds(YAML::Emitter& y, const std::vector<int>& comps, const AssemblyModel& model)
{
  y << YAML::Flow << YAML::BeginSeq;
  for (int c : comps)
    y << model.component(c).id;
  y << YAML::EndSeq;
}
}  // namespace

std::string planToText(const Plan& plan, const AssemblyModel& model)
{
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "plan for '%s': %zu steps, cost %.3f (%s graph, %s, %s costs, seed %u)\n",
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

std::string planToYaml(const Plan& plan, const AssemblyModel& model)
{
  YAML::Emitter y;
  y.SetDoublePrecision(9);
  y << YAML::BeginMap;
  y << YAML::Key << "goal" << YAML::Value << plan.goal_name;
  y << YAML::Key << "graph" << YAML::Value << plan.graph;
  y << YAML::Key << "search" << YAML::Value << plan.search;
  y << YAML::Key << "cost_model" << YAML::Value << plan.cost_model;
  y << YAML::Key << "seed" << YAML::Value << plan.seed;
  y << YAML::Key << "cost" << YAML::Value << plan.cost;
  y << YAML::Key << "initial" << YAML::Value;
  emitIds(y, plan.initial, model);
  y << YAML::Key << "steps" << YAML::Value << YAML::BeginSeq;
  for (const PlanStep& s : plan.steps)
  {
    y << YAML::BeginMap;
    y << YAML::Key << "component" << YAML::Value << s.component_id;
    y << YAML::Key << "kind" << YAML::Value
      << (model.component(s.component).kind == ComponentKind::NODE ? "node" : "beam");
    y << YAML::Key << "source" << YAML::Value;
    emitIds(y, s.source, model);
    y << YAML::Key << "target" << YAML::Value;
    emitIds(y, s.target, model);
    y << YAML::Key << "approach" << YAML::Value << s.approach;
    y << YAML::Key << "robot_from" << YAML::Value;
    emitPose(y, s.robot_from);
    y << YAML::Key << "storage" << YAML::Value;
    emitPose(y, s.storage);
    y << YAML::Key << "approach_pose" << YAML::Value;
    emitPose(y, s.approach_pose);
    y << YAML::Key << "cost" << YAML::Value << s.cost;
    y << YAML::Key << "sub_costs" << YAML::Value << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "drive_to_storage" << YAML::Value << s.drive_to_storage;
    y << YAML::Key << "drive_to_install" << YAML::Value << s.drive_to_install;
    y << YAML::Key << "manipulation" << YAML::Value << s.manipulation << YAML::EndMap;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace asm_planner
