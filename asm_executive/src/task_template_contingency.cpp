/// @file task_template_contingency.cpp
/// The level-1 pieces of the template that recover on the spot: LookAgain, LookAround,
/// PickUpAgain and Redock (and buildDrive, a Goto with its PickUpAgain).
#include <cmath>
#include <memory>
#include <set>

#include "asm_executive/task_template.h"

namespace asm_executive
{
namespace
{
/// The ways a drive fails when the base cannot make it (something in the way, wheels stuck,
/// too slow): what an optional correction drive (Redock, a LookAround turn) may ignore.
const std::set<FailureType> DRIVE_NOT_MADE = {FailureType::BLOCKED, FailureType::COLLISION_STOP,
                                              FailureType::STALLED, FailureType::TIMEOUT};
}  // namespace

void TaskTemplate::addRedock(SubTask& task, const BehaviourParams& base,
                             const std::vector<int>& markers, const std::vector<Pose2D>& path)
{
  const ExecutiveConfig& cfg = *context_.config;
  if (cfg.redock_distance <= 0.0 || path.empty())
    return;
  // The Align at the end of a drive corrects the belief, not the base: after a long drive
  // without a run-in point it found the base 0.5 m past its install pose, the install went on
  // from there and left the base against the node it had placed (campaign run 39).
  const Pose2D end = path.back();
  const WorldState* world = context_.world;
  const double far = cfg.redock_distance;
  const double turned = cfg.redock_yaw > 0.0 ? cfg.redock_yaw : M_PI;
  auto close_enough = [world, end, far, turned]
  {
    if (!world->has_robot_pose)
      return true;
    const Pose2D& p = world->robot_pose;
    return std::hypot(p.x - end.x, p.y - end.y) <= far &&
           std::fabs(std::remainder(p.yaw - end.yaw, 2.0 * M_PI)) <= turned;
  };
  auto redock = std::make_unique<SkipIfTask>("Redock", close_enough);
  BehaviourParams go = base;
  go.kind = BehaviourKind::GOTO;
  go.waypoints = {end};
  go.markers.clear();
  redock->addChild(buildDrive(go));
  if (!markers.empty())
  {
    BehaviourParams look = base;
    look.kind = BehaviourKind::ALIGN;
    look.waypoints.clear();
    look.markers = markers;
    redock->addChild(buildOptionalAlign(look));
  }
  // Optional: a base that cannot get there goes on from where it stands, as without it.
  redock->addHandler(std::make_unique<IgnoreHandler>(DRIVE_NOT_MADE));
  task.addChild(std::move(redock));
}

std::unique_ptr<Task> TaskTemplate::lookAgain(const BehaviourParams& base, const Pose2D& back,
                                              const Pose2D& here, const std::vector<int>& markers)
{
  const ExecutiveConfig& cfg = *context_.config;
  if (!cfg.dock_align || cfg.look_back_distance <= 0.0)
    return nullptr;
  // Back along the straight extension of the docking segment behind the run-in point, look at
  // whatever is in view, drive back. The retry's Align then sees the markers from where the
  // plan meant it to.
  BehaviourParams out = base;
  out.kind = BehaviourKind::GOTO;
  out.waypoints = {back};
  out.markers.clear();
  BehaviourParams look = base;
  look.kind = BehaviourKind::ALIGN;
  look.waypoints.clear();
  look.markers = withLandmarks(markers);
  BehaviourParams in = out;
  in.waypoints = {here};
  auto seq = std::make_unique<SequenceTask>("LookAgain");
  seq->addChild(behaviourTask(out));
  seq->addChild(optionalAlign(look));
  seq->addChild(behaviourTask(in));
  return seq;
}

std::unique_ptr<Task> TaskTemplate::lookAround(const BehaviourParams& look)
{
  struct Sight
  {
    bool seen = false;
    bool known = false;  ///< the base's pose is known (else it does not turn: to where?)
    Pose2D from;
  };
  auto sight = std::make_shared<Sight>();
  const WorldState* world = context_.world;
  // Never skipped: its start forgets what an earlier use saw and where the base stood.
  auto t = std::make_unique<SkipIfTask>(
      "LookAround",
      [sight, world]
      {
        *sight = Sight{false, world->has_robot_pose, world->robot_pose};
        return false;
      });
  auto align = [this, &look, sight]
  {
    return optionalAlign(look,
                         [sight](WorldState&, const BehaviourResult&) { sight->seen = true; });
  };
  t->addChild(align());
  for (const double turn : {M_PI / 2.0, -M_PI / 2.0, M_PI})
  {
    auto again =
        std::make_unique<SkipIfTask>("Turn", [sight] { return sight->seen || !sight->known; });
    BehaviourParams go = look;
    go.kind = BehaviourKind::GOTO;
    go.markers.clear();
    auto g = behaviourTask(go);
    // In place, from the heading the base had when it began to look (odometry: no Align
    // corrected it since).
    g->setBind(
        [sight, turn](BehaviourParams& p, const WorldState&)
        {
          p.waypoints = {Pose2D{sight->from.x, sight->from.y,
                                std::remainder(sight->from.yaw + turn, 2.0 * M_PI)}};
        });
    again->addChild(std::move(g));
    again->addChild(align());
    // A turn the base cannot make (something beside it) is skipped.
    again->addHandler(std::make_unique<IgnoreHandler>(DRIVE_NOT_MADE));
    t->addChild(std::move(again));
  }
  return t;
}

std::unique_ptr<Task> TaskTemplate::buildDrive(const BehaviourParams& go)
{
  return buildBehaviour(go, {},
                        pickUpAgain(go, [this, go](std::unique_ptr<FailureHandler> next)
                                    { return buildBehaviour(go, {}, std::move(next)); }));
}

std::unique_ptr<FailureHandler> TaskTemplate::pickUpAgain(const BehaviourParams& params,
                                                          const Rebuild& then, int attempt)
{
  const ExecutiveConfig& cfg = *context_.config;
  if (!params.carrying || params.component < 0 || attempt > cfg.pickup_attempts)
    return nullptr;
  // A component dropped in transit lies on the floor in front of the gripper, whichever
  // behaviour was running (a Goto, or an Align on the way): grasp it there again and go on
  // (level 1). A second drop on the way is picked up again too (campaign run 46: dropped twice
  // on one drive, then fetched from its empty slot while it lay across the aisle).
  BehaviourParams regrasp = params;
  regrasp.kind = BehaviourKind::MANIPULATE;
  regrasp.mode = ManipulateMode::GRASP;
  regrasp.waypoints.clear();
  regrasp.markers.clear();
  auto again = std::make_unique<SequenceTask>("PickUpAgain");
  const int c = params.component;
  auto grasp =
      buildBehaviour(regrasp, [c](WorldState& w, const BehaviourResult&) { w.carried = c; });
  // Not graspable where it fell: the planner fetches components from their slots only, so the
  // operator is asked (DROPPED is operator-only by default).
  grasp->addHandler(std::make_unique<EscalateHandler>(
      std::map<FailureType, FailureType>{{FailureType::GRASP_FAILED, FailureType::DROPPED}},
      cfg.operator_only, params.component_id + " lies on the floor where it fell"));
  again->addChild(std::move(grasp));
  again->addChild(then(pickUpAgain(params, then, attempt + 1)));
  WorldState* world = context_.world;
  return std::make_unique<FallbackHandler>("PickUpAgain", std::move(again),
                                           std::set<FailureType>{FailureType::DROPPED}, 1,
                                           [world](const Failure& f)
                                           {
                                             ++world->recoveries.contingency;
                                             world->recoveries.last_failure = f.describe();
                                           });
}

}  // namespace asm_executive
