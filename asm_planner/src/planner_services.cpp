/// @file planner_services.cpp
/// planner_node's service handlers: request -> core call -> response (plan, repair, replan,
/// graph_stats).
#include <algorithm>
#include <cmath>

#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/recovery.h"
#include "planner_node.h"

namespace asm_planner
{
namespace node
{
bool PlannerNode::onPlan(asm_msgs::PlanAssembly::Request& req,
                         asm_msgs::PlanAssembly::Response& res)
{
  return serve(
      "plan", res,
      [&]() -> Outcome
      {
        if (!oneOf(req.graph, {"", "base", "extended"}))
          return invalid("graph must be \"\", base or extended, not '" + req.graph + "'");
        if (!oneOf(req.search, {"", "lazy", "eager"}))
          return invalid("search must be \"\", lazy or eager, not '" + req.search + "'");
        if (!oneOf(req.cost_model, {"", "proxy", "motion"}))
          return invalid("cost_model must be \"\", proxy or motion, not '" + req.cost_model + "'");
        if (!oneOf(req.internal_rule, {"", "unreachable", "closed_cell", "none"}))
          return invalid("internal_rule must be \"\", unreachable, closed_cell or none, not '" +
                         req.internal_rule + "'");
        const Outcome limit = checkTimeLimit(req.time_limit);
        if (!limit.ok())
          return limit;
        if (!req.goal_file.empty() && !req.goal_yaml.empty())
          return invalid("give goal_file or goal_yaml, not both");
        const std::string cost = req.cost_model.empty() ? cost_model_ : req.cost_model;
        const std::string rule = req.internal_rule.empty() ? internal_rule_ : req.internal_rule;
        std::shared_ptr<GoalSession> s;
        if (req.goal_file.empty() && req.goal_yaml.empty())
        {
          if (goal_file_.empty())
            return Outcome::failure(StatusCode::INVALID_GOAL,
                                    "no goal: give goal_file or goal_yaml, or set ~goal_file");
          const Outcome o = openGoal(goal_file_, "", cost, rule, s, res.goal_errors);
          if (!o.ok())
            return o;
        }
        else
        {
          const Outcome o = openGoal(req.goal_file, req.goal_yaml, cost, rule, s, res.goal_errors);
          if (!o.ok())
            return o;
        }
        SearchOptions options = searchOptions(s->goal, req.graph, req.search);
        options.time_limit = req.time_limit;
        if (!req.plan_file.empty())
          return registerPlanFile(req.plan_file, s, options, res);
        const uint64_t computed = s->computed(), reused = s->reused();
        AssemblyPlanner planner(*s->graph, s->costs(), s->optimistic());
        planner.setup(options);
        const PlanResult r = planner.solve();
        if (!r.outcome.ok())
          return r.outcome;
        res.plan.statistics = toStatisticsMsg(r.stats);
        res.plan.statistics.edges_evaluated =
            s->motion ? s->computed() - computed : r.stats.edges_evaluated;
        res.plan.statistics.edges_reused = s->reused() - reused;
        const Outcome issued = issue(r.plan, s, options, "", res.plan);
        if (!issued.ok())
          res.plan = asm_msgs::AssemblyPlan();
        return issued;
      });
}

Outcome PlannerNode::registerPlanFile(const std::string& path,
                                      const std::shared_ptr<GoalSession>& s,
                                      const SearchOptions& options,
                                      asm_msgs::PlanAssembly::Response& res)
{
  Plan plan;
  Outcome o = readPlanYaml(path, *s->model, plan);
  if (!o.ok())
    return o;
  auto refuse = [&](const std::string& why) { return invalid("plan_file " + path + ": " + why); };
  if (!plan.initial.empty())
    return refuse("it does not start from the empty structure");
  if (plan.cost_model != s->costs().name())
    return refuse("it was planned with the " + plan.cost_model + " cost model, the node uses " +
                  s->costs().name());
  o = validatePlan(*s->graph, plan);
  if (!o.ok())
    return refuse(o.message);
  if (s->motion)
  {
    o = validatePlanPaths(*s->model, plan);
    if (!o.ok())
      return refuse(o.message);
  }
  // The search's evaluations, so that repairs and re-plans know what the search knew.
  o = loadPlanEvaluations(plan, path, s->motion.get());
  if (!o.ok())
    return o;
  const std::string loaded = o.message.empty() ? "" : "; " + o.message;
  res.plan.statistics = asm_msgs::PlanStatistics();
  const Outcome issued = issue(plan, s, options, "", res.plan);
  if (!issued.ok())
  {
    res.plan = asm_msgs::AssemblyPlan();
    return issued;
  }
  return Outcome::success("registered the plan file " + path + loaded + " -> " + issued.message);
}

bool PlannerNode::onRepair(asm_msgs::RepairStep::Request& req, asm_msgs::RepairStep::Response& res)
{
  return serve(
      "repair", res,
      [&]() -> Outcome
      {
        if (req.plan_id.empty())
          return Outcome::failure(StatusCode::UNKNOWN_PLAN,
                                  "repair needs the plan_id of the plan that failed");
        Outcome error;
        const IssuedPlan* issued = findPlan(req.plan_id, error);
        if (!issued)
          return error;
        const int steps = static_cast<int>(issued->plan.steps.size());
        if (req.step < 0 || req.step >= steps)
          return invalid("step " + std::to_string(req.step) + " is out of range: plan " +
                         req.plan_id + " has steps 0.." + std::to_string(steps - 1));
        const asm_msgs::FailureReport& f = req.failure;
        // The executive's behaviour names (the crane's too: a step's BraceStructure or
        // RepositionStructure can fail and be repaired like its drives).
        if (!oneOf(f.behaviour, {"", "Goto", "Align", "Manipulate", "Brace", "Reposition",
                                 "ReturnComponent", "ReleaseBrace"}))
          return invalid(
              "failure.behaviour must be \"\", Goto, Align, Manipulate, Brace, "
              "Reposition, ReturnComponent or ReleaseBrace, not '" +
              f.behaviour + "'");
        const std::shared_ptr<GoalSession> s = issued->session;
        FailureReport report;
        report.step = req.step;
        report.subtask = f.subtask;
        report.behaviour = f.behaviour;
        report.failure = f.failure;
        report.has_robot_pose = f.robot_pose_known;
        report.carrying = f.carrying;
        report.progress = f.progress;
        report.structure_offset = StructureOffset{f.structure_offset.x, f.structure_offset.y};
        std::string why;
        if (f.robot_pose_known && !fromPoseMsg(f.robot_pose, report.robot_pose, why))
          return invalid("failure.robot_pose: " + why);
        if (!fromObstacleMsgs(f.obstacles, s->observedObstacles().size(), report.obstacles, why))
          return invalid("failure.obstacles: " + why);
        const std::string parent = req.plan_id;
        const SearchOptions options = issued->options;
        RecoveryPlanner recovery(*s->graph, s->costs(), s->optimistic(), options);
        const RepairResult r = recovery.repair(issued->plan, report);
        if (r.outcome.code != StatusCode::INVALID_REQUEST && !s->motion)
          s->observed.insert(s->observed.end(), report.obstacles.begin(), report.obstacles.end());
        if (!r.outcome.ok())
          return r.outcome;
        res.plan.statistics.edges_evaluated = r.stats.edges_evaluated;
        res.plan.statistics.edges_reused = r.stats.edges_reused;
        res.plan.statistics.iterations = 1;
        res.plan.statistics.planning_time = r.stats.seconds;
        const Outcome out = issue(r.plan, s, options, parent, res.plan);
        if (!out.ok())
        {
          res.plan = asm_msgs::AssemblyPlan();
          return out;
        }
        return Outcome::success(r.outcome.message + " -> " + out.message);
      });
}

bool PlannerNode::onReplan(asm_msgs::Replan::Request& req, asm_msgs::Replan::Response& res)
{
  return serve(
      "replan", res,
      [&]() -> Outcome
      {
        const Outcome limit = checkTimeLimit(req.time_limit);
        if (!limit.ok())
          return limit;
        Outcome error;
        const std::shared_ptr<GoalSession> s = findSession(req.plan_id, error);
        if (!s)
          return error;
        const IssuedPlan* parent = findPlan(req.plan_id, error);
        const AssemblyModel& model = *s->model;
        ReplanRequest r;
        std::string why;
        if (!idsToIndices(req.installed, model, "installed", r.installed, why) ||
            !idToIndex(req.carried, model, "carried", r.carried, why) ||
            !idToIndex(req.braced, model, "braced", r.braced, why) ||
            !fromImpassableMsgs(req.impassable, model, r.impassable, why))
          return invalid(why);
        r.has_robot_pose = req.robot_pose_known;
        if (req.robot_pose_known && !fromPoseMsg(req.robot_pose, r.robot_pose, why))
          return invalid("robot_pose: " + why);
        if (!fromObstacleMsgs(req.obstacles, s->observedObstacles().size(), r.obstacles, why))
          return invalid("obstacles: " + why);
        for (std::size_t i = 0; i < req.retrace.size(); ++i)
        {
          Pose2D p;
          if (!fromPoseMsg(req.retrace[i], p, why))
            return invalid("retrace[" + std::to_string(i) + "]: " + why);
          r.retrace.push_back(p);
        }
        r.retrace_approach = req.retrace_approach;
        r.structure_offset = StructureOffset{req.structure_offset.x, req.structure_offset.y};
        r.setup_only = req.setup_only;
        SearchOptions options = parent ? parent->options : searchOptions(s->goal, "", "");
        options.time_limit = req.time_limit;
        options.max_evaluations = replan_max_evaluations_;
        options.dead_ends = replan_dead_ends_;
        if (!options.anytime)
          options.escalate_after = replan_escalate_after_;
        if (options.graph == GraphKind::EXTENDED)
          options.base_fallback_after = replan_base_fallback_after_;
        RecoveryPlanner recovery(*s->graph, s->costs(), s->optimistic(), options);
        // The lattice past observed obstacles first; then, if the node allows it, anywhere.
        const double lattice_limit = replan_lattice_time_limit_ > 0
                                         ? std::min(replan_lattice_time_limit_, req.time_limit)
                                         : req.time_limit;
        LatticeFallback* near = s->replanFallback(false);
        LatticeFallback* any = s->replanFallback(true);
        for (LatticeFallback* f : {near, any})
          if (f)
            recovery.addReplanFallback(ReplanFallback{f->costs.get(), f->bound.get(), lattice_limit,
                                                      replan_lattice_max_evaluations_, f->name});
        // The fallbacks' work, counted with the main evaluator's.
        auto lattice_work = [&](bool reused)
        {
          uint64_t n = 0;
          for (LatticeFallback* f : {near, any})
            if (f)
              n += reused ? f->costs->reusedEvaluations() : f->costs->computedEvaluations();
          return n;
        };
        const uint64_t computed = s->computed(), reused = s->reused();
        const uint64_t lattice_computed = lattice_work(false);
        const uint64_t lattice_reused = lattice_work(true);
        const ReplanResult result = recovery.replan(r);
        for (const SetupTask& t : result.safe_setup)
          res.safe_setup.push_back(toSetupTaskMsg(t));
        if (result.outcome.code != StatusCode::INVALID_REQUEST && !s->motion)
          s->observed.insert(s->observed.end(), r.obstacles.begin(), r.obstacles.end());
        // The work is reported also when no plan was found: the executive logs it with the
        // outcome (how far a TIMEOUT's search got).
        res.plan.statistics = toStatisticsMsg(result.search);
        res.plan.statistics.edges_evaluated =
            s->motion ? s->computed() - computed : result.search.edges_evaluated;
        res.plan.statistics.edges_reused = s->reused() - reused;
        res.plan.statistics.edges_evaluated += lattice_work(false) - lattice_computed;
        res.plan.statistics.edges_reused += lattice_work(true) - lattice_reused;
        res.plan.statistics.planning_time = result.stats.seconds;
        if (!result.outcome.ok() || r.setup_only)
          return result.outcome;  // setup_only: safe_setup is the answer, no plan is issued
        const std::string parent_name = parent ? (req.plan_id.empty() ? latest_ : req.plan_id) : "";
        const Outcome out = issue(result.plan, s, options, parent_name, res.plan);
        if (!out.ok())
        {
          res.plan = asm_msgs::AssemblyPlan();
          return out;
        }
        return Outcome::success(result.outcome.message + " -> " + out.message);
      });
}

bool PlannerNode::onGraphStats(asm_msgs::GetGraphStats::Request& req,
                               asm_msgs::GetGraphStats::Response& res)
{
  return serve("graph_stats", res,
               [&]() -> Outcome
               {
                 Outcome error;
                 const std::shared_ptr<GoalSession> s = findSession(req.plan_id, error);
                 if (!s)
                   return error;
                 res.goal_name = s->goal.name;
                 res.cost_model = s->cost_model;
                 for (int i = 0; i < s->model->size(); ++i)
                   res.components.push_back(toComponentMsg(*s->model, i));
                 res.edges_evaluated = s->computed();
                 res.edges_reused = s->reused();
                 res.cache_size = s->motion ? s->motion->cacheSize() : 0;
                 for (const std::string& id : order_)
                   if (plans_.at(id).session == s)
                     res.plan_ids.push_back(id);
                 if (!req.count)
                   return Outcome::success("goal '" + s->goal.name + "': " +
                                           std::to_string(s->model->size()) + " components");
                 if (!s->counted)
                 {
                   s->count_outcome =
                       countGraph(*s->graph, s->counts, static_cast<uint64_t>(count_max_states_));
                   s->counted = true;
                 }
                 if (!s->count_outcome.ok())
                   return s->count_outcome;
                 res.counts = toCountsMsg(s->counts);
                 return Outcome::success("goal '" + s->goal.name +
                                         "': " + std::to_string(s->counts.vertices) +
                                         " vertices, " + std::to_string(s->counts.edges) +
                                         " edges, " + formatCount(s->counts.traces) + " traces");
               });
}

}  // namespace node
}  // namespace asm_planner
