#include "planner_session.h"

#include "asm_planner/goal_parser.h"

namespace asm_planner
{
namespace node
{
Outcome readGoal(const std::string& file, const std::string& yaml, const GoalOverrides& overrides,
                 const std::string& internal_rule, GoalSpec& goal, std::vector<std::string>& errors)
{
  const GoalParseResult parsed =
      file.empty() ? parseGoalString(yaml, "goal_yaml") : parseGoalFile(file);
  for (const GoalError& e : parsed.errors)
    errors.push_back(e.str());
  if (!parsed.outcome.ok())
  {
    const std::string first = errors.empty() ? parsed.outcome.message : errors.front();
    const std::string more =
        errors.size() > 1 ? " (and " + std::to_string(errors.size() - 1) + " more)" : "";
    return Outcome::failure(StatusCode::INVALID_GOAL, first + more);
  }
  goal = parsed.goal;
  if (overrides.seed >= 0)
    goal.planner.seed = static_cast<unsigned>(overrides.seed);
  if (!internal_rule.empty())
    goal.planner.internal_rule = internal_rule;
  auto w = overrides.weights.find("manipulation_cost");
  if (w != overrides.weights.end())
    goal.planner.manipulation_cost = w->second;
  return Outcome::success("goal '" + goal.name + "'");
}

std::string sessionKey(const GoalSpec& goal, const std::string& cost_model)
{
  // Graph, search mode and time limit belong to each search, not to the session.
  GoalSpec canonical = goal;
  canonical.planner.graph = "extended";
  canonical.planner.search = "lazy";
  canonical.planner.time_limit = 1.0;
  return goalToYaml(canonical) + "# cost_model: " + cost_model + "\n";
}

std::shared_ptr<GoalSession> makeSession(const GoalSpec& goal, const std::string& cost_model,
                                         const GoalOverrides& overrides)
{
  auto s = std::make_shared<GoalSession>();
  s->key = sessionKey(goal, cost_model);
  s->cost_model = cost_model;
  s->goal = goal;
  s->model = std::make_unique<AssemblyModel>(s->goal);
  s->graph = std::make_unique<AssemblyGraph>(*s->model,
                                             internalRuleFromName(s->goal.planner.internal_rule));
  s->proxy = std::make_unique<GeometricProxyCost>(*s->model);
  if (cost_model == "motion")
  {
    MotionCostOptions mo = motionCostOptions(s->goal);
    auto weight = [&](const char* name, double& value)
    {
      auto it = overrides.weights.find(name);
      if (it != overrides.weights.end())
        value = it->second;
    };
    weight("clearance_soft", mo.clearance_soft);
    weight("clearance_weight", mo.clearance_weight);
    weight("brace_cost", mo.brace_cost);
    weight("reposition_cost", mo.reposition_cost);
    weight("misalignment", mo.misalignment);
    mo.drive.drive_margin = overrides.drive_margin;
    mo.drive.fixed_clearance = overrides.fixed_clearance;
    mo.drive.lattice_states = overrides.lattice_states;
    mo.drive.return_lattice_states = overrides.return_lattice_states;
    s->replan_lattice_states = overrides.replan_lattice_states;
    s->replan_lattice_anywhere = overrides.replan_lattice_anywhere;
    s->motion = std::make_unique<MotionEdgeEvaluator>(*s->model, mo);
    s->motion_bound = std::make_unique<MotionBoundCost>(*s->motion);
  }
  return s;
}

LatticeFallback* GoalSession::replanFallback(bool anywhere)
{
  if (!motion || replan_lattice_states == 0 || motion->options().drive.lattice_states != 0 ||
      (anywhere && !replan_lattice_anywhere))
    return nullptr;
  std::unique_ptr<LatticeFallback>& f = anywhere ? lattice_any : lattice_near;
  if (!f)
    f = std::make_unique<LatticeFallback>(*model, motion->options(), replan_lattice_states,
                                          anywhere);
  // Observed obstacles are only ever added, in the same order: the ones `f` lacks are the last
  // ones `motion` has.
  const std::vector<ObstacleSpec> known = motion->observedObstacles();
  for (std::size_t k = f->costs->observedObstacles().size(); k < known.size(); ++k)
    f->costs->addObstacle(known[k]);
  return f.get();
}

}  // namespace node
}  // namespace asm_planner
