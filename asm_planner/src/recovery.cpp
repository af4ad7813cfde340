#include "asm_planner/recovery.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "asm_planner/plan_validator.h"
#include "drive_internal.h"

namespace asm_planner
{
namespace
{
using Clock = std::chrono::steady_clock;

bool finitePose(const Pose2D& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

bool samePath(const std::vector<Pose2D>& a, const std::vector<Pose2D>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i].x - b[i].x) > 1e-6 || std::abs(a[i].y - b[i].y) > 1e-6)
      return false;
  return true;
}

/// The crane keeps its last brace until the next one, and a RepositionStructure moves the
/// structure it holds. A re-plan starts with the crane free (the setup released the brace), so a
/// reposition before the plan's first brace would have nothing to move: that step braces first,
/// at an installed end node of the closing beam (its cost, the evaluator's brace_cost, is not
/// added to the step's).
void braceBeforeFirstReposition(const AssemblyModel& model, Plan& plan)
{
  const Rect& workspace = model.goal().crane.workspace;
  for (PlanStep& step : plan.steps)
  {
    if (step.brace.needed)
      return;
    if (!step.reposition.needed)
      continue;
    for (int node : model.neighbours(step.reposition.component))
    {
      const Component& c = model.component(node);
      const Pose2D hook{c.center[0], c.center[1], c.yaw};
      const bool in_reach = hook.x >= workspace.min[0] && hook.x <= workspace.max[0] &&
                            hook.y >= workspace.min[1] && hook.y <= workspace.max[1];
      if (in_reach && std::binary_search(step.source.begin(), step.source.end(), node))
      {
        step.brace.needed = true;
        step.brace.component = node;
        step.brace.hook = hook;
        return;
      }
    }
    return;
  }
}

std::vector<Word> stateOf(const std::vector<int>& comps, int words)
{
  std::vector<Word> s(words, 0);
  for (int c : comps)
    setBit(s.data(), c);
  return s;
}

/// Counts the evaluator's work between construction and finish().
class WorkMeter
{
 public:
  explicit WorkMeter(const EdgeCostModel& costs)
      : costs_(costs),
        t0_(Clock::now()),
        computed_(costs.computedEvaluations()),
        reused_(costs.reusedEvaluations())
  {
  }
  RecoveryStats finish() const
  {
    RecoveryStats s;
    s.edges_evaluated = costs_.computedEvaluations() - computed_;
    s.edges_reused = costs_.reusedEvaluations() - reused_;
    s.seconds = std::chrono::duration<double>(Clock::now() - t0_).count();
    return s;
  }

 private:
  const EdgeCostModel& costs_;
  Clock::time_point t0_;
  uint64_t computed_, reused_;
};
}  // namespace

RecoveryPlanner::RecoveryPlanner(const AssemblyGraph& graph, EdgeCostModel& costs,
                                 EdgeCostModel* optimistic, const SearchOptions& options)
    : graph_(graph), costs_(costs), optimistic_(optimistic), options_(options)
{
}

Outcome RecoveryPlanner::checkStructureOffset(const StructureOffset& offset) const
{
  const double most = graph_.model().goal().crane.max_reposition;
  if (std::isfinite(offset.dx) && std::isfinite(offset.dy) &&
      std::hypot(offset.dx, offset.dy) <= most + 1e-9)
    return Outcome::success();
  std::ostringstream s;
  s << "structure_offset (" << offset.dx << ", " << offset.dy
    << ") must be finite and at most the crane's max_reposition (" << most
    << " m) from the goal's placement";
  return Outcome::failure(StatusCode::INVALID_REQUEST, s.str());
}

Outcome RecoveryPlanner::checkObstacles(const std::vector<ObstacleSpec>& obstacles) const
{
  for (const ObstacleSpec& o : obstacles)
  {
    if (!std::isfinite(o.center[0]) || !std::isfinite(o.center[1]) || !std::isfinite(o.yaw) ||
        !(o.size[0] > 0) || !(o.size[1] > 0) || !std::isfinite(o.size[0]) ||
        !std::isfinite(o.size[1]))
      return Outcome::failure(
          StatusCode::INVALID_REQUEST,
          "observed obstacle '" + o.id + "' needs a finite centre and positive size");
  }
  return Outcome::success();
}

RepairResult RecoveryPlanner::repair(const Plan& plan, const FailureReport& failure)
{
  const WorkMeter meter(costs_);
  RepairResult result;
  const AssemblyModel& model = graph_.model();
  const int k = model.approachCount();
  auto done = [&](Outcome o)
  {
    result.outcome = std::move(o);
    result.stats = meter.finish();
    return result;
  };
  if (failure.step < 0 || failure.step >= static_cast<int>(plan.steps.size()))
    return done(
        Outcome::failure(StatusCode::INVALID_REQUEST, "step " + std::to_string(failure.step + 1) +
                                                          " is not a step of the plan (it has " +
                                                          std::to_string(plan.steps.size()) + ")"));
  static const char* SUBTASKS[] = {"RetrieveComponent", "BraceStructure", "RepositionStructure",
                                   "InstallComponent"};
  if (!failure.subtask.empty() &&
      std::find(std::begin(SUBTASKS), std::end(SUBTASKS), failure.subtask) == std::end(SUBTASKS))
    return done(Outcome::failure(StatusCode::INVALID_REQUEST,
                                 "unknown sub-task '" + failure.subtask + "'"));
  if (failure.has_robot_pose && !finitePose(failure.robot_pose))
    return done(Outcome::failure(StatusCode::INVALID_REQUEST, "robot pose must be finite"));
  if (!(failure.progress >= 0.0 && failure.progress <= 1.0))
    return done(Outcome::failure(StatusCode::INVALID_REQUEST, "progress must lie in [0, 1]"));
  const Outcome offset_ok = checkStructureOffset(failure.structure_offset);
  if (!offset_ok.ok())
    return done(offset_ok);
  const Outcome obstacles_ok = checkObstacles(failure.obstacles);
  if (!obstacles_ok.ok())
    return done(obstacles_ok);
  const Outcome plan_ok = validatePlan(graph_, plan);
  if (!plan_ok.ok())
    return done(Outcome::failure(StatusCode::INVALID_REQUEST,
                                 "the plan to repair is not valid: " + plan_ok.message));

  const PlanStep& failed = plan.steps[failure.step];
  if (failure.subtask == "InstallComponent" && failure.behaviour == "Manipulate" &&
      failure.progress >= 0.5)
    return done(Outcome::failure(StatusCode::NO_REPAIR,
                                 "InstallComponent of " + failed.component_id +
                                     " progressed too far (" +
                                     std::to_string(static_cast<int>(failure.progress * 100)) +
                                     "% of Manipulate): the connections are partly made"));
  if (failure.subtask == "BraceStructure" || failure.subtask == "RepositionStructure")
    return done(Outcome::failure(StatusCode::NO_REPAIR,
                                 failure.subtask + " of step " + std::to_string(failure.step + 1) +
                                     ": the crane's parameters follow from the structure state; "
                                     "the step has no other parameterisation"));
  for (const ObstacleSpec& o : failure.obstacles)
    costs_.addObstacle(o);

  // Past RetrieveComponent the robot holds the component: only the carrying drive remains.
  const bool carrying = failure.carrying || failure.subtask == "InstallComponent";
  const Pose2D from = failure.has_robot_pose ? failure.robot_pose : failed.robot_from;
  const std::vector<Word> source = stateOf(failed.source, graph_.words());
  std::vector<Word> target = stateOf(failed.target, graph_.words());

  double best_cost = INFINITY;
  Plan best;
  std::string reasons;
  for (int a = 0; a < k; ++a)
  {
    EdgeQuery q{source.data(), failed.component, a, failed.from_position};
    q.from_pose = &from;
    q.carrying = carrying;
    q.structure = failure.structure_offset;
    const EdgeCost e = costs_.evaluate(q);
    if (!e.feasible)
    {
      reasons += (reasons.empty() ? "" : "; ") + std::string("approach ") + std::to_string(a) +
                 ": " + e.reason;
      continue;
    }
    // The same approach and the same path would fail the same way: not a repair.
    const std::vector<Pose2D>& old_path = carrying ? failed.install_path : failed.retrieve_path;
    const std::vector<Pose2D>& new_path = carrying ? e.install_path : e.retrieve_path;
    if (a == failed.approach && failure.obstacles.empty() && samePath(old_path, new_path))
    {
      reasons += (reasons.empty() ? "" : "; ") + std::string("approach ") + std::to_string(a) +
                 ": the same parameters as the failed attempt";
      continue;
    }
    Plan candidate = plan;
    PlanStep& step = candidate.steps[failure.step];
    step.approach = a;
    step.robot_from = from;
    applyEvaluation(step, e);
    fillStepParameters(step, model);
    double cost = e.cost;
    // Everything after it must still hold with what is now known (the next step starts from
    // the new approach pose; later steps may meet the observed obstacles).
    bool later_ok = true;
    int position = failed.component * k + a;
    for (int j = failure.step + 1; j < static_cast<int>(candidate.steps.size()) && later_ok; ++j)
    {
      PlanStep& next = candidate.steps[j];
      const std::vector<Word> s = stateOf(next.source, graph_.words());
      const EdgeCost ne =
          costs_.evaluate(EdgeQuery{s.data(), next.component, next.approach, position});
      if (!ne.feasible)
      {
        later_ok = false;
        reasons += (reasons.empty() ? "" : "; ") + std::string("approach ") + std::to_string(a) +
                   ": then step " + std::to_string(j + 1) + " fails (" + ne.reason + ")";
        break;
      }
      next.from_position = position;
      next.robot_from = positionPose(model, position);
      applyEvaluation(next, ne);
      cost += ne.cost;
      position = next.component * k + next.approach;
    }
    if (later_ok && cost < best_cost)
    {
      best_cost = cost;
      best = candidate;
    }
  }
  if (!std::isfinite(best_cost))
    return done(Outcome::failure(StatusCode::NO_REPAIR, "no other parameterisation of step " +
                                                            std::to_string(failure.step + 1) +
                                                            " (" + failed.component_id +
                                                            "): " + reasons));
  best.cost = 0.0;
  for (const PlanStep& s : best.steps)
    best.cost += s.cost;
  result.plan = best;
  return done(Outcome::success("step " + std::to_string(failure.step + 1) + " (" +
                               failed.component_id + ") repaired with approach " +
                               std::to_string(best.steps[failure.step].approach)));
}

ReplanResult RecoveryPlanner::replanOn(EdgeCostModel& costs, EdgeCostModel* optimistic,
                                       double time_limit, uint64_t max_evaluations, bool dead_ends,
                                       const ReplanRequest& request)
{
  const WorkMeter meter(costs);
  ReplanResult result;
  const AssemblyModel& model = graph_.model();
  const int n = model.size();
  auto done = [&](Outcome o)
  {
    result.outcome = std::move(o);
    result.stats = meter.finish();
    return result;
  };
  std::vector<int> installed = request.installed;
  std::sort(installed.begin(), installed.end());
  for (std::size_t i = 0; i < installed.size(); ++i)
    if (installed[i] < 0 || installed[i] >= n || (i && installed[i] == installed[i - 1]))
      return done(Outcome::failure(StatusCode::INVALID_REQUEST,
                                   "installed components name a bad or repeated index"));
  std::vector<Word> s = stateOf(installed, graph_.words());
  if (!graph_.isValid(s.data()))
    return done(Outcome::failure(StatusCode::INVALID_REQUEST,
                                 "the current structure state is not a valid partial structure"));
  if (request.carried >= n || request.carried < -1)
    return done(
        Outcome::failure(StatusCode::INVALID_REQUEST, "the carried component does not exist"));
  if (request.carried >= 0 && testBit(s.data(), request.carried))
    return done(Outcome::failure(
        StatusCode::INVALID_REQUEST,
        "the carried component " + model.component(request.carried).id + " is already installed"));
  if (request.braced >= n || request.braced < -1)
    return done(
        Outcome::failure(StatusCode::INVALID_REQUEST, "the braced component does not exist"));
  if (request.has_robot_pose && !finitePose(request.robot_pose))
    return done(Outcome::failure(StatusCode::INVALID_REQUEST, "robot pose must be finite"));
  for (const Pose2D& p : request.retrace)
    if (!finitePose(p))
      return done(Outcome::failure(StatusCode::INVALID_REQUEST, "retrace: poses must be finite"));
  if (!request.retrace.empty() &&
      (request.carried < 0 || request.retrace_approach < 0 ||
       request.retrace_approach >=
           static_cast<int>(model.component(request.carried).approaches.size())))
    return done(Outcome::failure(
        StatusCode::INVALID_REQUEST,
        "retrace: needs a carried component and one of its approaches (got approach " +
            std::to_string(request.retrace_approach) + ")"));
  const Outcome offset_ok = checkStructureOffset(request.structure_offset);
  if (!offset_ok.ok())
    return done(offset_ok);
  const Outcome obstacles_ok = checkObstacles(request.obstacles);
  if (!obstacles_ok.ok())
    return done(obstacles_ok);
  for (const ObstacleSpec& o : request.obstacles)
    costs.addObstacle(o);

  Plan setup_plan;
  Pose2D robot = request.has_robot_pose ? request.robot_pose : model.goal().manipulator.start;
  if (request.carried >= 0)
  {
    const Component& c = model.component(request.carried);
    const StructureOffset& at = request.structure_offset;
    EdgeCost drive = costs.evaluateDrive(s.data(), robot, c.pick, request.carried, at);
    if (!drive.feasible && !request.retrace.empty())
    {
      EdgeCost back = costs.evaluateRetrace(s.data(), robot, request.retrace, request.carried,
                                            request.retrace_approach, at);
      const Pose2D end = back.feasible ? back.retrieve_path.back() : c.pick;
      if (back.feasible && distance(end, c.pick) > 1e-3)
      {
        // The drive began elsewhere than at the slot (a repaired step's): on from its start.
        const EdgeCost rest = costs.evaluateDrive(s.data(), end, c.pick, request.carried, at);
        back.feasible = rest.feasible;
        back.reason = "then from " + drive_detail::formatPose(end) + ": " + rest.reason;
        if (rest.feasible && !rest.retrieve_path.empty())
          back.retrieve_path.insert(back.retrieve_path.end(), rest.retrieve_path.begin() + 1,
                                    rest.retrieve_path.end());
        back.drive_to_storage += rest.drive_to_storage;
        back.cost += rest.cost;
      }
      if (back.feasible)
        drive = back;
      else
        drive.reason += "; " + back.reason;
    }
    if (!drive.feasible)
      return done(Outcome::failure(StatusCode::INFEASIBLE, "setup: ReturnComponent of " + c.id +
                                                               " to its slot: " + drive.reason));
    setup_plan.setup.push_back(
        SetupTask{"ReturnComponent", c.index, c.id, drive.retrieve_path, c.storage, drive.cost});
    robot = c.pick;
  }
  if (request.braced >= 0)
    setup_plan.setup.push_back(
        SetupTask{"ReleaseBrace", request.braced, model.component(request.braced).id, {}, {}, 0.0});
  result.safe_setup = setup_plan.setup;
  if (request.setup_only)
  {
    result.plan.setup = setup_plan.setup;
    for (const SetupTask& t : result.plan.setup)
      result.plan.cost += t.cost;
    return done(Outcome::success(std::to_string(setup_plan.setup.size()) +
                                 " setup tasks to a safe state (setup only: no search)"));
  }

  // A component with an obstacle where it is to be installed, or whose slot the base cannot
  // reach even with the storage empty, is out of every plan: say so now rather than search
  // every order of the others until the time limit.
  for (int c = 0; c < n; ++c)
  {
    if (testBit(s.data(), c))
      continue;
    const std::string blocked = costs.installBlocked(c);
    if (!blocked.empty())
      return done(Outcome::failure(
          StatusCode::INFEASIBLE, "no plan can install " + model.component(c).id + ": " + blocked));
    if (!costs.pickReachable(s.data(), robot, c))
    {
      const Component& comp = model.component(c);
      return done(Outcome::failure(
          StatusCode::INFEASIBLE,
          "no plan can install " + comp.id + ": its pick pose " +
              drive_detail::formatPose(comp.pick) + " cannot be reached from " +
              drive_detail::formatPose(robot) +
              " (no corridor wide enough for the base between the walls, the obstacles, the "
              "observed obstacles and the structure, even with the storage emptied)"));
    }
  }
  // An observed obstacle may cut a lane off: a component the robot cannot carry from its slot
  // to the structure, proved on a grid in tens of milliseconds to a few seconds.
  const std::string unreachable = costs.installUnreachable(s.data());
  if (!unreachable.empty())
    return done(Outcome::failure(StatusCode::INFEASIBLE, unreachable));

  SearchOptions options = options_;
  options.time_limit = time_limit;
  options.max_evaluations = max_evaluations;
  options.dead_ends = dead_ends;
  options.impassable.insert(options.impassable.end(), request.impassable.begin(),
                            request.impassable.end());
  options.use_start_pose = true;
  options.start_pose = robot;
  options.start_structure = request.structure_offset;
  AssemblyPlanner planner(graph_, costs, optimistic);
  planner.setup(options);
  PlanResult searched = planner.solve(s.data(), START_POSITION);
  result.search = searched.stats;
  if (!searched.outcome.ok())
    return done(searched.outcome);
  result.plan = searched.plan;
  braceBeforeFirstReposition(model, result.plan);
  result.plan.setup = setup_plan.setup;
  for (const SetupTask& t : result.plan.setup)
    result.plan.cost += t.cost;
  const Outcome valid = validatePlan(graph_, result.plan);
  if (!valid.ok())
    return done(Outcome::failure(
        StatusCode::INFEASIBLE, "internal error: the re-plan failed validation: " + valid.message));
  return done(Outcome::success("re-planned " + std::to_string(result.plan.steps.size()) +
                               " steps from " + std::to_string(installed.size()) +
                               " installed components with " +
                               std::to_string(result.plan.setup.size()) + " setup tasks"));
}

ReplanResult RecoveryPlanner::replan(const ReplanRequest& request)
{
  ReplanResult first = replanOn(costs_, optimistic_, options_.time_limit, options_.max_evaluations,
                                options_.dead_ends, request);
  const StatusCode code = first.outcome.code;
  if (code != StatusCode::TIMEOUT && code != StatusCode::INFEASIBLE)
    return first;
  RecoveryStats total = first.stats;
  for (const ReplanFallback& f : fallbacks_)
  {
    // The request's time limit bounds the whole re-plan: the caller waits for no more.
    const double left = options_.time_limit - total.seconds;
    if (left <= 0.0)
    {
      first.outcome.message += "; then " + f.name + ": not tried, the time limit is spent";
      break;
    }
    // Without dead ends: a fallback is there to find the drives the first try did not, and the
    // dead ends take such misses to be for good (campaign run 40).
    ReplanResult next = replanOn(
        *f.costs, f.optimistic, f.time_limit > 0.0 ? std::min(f.time_limit, left) : left,
        f.max_evaluations > 0 ? f.max_evaluations : options_.max_evaluations, false, request);
    total.edges_evaluated += next.stats.edges_evaluated;
    total.edges_reused += next.stats.edges_reused;
    total.seconds += next.stats.seconds;
    if (next.outcome.ok())
    {
      next.outcome.message +=
          " (" + f.name + "; without it " + statusName(code) + ": " + first.outcome.message + ")";
      next.stats = total;
      return next;
    }
    first.outcome.message +=
        "; then " + f.name + ": " + statusName(next.outcome.code) + ": " + next.outcome.message;
    // A fallback may find the drive back to the slot the evaluators before it did not.
    if (first.safe_setup.empty() && !next.safe_setup.empty())
      first.safe_setup = next.safe_setup;
  }
  first.stats = total;
  return first;
}

void RecoveryPlanner::addReplanFallback(ReplanFallback fallback)
{
  fallbacks_.push_back(std::move(fallback));
}

}  // namespace asm_planner
