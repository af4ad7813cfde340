// Plan files: planToYaml writes every parameter the executive needs; readPlanYaml reads them
// back strictly (repair and re-plan take a plan file from the user).
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "asm_planner/plan.h"

namespace asm_planner
{
namespace
{
void emitPose(YAML::Emitter& y, const Pose2D& p)
{
  y << YAML::Flow << YAML::BeginSeq << p.x << p.y << p.yaw << YAML::EndSeq;
}

void emitPath(YAML::Emitter& y, const std::vector<Pose2D>& path)
{
  y << YAML::BeginSeq;
  for (const Pose2D& p : path)
    emitPose(y, p);
  y << YAML::EndSeq;
}

void emitIds(YAML::Emitter& y, const std::vector<int>& comps, const AssemblyModel& model)
{
  y << YAML::Flow << YAML::BeginSeq;
  for (int c : comps)
    y << model.component(c).id;
  y << YAML::EndSeq;
}

void emitCrane(YAML::Emitter& y, const CraneStep& c, const AssemblyModel& model, bool offset)
{
  y << YAML::Flow << YAML::BeginMap << YAML::Key << "needed" << YAML::Value << c.needed;
  if (c.needed)
  {
    y << YAML::Key << "component" << YAML::Value
      << (c.component >= 0 && c.component < model.size() ? model.component(c.component).id : "");
    y << YAML::Key << "hook" << YAML::Value;
    emitPose(y, c.hook);
    if (offset)
      y << YAML::Key << "offset" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.dx << c.dy
        << YAML::EndSeq;
  }
  y << YAML::EndMap;
}

/// Thrown by the reader's helpers; caught in readPlanYaml.
struct PlanError
{
  std::string field;
  std::string problem;
  YAML::Mark mark;
};

YAML::Node need(const YAML::Node& map, const std::string& key, const std::string& path)
{
  if (!map.IsMap())
    throw PlanError{path, "must be a mapping", map.Mark()};
  const YAML::Node v = map[key];
  if (!v)
    throw PlanError{path + "." + key, "missing", map.Mark()};
  return v;
}

double number(const YAML::Node& n, const std::string& path)
{
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    throw PlanError{path, "must be a finite number", n.Mark()};
  return v;
}

int integer(const YAML::Node& n, const std::string& path)
{
  long v = 0;
  if (!n.IsScalar() || !YAML::convert<long>::decode(n, v))
    throw PlanError{path, "must be an integer", n.Mark()};
  return static_cast<int>(v);
}

int component(const YAML::Node& n, const std::string& path, const AssemblyModel& model)
{
  if (!n.IsScalar())
    throw PlanError{path, "must be a component id", n.Mark()};
  const int c = model.indexOf(n.Scalar());
  if (c < 0)
    throw PlanError{path, "unknown component '" + n.Scalar() + "'", n.Mark()};
  return c;
}

Pose2D pose(const YAML::Node& n, const std::string& path)
{
  if (!n.IsSequence() || n.size() != 3)
    throw PlanError{path, "must be [x, y, yaw]", n.Mark()};
  return Pose2D{number(n[0], path + "[0]"), number(n[1], path + "[1]"), number(n[2], path + "[2]")};
}

std::vector<int> ids(const YAML::Node& n, const std::string& path, const AssemblyModel& model)
{
  if (!n.IsSequence())
    throw PlanError{path, "must be a list of component ids", n.Mark()};
  std::vector<int> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(component(n[i], path + "[" + std::to_string(i) + "]", model));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Pose2D> path(const YAML::Node& n, const std::string& field)
{
  if (!n.IsSequence())
    throw PlanError{field, "must be a list of [x, y, yaw] waypoints", n.Mark()};
  std::vector<Pose2D> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(pose(n[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

CraneStep crane(const YAML::Node& n, const std::string& field, const AssemblyModel& model)
{
  CraneStep c;
  const YAML::Node needed = need(n, "needed", field);
  if (!needed.IsScalar() || !YAML::convert<bool>::decode(needed, c.needed))
    throw PlanError{field + ".needed", "must be true or false", needed.Mark()};
  if (!c.needed)
    return c;
  c.component = component(need(n, "component", field), field + ".component", model);
  c.hook = pose(need(n, "hook", field), field + ".hook");
  if (n["offset"])
  {
    const YAML::Node o = n["offset"];
    if (!o.IsSequence() || o.size() != 2)
      throw PlanError{field + ".offset", "must be [dx, dy]", o.Mark()};
    c.dx = number(o[0], field + ".offset[0]");
    c.dy = number(o[1], field + ".offset[1]");
  }
  return c;
}
}  // namespace

std::string planToYaml(const Plan& plan, const AssemblyModel& model)
{
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::BeginMap;
  y << YAML::Key << "goal" << YAML::Value << plan.goal_name;
  y << YAML::Key << "graph" << YAML::Value << plan.graph;
  y << YAML::Key << "search" << YAML::Value << plan.search;
  y << YAML::Key << "cost_model" << YAML::Value << plan.cost_model;
  y << YAML::Key << "seed" << YAML::Value << plan.seed;
  y << YAML::Key << "cost" << YAML::Value << plan.cost;
  if (!plan.evaluations.empty())
    y << YAML::Key << "evaluations" << YAML::Value << plan.evaluations;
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
    y << YAML::Key << "cost" << YAML::Value << s.cost;
    y << YAML::Key << "sub_costs" << YAML::Value << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "drive_to_storage" << YAML::Value << s.drive_to_storage;
    y << YAML::Key << "drive_to_install" << YAML::Value << s.drive_to_install;
    y << YAML::Key << "manipulation" << YAML::Value << s.manipulation;
    y << YAML::Key << "clearance" << YAML::Value << s.clearance << YAML::EndMap;
    y << YAML::Key << "robot_from" << YAML::Value;
    emitPose(y, s.robot_from);
    y << YAML::Key << "from_position" << YAML::Value << s.from_position;
    // RetrieveComponent: Goto the pick pose, Align on the component's markers, grasp it.
    y << YAML::Key << "retrieve" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "goto" << YAML::Value;
    emitPath(y, s.retrieve_path);
    y << YAML::Key << "align" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int m = 0; m < MARKERS_PER_COMPONENT && m < static_cast<int>(s.align_markers.size()); ++m)
      y << s.align_markers[m];
    y << YAML::EndSeq;
    y << YAML::Key << "grasp" << YAML::Value;
    emitPose(y, s.storage);
    y << YAML::EndMap;
    y << YAML::Key << "brace" << YAML::Value;
    emitCrane(y, s.brace, model, false);
    y << YAML::Key << "reposition" << YAML::Value;
    emitCrane(y, s.reposition, model, true);
    // InstallComponent: Goto the approach pose carrying it, Align, Manipulate into place.
    y << YAML::Key << "install" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "approach" << YAML::Value << s.approach;
    y << YAML::Key << "approach_pose" << YAML::Value;
    emitPose(y, s.approach_pose);
    y << YAML::Key << "goto" << YAML::Value;
    emitPath(y, s.install_path);
    y << YAML::Key << "align" << YAML::Value << YAML::Flow << s.align_markers;
    y << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginSeq << s.install_pose[0]
      << s.install_pose[1] << s.install_pose[2] << s.install_pose[3] << YAML::EndSeq;
    y << YAML::Key << "connections" << YAML::Value << YAML::Flow << s.connections;
    y << YAML::EndMap;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

Outcome readPlanYaml(const std::string& file, const AssemblyModel& model, Plan& plan)
{
  auto fail = [&](const std::string& field, const std::string& problem, const YAML::Mark& mark)
  {
    std::string where = file;
    if (mark.line >= 0)
      where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    return Outcome::failure(StatusCode::INVALID_REQUEST,
                            where + ": " + (field.empty() ? "" : field + ": ") + problem);
  };
  std::ifstream in(file);
  if (!in)
    return Outcome::failure(StatusCode::INVALID_REQUEST, file + ": cannot read the plan file");
  std::stringstream text;
  text << in.rdbuf();
  plan = Plan();
  try
  {
    const YAML::Node root = YAML::Load(text.str());
    if (!root.IsMap())
      return fail("", "a plan file must be a mapping", root.Mark());
    auto scalar = [&](const char* key)
    {
      const YAML::Node n = need(root, key, "");
      if (!n.IsScalar())
        throw PlanError{key, "must be a scalar", n.Mark()};
      return n.Scalar();
    };
    plan.goal_name = scalar("goal");
    plan.graph = scalar("graph");
    plan.search = scalar("search");
    plan.cost_model = scalar("cost_model");
    plan.seed = static_cast<unsigned>(integer(need(root, "seed", ""), "seed"));
    plan.cost = number(need(root, "cost", ""), "cost");
    if (root["evaluations"])
      plan.evaluations = scalar("evaluations");
    plan.initial = ids(need(root, "initial", ""), "initial", model);
    const YAML::Node steps = need(root, "steps", "");
    if (!steps.IsSequence())
      return fail("steps", "must be a list", steps.Mark());
    for (std::size_t i = 0; i < steps.size(); ++i)
    {
      const std::string f = "steps[" + std::to_string(i) + "]";
      const YAML::Node st = steps[i];
      PlanStep s;
      s.component = component(need(st, "component", f), f + ".component", model);
      s.source = ids(need(st, "source", f), f + ".source", model);
      s.target = ids(need(st, "target", f), f + ".target", model);
      s.cost = number(need(st, "cost", f), f + ".cost");
      const YAML::Node sub = need(st, "sub_costs", f);
      s.drive_to_storage = number(need(sub, "drive_to_storage", f + ".sub_costs"),
                                  f + ".sub_costs.drive_to_storage");
      s.drive_to_install = number(need(sub, "drive_to_install", f + ".sub_costs"),
                                  f + ".sub_costs.drive_to_install");
      s.manipulation =
          number(need(sub, "manipulation", f + ".sub_costs"), f + ".sub_costs.manipulation");
      s.clearance = number(need(sub, "clearance", f + ".sub_costs"), f + ".sub_costs.clearance");
      s.robot_from = pose(need(st, "robot_from", f), f + ".robot_from");
      s.from_position = integer(need(st, "from_position", f), f + ".from_position");
      if (s.from_position < -1 || s.from_position >= model.size() * model.approachCount())
        throw PlanError{f + ".from_position", "out of range", st["from_position"].Mark()};
      const YAML::Node retrieve = need(st, "retrieve", f);
      s.retrieve_path = path(need(retrieve, "goto", f + ".retrieve"), f + ".retrieve.goto");
      s.brace = crane(need(st, "brace", f), f + ".brace", model);
      s.reposition = crane(need(st, "reposition", f), f + ".reposition", model);
      const YAML::Node install = need(st, "install", f);
      s.approach = integer(need(install, "approach", f + ".install"), f + ".install.approach");
      if (s.approach < 0 || s.approach >= model.approachCount())
        throw PlanError{f + ".install.approach", "out of range", install["approach"].Mark()};
      s.install_path = path(need(install, "goto", f + ".install"), f + ".install.goto");
      fillStepParameters(s, model);
      plan.steps.push_back(s);
    }
  }
  catch (const PlanError& e)
  {
    return fail(e.field, e.problem, e.mark);
  }
  catch (const YAML::Exception& e)
  {
    return fail("", "not a YAML plan file: " + e.msg, e.mark);
  }
  return Outcome::success();
}

}  // namespace asm_planner
