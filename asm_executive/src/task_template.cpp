/// @file task_template.cpp
/// Instantiation of the structure-assembly template from plan steps.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "asm_executive/task_template.h"

namespace asm_executive
{
namespace
{
std::string markersText(const std::vector<int>& markers)
{
  std::ostringstream s;
  for (std::size_t i = 0; i < markers.size(); ++i)
    s << (i ? "," : "") << markers[i];
  return s.str();
}

/// `w` with waypoints added on its long straight segments up to w[core], so that the Aligns on
/// the way have somewhere to stop: one `before` ahead of w[core] on the segment that ends
/// there, and pieces of at least `interval` elsewhere (0: none of either). Only segments longer
/// than 2 m are split, which a skid-steer base drives forwards (it reverses 1.5 m at most), so
/// the added waypoints face along their segment; the path the base follows is unchanged.
std::vector<Pose2D> withAlignPoints(const std::vector<Pose2D>& w, std::size_t core, double interval,
                                    double before)
{
  constexpr double MIN_SPLIT = 2.0;
  constexpr double MIN_PIECE = 0.5;
  std::vector<Pose2D> out;
  for (std::size_t i = 0; i < w.size(); ++i)
  {
    if (i > 0 && i <= core)
    {
      const double dx = w[i].x - w[i - 1].x, dy = w[i].y - w[i - 1].y;
      const double len = std::hypot(dx, dy);
      if (len > MIN_SPLIT)
      {
        const double yaw = std::atan2(dy, dx);
        auto at = [&](double s) {
          return Pose2D{w[i - 1].x + dx * s / len, w[i - 1].y + dy * s / len, yaw};
        };
        const double last = i == core && before > 0.0 && len > before + MIN_PIECE ? before : 0.0;
        const double body = len - last;
        const int pieces =
            interval > 0.0 ? std::max(1, static_cast<int>(std::floor(body / interval + 1e-9))) : 1;
        for (int k = 1; k < pieces; ++k)
          out.push_back(at(body * k / pieces));
        if (last > 0.0)
          out.push_back(at(body));
      }
    }
    out.push_back(w[i]);
  }
  return out;
}
}  // namespace

TaskTemplate::TaskTemplate(const ExecutiveContext& context) : context_(context)
{
  if (!context_.config || !context_.behaviours || !context_.planner || !context_.world ||
      !context_.clock)
    throw std::invalid_argument(
        "TaskTemplate: config, behaviours, planner, world and clock are required");
}

void TaskTemplate::addLandmarks(const StepParams& step)
{
  landmarks_.insert(step.retrieve_markers.begin(), step.retrieve_markers.end());
  landmarks_.insert(step.install_markers.begin(), step.install_markers.end());
}

std::unique_ptr<AssembleStructure> TaskTemplate::instantiate(const PlanData& plan)
{
  for (const StepParams& step : plan.steps)
    addLandmarks(step);
  auto root = std::make_unique<AssembleStructure>(plan, *this);
  const ExecutiveConfig& cfg = *context_.config;
  if (!cfg.operator_mode)
    root->addHandler(std::make_unique<ReplanHandler>(*root, *context_.planner, *context_.world,
                                                     cfg.max_replans));
  if (context_.op)
    root->addHandler(
        std::make_unique<OperatorHandler>(*root, *context_.op, *context_.planner, *context_.world));
  return root;
}

std::unique_ptr<AssembleComponent> TaskTemplate::buildStep(const StepParams& step, int index)
{
  auto c = std::make_unique<AssembleComponent>(step, index, *this, *context_.world);
  const ExecutiveConfig& cfg = *context_.config;
  if (!cfg.operator_mode)
    c->addHandler(std::make_unique<RepairHandler>(*c, *context_.planner, *context_.world,
                                                  cfg.max_repairs_per_step));
  return c;
}

std::unique_ptr<Task> TaskTemplate::buildSubTask(const StepParams& step, int index,
                                                 SubTaskKind kind)
{
  addLandmarks(step);
  WorldState* world = context_.world;
  BehaviourParams base;
  base.subtask = subTaskName(kind);
  base.step = index;
  base.component = step.component;
  base.component_id = step.component_id;
  const int c = step.component;
  const std::string id = step.component_id;
  std::unique_ptr<SubTask> t;

  switch (kind)
  {
    case SubTaskKind::RETRIEVE_COMPONENT:
    {
      t = std::make_unique<SubTask>(
          base.subtask, id + " from its slot",
          [world, c, id]
          { return world->carried == c ? "already carrying " + id : std::string(); });
      BehaviourParams go = base;
      go.kind = BehaviourKind::GOTO;
      go.waypoints = step.retrieve_path;
      const bool docked = addDrive(*t, go, step.retrieve_markers);
      if (context_.config->align_before_grasp)
      {
        addFinalAlign(*t, base, step.retrieve_markers, docked, go.waypoints);
        addRedock(*t, base, step.retrieve_markers, go.waypoints);
      }
      BehaviourParams grasp = base;
      grasp.kind = BehaviourKind::MANIPULATE;
      grasp.mode = ManipulateMode::GRASP;
      grasp.slot = step.storage;
      t->addChild(
          buildBehaviour(grasp, [c](WorldState& w, const BehaviourResult&) { w.carried = c; }));
      break;
    }
    case SubTaskKind::BRACE_STRUCTURE:
    {
      const CraneParams crane = step.brace;
      if (!crane.needed)
        return std::make_unique<SubTask>(base.subtask, "not needed");
      t = std::make_unique<SubTask>(base.subtask, "brace " + crane.component_id,
                                    [world, crane]
                                    {
                                      return world->braced == crane.component
                                                 ? "already braced " + crane.component_id
                                                 : std::string();
                                    });
      BehaviourParams brace = base;
      brace.kind = BehaviourKind::BRACE;
      brace.crane = crane;
      t->addChild(buildBehaviour(
          brace, [crane](WorldState& w, const BehaviourResult&) { w.braced = crane.component; }));
      break;
    }
    case SubTaskKind::REPOSITION_STRUCTURE:
    {
      const CraneParams crane = step.reposition;
      if (!crane.needed)
        return std::make_unique<SubTask>(base.subtask, "not needed");
      t = std::make_unique<SubTask>(base.subtask, "move the structure with " + crane.component_id);
      BehaviourParams move = base;
      move.kind = BehaviourKind::REPOSITION;
      move.crane = crane;
      auto task = buildBehaviour(move,
                                 [crane](WorldState& w, const BehaviourResult&)
                                 {
                                   w.structure_dx = crane.dx;
                                   w.structure_dy = crane.dy;
                                 });
      // Stopped part-way (the structure would hit the robot, an estop, a timeout), the crane
      // has moved the structure that fraction of the way from where it stood: repairs,
      // re-plans and the retry are planned round it there.
      task->setOnFailure(
          [crane](WorldState& w, const BehaviourResult& r)
          {
            const double f = std::clamp(r.progress, 0.0, 1.0);
            w.structure_dx += f * (crane.dx - w.structure_dx);
            w.structure_dy += f * (crane.dy - w.structure_dy);
          });
      t->addChild(std::move(task));
      break;
    }
    case SubTaskKind::INSTALL_COMPONENT:
    {
      t = std::make_unique<SubTask>(
          base.subtask, id + " with markers [" + markersText(step.install_markers) + "]",
          [world, c, id]
          { return world->installed.count(c) > 0 ? id + " already installed" : std::string(); });
      BehaviourParams go = base;
      go.kind = BehaviourKind::GOTO;
      go.waypoints = step.install_path;
      go.carrying = true;
      const bool docked = addDrive(*t, go, step.install_markers);
      addFinalAlign(*t, go, step.install_markers, docked, go.waypoints);
      addRedock(*t, go, step.install_markers, go.waypoints);
      BehaviourParams put = base;
      put.kind = BehaviourKind::MANIPULATE;
      put.mode = ManipulateMode::INSTALL;
      put.pose = step.install_pose;
      put.connections = step.connections;
      auto installed = [c](WorldState& w, const BehaviourResult&)
      {
        w.installed.insert(c);
        if (w.carried == c)
          w.carried = -1;
      };
      // A misaligned placement leaves the component where it was put, next to its pose (a drop
      // during the install, on the floor below it): grasp it there again and install it once
      // more (before the plain retries, which would try to install from an empty gripper).
      BehaviourParams regrasp = base;
      regrasp.kind = BehaviourKind::MANIPULATE;
      regrasp.mode = ManipulateMode::GRASP;
      auto again = std::make_unique<SequenceTask>("Reinstall");
      again->addChild(
          buildBehaviour(regrasp, [c](WorldState& w, const BehaviourResult&) { w.carried = c; }));
      again->addChild(buildBehaviour(put, installed));
      t->addChild(buildBehaviour(
          put, installed,
          std::make_unique<FallbackHandler>(
              "Reinstall", std::move(again),
              std::set<FailureType>{FailureType::MISALIGNED, FailureType::DROPPED}, 2,
              [world](const Failure& f)  // a contingency (level 1): no planner involved
              {
                ++world->recoveries.contingency;
                world->recoveries.last_failure = f.describe();
              })));
      break;
    }
  }
  return t;
}

bool TaskTemplate::addDrive(SubTask& task, const BehaviourParams& planned,
                            const std::vector<int>& markers, bool put_back)
{
  const ExecutiveConfig& cfg = *context_.config;
  if (planned.waypoints.size() < 2)
  {
    task.addChild(buildDrive(planned));  // nothing to split (an empty path fails in the Goto)
    return false;
  }
  auto lengthOf = [](const std::vector<Pose2D>& w, std::size_t i)
  { return std::hypot(w[i].x - w[i - 1].x, w[i].y - w[i - 1].y); };
  // A run-in segment is short (the planner's are 0.6 m); a drive that ends with a long one has
  // none (no room to run in straight).
  constexpr double MAX_RUN_IN = 1.0;
  const std::size_t planned_n = planned.waypoints.size();
  const bool dock = cfg.dock_align && planned_n >= 3 && !markers.empty() &&
                    lengthOf(planned.waypoints, planned_n - 1) <= MAX_RUN_IN;
  // The stretch before the run-in point (or the whole drive) ends at `core`. Optional Aligns at
  // its waypoints: every align_interval of path, and the last one at least pre_align_distance
  // before `core` (never at the start or at `core` itself). A long straight segment of a drive
  // without a load gets waypoints for them: without, a 15 m segment drifted 0.9 m and no Align
  // saw it. Not while carrying: each Goto starts by turning onto its path, and a beam held
  // across the heading swept into the cabinet beside the structure (demo, sim seeds 0 and 1).
  BehaviourParams go = planned;
  if (cfg.dock_align && !markers.empty() && !planned.carrying)
    go.waypoints = withAlignPoints(planned.waypoints, dock ? planned_n - 2 : planned_n - 1,
                                   cfg.align_interval, cfg.pre_align_distance);
  const std::vector<Pose2D>& w = go.waypoints;
  const std::size_t n = w.size();
  auto length = [&](std::size_t i) { return lengthOf(w, i); };
  const std::size_t core = dock ? n - 2 : n - 1;
  std::set<std::size_t> looks;
  if (cfg.dock_align && !markers.empty())
  {
    double since = 0.0;
    for (std::size_t i = 1; cfg.align_interval > 0.0 && i < core; ++i)
    {
      since += length(i);
      if (since >= cfg.align_interval - 1e-6)
      {
        looks.insert(i);
        since = 0.0;
      }
    }
    double before = 0.0;
    for (std::size_t i = core; cfg.pre_align_distance > 0.0 && i >= 2; --i)
    {
      before += length(i);
      if (before >= cfg.pre_align_distance - 1e-6)
      {
        looks.insert(i - 1);
        break;
      }
    }
  }
  std::size_t from = 0;
  // Each part starts at the waypoint the previous one ended at, except the dock (its last
  // segment alone, from the pose the Align corrected).
  auto driveTo = [&](std::size_t to, bool with_start = true)
  {
    BehaviourParams part = go;
    part.waypoints.assign(w.begin() + static_cast<long>(with_start ? from : from + 1),
                          w.begin() + static_cast<long>(to) + 1);
    task.addChild(buildDrive(part));
    from = to;
  };
  for (std::size_t k : looks)
  {
    driveTo(k);
    BehaviourParams look = go;
    look.kind = BehaviourKind::ALIGN;
    look.waypoints.clear();
    look.markers = markers;
    task.addChild(buildOptionalAlign(look));
  }
  if (!dock)
  {
    driveTo(n - 1);
    return false;
  }
  driveTo(n - 2);
  if (put_back)
  {
    BehaviourParams look = go;
    look.kind = BehaviourKind::ALIGN;
    look.waypoints.clear();
    look.markers = markers;
    task.addChild(buildOptionalAlign(look));
    return true;  // the put-back drives the last segment
  }
  const Pose2D& run_in = w[n - 2];
  const Pose2D& end = w[n - 1];
  const double len = length(n - 1);
  const double back = cfg.look_back_distance;
  Pose2D behind = run_in;
  if (len > 1e-6)
  {
    behind.x += back * (run_in.x - end.x) / len;
    behind.y += back * (run_in.y - end.y) / len;
  }
  addAlign(task, go, markers, len > 1e-6 ? lookAgain(go, behind, run_in, markers) : nullptr);
  driveTo(n - 1, false);
  return true;
}

void TaskTemplate::addFinalAlign(SubTask& task, const BehaviourParams& base,
                                 const std::vector<int>& markers, bool docked,
                                 const std::vector<Pose2D>& path)
{
  if (!docked)
  {
    // No run-in point (the drive ends with a long segment): a base that drifted along it and
    // sees nothing backs straight away from what it faces, looks, and drives back.
    std::unique_ptr<Task> look_again;
    if (!path.empty())
    {
      const Pose2D& end = path.back();
      const double d = context_.config->look_back_distance;
      const Pose2D behind{end.x - d * std::cos(end.yaw), end.y - d * std::sin(end.yaw), end.yaw};
      look_again = lookAgain(base, behind, end, markers);
    }
    addAlign(task, base, markers, std::move(look_again));
    return;
  }
  // The Align at the run-in point localised the base a straight docking segment ago: this one
  // refines the pose when the markers are in view, and is skipped when they are not (from a
  // pose next to the structure, with a component in the gripper, they often are not).
  BehaviourParams align = base;
  align.kind = BehaviourKind::ALIGN;
  align.waypoints.clear();
  align.markers = markers;
  task.addChild(buildOptionalAlign(align));
}

std::vector<int> TaskTemplate::withLandmarks(const std::vector<int>& markers) const
{
  std::set<int> all(landmarks_.begin(), landmarks_.end());
  all.insert(markers.begin(), markers.end());
  return {all.begin(), all.end()};
}

std::unique_ptr<BehaviourTask> TaskTemplate::behaviourTask(const BehaviourParams& params,
                                                           BehaviourTask::Effect on_success)
{
  const ExecutiveConfig& cfg = *context_.config;
  auto t = std::make_unique<BehaviourTask>(params, *context_.behaviours, *context_.world,
                                           *context_.clock, cfg.timeoutFor(params.kind),
                                           std::move(on_success), context_.journal);
  if (!cfg.operator_only.empty())
    t->addHandler(
        std::make_unique<EscalateHandler>(std::map<FailureType, FailureType>{}, cfg.operator_only));
  return t;
}

std::unique_ptr<Task> TaskTemplate::buildOptionalAlign(const BehaviourParams& params)
{
  const Rebuild align = [this, params](std::unique_ptr<FailureHandler> next)
  {
    std::unique_ptr<Task> t = optionalAlign(params);
    if (next)
      t->addHandler(std::move(next));
    return t;
  };
  return align(pickUpAgain(params, align));
}

std::unique_ptr<BehaviourTask> TaskTemplate::optionalAlign(const BehaviourParams& params,
                                                           BehaviourTask::Effect on_seen)
{
  auto t = behaviourTask(params, std::move(on_seen));
  t->addHandler(std::make_unique<IgnoreHandler>(
      std::set<FailureType>{FailureType::MARKERS_NOT_VISIBLE, FailureType::MISALIGNED}));
  return t;
}

void TaskTemplate::addAlign(SubTask& task, const BehaviourParams& base,
                            const std::vector<int>& markers, std::unique_ptr<Task> look_again)
{
  BehaviourParams align = base;
  align.kind = BehaviourKind::ALIGN;
  align.waypoints.clear();
  align.markers = markers;
  auto first = pickUpAgain(align, [this, align](std::unique_ptr<FailureHandler> next)
                           { return buildBehaviour(align, {}, std::move(next)); });
  task.addChild(buildBehaviour(align, {}, std::move(first), std::move(look_again)));
}

std::unique_ptr<Task> TaskTemplate::buildSetupTask(const SetupTaskParams& setup)
{
  BehaviourParams p;
  p.subtask = setupKindName(setup.kind);
  p.component = setup.component;
  p.component_id = setup.component_id;
  if (setup.kind == SetupKind::RETURN_COMPONENT)
  {
    p.kind = BehaviourKind::RETURN_COMPONENT;
    p.waypoints = setup.path;
    p.slot = setup.slot;
    p.carrying = true;
    const int c = setup.component;
    auto put_back = [c](WorldState& w, const BehaviourResult&)
    {
      if (w.carried == c || c < 0)
        w.carried = -1;
    };
    if (!context_.config->dock_align || setup.path.size() < 2 || c < 0 || landmarks_.empty())
      return buildBehaviour(p, put_back);
    // Driven like every drive: the Aligns on the way and at the run-in point (on any marker in
    // view, all optional: the slot's neighbours may be gone) correct the drift of a drive that
    // often crosses the room, before the slot must be within the gripper's reach. The put-back
    // then drives the last bit from wherever the drive ended, also when it is retried.
    auto t = std::make_unique<SubTask>(p.subtask, setup.component_id + " to its slot");
    BehaviourParams go = p;
    go.kind = BehaviourKind::GOTO;
    addDrive(*t, go, landmarks(), true);
    p.waypoints = {setup.path.back()};
    t->addChild(buildBehaviour(p, put_back));
    return t;
  }
  p.kind = BehaviourKind::RELEASE_BRACE;
  p.crane.needed = true;
  p.crane.component = setup.component;
  p.crane.component_id = setup.component_id;
  return buildBehaviour(p, [](WorldState& w, const BehaviourResult&) { w.braced = -1; });
}

std::unique_ptr<BehaviourTask> TaskTemplate::buildBehaviour(const BehaviourParams& params,
                                                            BehaviourTask::Effect on_success,
                                                            std::unique_ptr<FailureHandler> first,
                                                            std::unique_ptr<Task> blind_prepare)
{
  const ExecutiveConfig& cfg = *context_.config;
  auto t = behaviourTask(params, std::move(on_success));
  if (first)
    t->addHandler(std::move(first));
  WorldState* world = context_.world;
  auto retry = std::make_unique<RetryHandler>(cfg.retryLimitsFor(params.kind), cfg.retry_delay,
                                              context_.clock,
                                              [world](const Failure& f)
                                              {
                                                ++world->recoveries.contingency;
                                                world->recoveries.last_failure = f.describe();
                                              });
  const bool drives =
      params.kind == BehaviourKind::GOTO || params.kind == BehaviourKind::RETURN_COMPONENT;
  if (blind_prepare && params.kind == BehaviourKind::ALIGN)
  {
    retry->setPrepare(std::move(blind_prepare),
                      std::set<FailureType>{FailureType::MARKERS_NOT_VISIBLE});
  }
  else if ((drives || params.kind == BehaviourKind::ALIGN) && cfg.relocalise_on_retry &&
           !landmarks_.empty())
  {
    // A blocked base, or one whose markers are out of view, is often not where it believes:
    // the retry (and a repair after it) then starts from where it is.
    BehaviourParams look = params;
    look.kind = BehaviourKind::ALIGN;
    look.waypoints.clear();
    look.markers = landmarks();
    std::set<FailureType> after{FailureType::MARKERS_NOT_VISIBLE};
    if (drives)
      after = {FailureType::BLOCKED, FailureType::COLLISION_STOP};
    // A put-back whose slot was out of reach stopped where it believed the slot in reach: the
    // retry drives there again from the corrected pose (campaign run 18: 22 cm short, three
    // re-plans of the same put-back).
    if (params.kind == BehaviourKind::RETURN_COMPONENT)
      after.insert(FailureType::GRASP_FAILED);
    retry->setPrepare(
        drives && cfg.look_around && !params.carrying ? lookAround(look) : buildOptionalAlign(look),
        after);
  }
  t->addHandler(std::move(retry));
  return t;
}

}  // namespace asm_executive
