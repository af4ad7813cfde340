/// @file behaviour.cpp
/// Behaviour names and summaries; BehaviourTask.
#include <algorithm>
#include <sstream>

#include "asm_executive/behaviour.h"

namespace asm_executive
{
namespace
{
struct KindName
{
  BehaviourKind kind;
  const char* name;
};
const KindName KIND_NAMES[] = {
    {BehaviourKind::GOTO, "Goto"},
    {BehaviourKind::ALIGN, "Align"},
    {BehaviourKind::MANIPULATE, "Manipulate"},
    {BehaviourKind::BRACE, "Brace"},
    {BehaviourKind::REPOSITION, "Reposition"},
    {BehaviourKind::RETURN_COMPONENT, "ReturnComponent"},
    {BehaviourKind::RELEASE_BRACE, "ReleaseBrace"},
};

std::string joinInts(const std::vector<int>& v)
{
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s << (i ? "," : "") << v[i];
  return s.str();
}

std::string pose(const Pose2D& p)
{
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ", " << p.yaw << ")";
  return s.str();
}
}  // namespace

InFlight::Op gripperOp(const BehaviourParams& params)
{
  if (params.kind == BehaviourKind::RETURN_COMPONENT)
    return InFlight::Op::PLACE;
  if (params.kind != BehaviourKind::MANIPULATE)
    return InFlight::Op::NONE;
  return params.mode == ManipulateMode::GRASP ? InFlight::Op::GRASP : InFlight::Op::INSTALL;
}

const char* behaviourKindName(BehaviourKind kind)
{
  for (const KindName& k : KIND_NAMES)
    if (k.kind == kind)
      return k.name;
  return "Goto";
}

bool parseBehaviourKind(const std::string& name, BehaviourKind& kind)
{
  for (const KindName& k : KIND_NAMES)
    if (name == k.name)
    {
      kind = k.kind;
      return true;
    }
  return false;
}

std::string summarise(const BehaviourParams& p)
{
  std::ostringstream s;
  switch (p.kind)
  {
    case BehaviourKind::GOTO:
      s << p.waypoints.size() << " waypoints";
      if (!p.waypoints.empty())
        s << " to " << pose(p.waypoints.back());
      if (p.carrying)
        s << ", carrying " << p.component_id;
      break;
    case BehaviourKind::ALIGN:
      s << "markers [" << joinInts(p.markers) << "]";
      break;
    case BehaviourKind::MANIPULATE:
      if (p.mode == ManipulateMode::GRASP)
        s << "grasp " << p.component_id << " at " << pose(p.slot);
      else
      {
        s << "install " << p.component_id << " at (" << p.pose[0] << ", " << p.pose[1] << ", "
          << p.pose[2] << ", " << p.pose[3] << ") connecting [";
        for (std::size_t i = 0; i < p.connections.size(); ++i)
          s << (i ? "," : "") << p.connections[i];
        s << "]";
      }
      break;
    case BehaviourKind::BRACE:
    case BehaviourKind::RELEASE_BRACE:
      s << p.crane.component_id << " at hook " << pose(p.crane.hook);
      break;
    case BehaviourKind::REPOSITION:
      s << p.crane.component_id << " by (" << p.crane.dx << ", " << p.crane.dy << ")";
      break;
    case BehaviourKind::RETURN_COMPONENT:
      s << p.component_id << " via " << p.waypoints.size() << " waypoints to slot " << pose(p.slot);
      break;
  }
  return s.str();
}

BehaviourResult BehaviourResult::running(double progress)
{
  BehaviourResult r;
  r.progress = progress;
  return r;
}

BehaviourResult BehaviourResult::succeeded()
{
  BehaviourResult r;
  r.status = BehaviourStatus::SUCCEEDED;
  r.progress = 1.0;
  return r;
}

BehaviourResult BehaviourResult::failed(FailureType type, std::string message, double progress)
{
  BehaviourResult r;
  r.status = BehaviourStatus::FAILED;
  r.failure = Failure::make(type, std::move(message));
  r.progress = progress;
  return r;
}

BehaviourTask::BehaviourTask(BehaviourParams params, BehaviourFactory& factory, WorldState& world,
                             const Clock& clock, double timeout, Effect on_success,
                             const std::function<void()>* journal)
    : Task(behaviourKindName(params.kind)),
      params_(std::move(params)),
      factory_(factory),
      world_(world),
      clock_(clock),
      timeout_(timeout),
      on_success_(std::move(on_success)),
      journal_(journal)
{
}

std::string BehaviourTask::summary() const
{
  std::string s = summarise(params_);
  if (starts_ > 1)
    s += ", start " + std::to_string(starts_);
  return s;
}

void BehaviourTask::onStart()
{
  ++starts_;
  progress_ = 0.0;
  started_at_ = clock_.now();
  if (bind_)
    bind_(params_, world_);
  const InFlight::Op op = gripperOp(params_);
  if (op != InFlight::Op::NONE)
  {
    // Written ahead: a restart between the robot acting and this task hearing of it must
    // know what the gripper was doing.
    world_.in_flight = InFlight{op, params_.component};
    if (journal_ && *journal_)
      (*journal_)();
  }
  behaviour_ = factory_.create(params_.kind);
  if (behaviour_)
    behaviour_->start(params_);
}

NodeStatus BehaviourTask::onTick()
{
  if (!behaviour_)
    return fail(Failure::make(FailureType::UNAVAILABLE,
                              std::string("no ") + name() + " behaviour available"));
  BehaviourResult r = behaviour_->poll();
  if (r.has_robot_pose)
  {
    world_.has_robot_pose = true;
    world_.robot_pose = r.robot_pose;
  }
  progress_ = std::clamp(r.progress, 0.0, 1.0);
  if (r.status == BehaviourStatus::RUNNING)
  {
    if (timeout_ > 0.0 && clock_.now() - started_at_ > timeout_)
    {
      behaviour_->halt();
      behaviour_.reset();
      r = BehaviourResult::failed(FailureType::TIMEOUT,
                                  name() + " ran longer than " + std::to_string(timeout_) + " s",
                                  progress_);
    }
    else
      return NodeStatus::RUNNING;
  }
  if (world_.in_flight.active() && world_.in_flight.op == gripperOp(params_) &&
      world_.in_flight.component == params_.component)
    world_.in_flight = InFlight();  // answered: its effect (or failure) is applied below
  if (r.status == BehaviourStatus::SUCCEEDED)
  {
    if (on_success_)
      on_success_(world_, r);
    return NodeStatus::SUCCEEDED;
  }
  if (on_failure_)
    on_failure_(world_, r);
  Failure f = r.failure;
  f.behaviour = name();
  f.progress = progress_;
  if (f.component_id.empty())
    f.component_id = params_.component_id;
  if (r.has_robot_pose || world_.has_robot_pose)
  {
    f.has_robot_pose = true;
    f.robot_pose = world_.robot_pose;
  }
  if (f.type == FailureType::DROPPED)
    world_.carried = -1;
  f.carrying = world_.carried >= 0;
  return fail(std::move(f));
}

void BehaviourTask::onHalt()
{
  if (behaviour_)
    behaviour_->halt();
  behaviour_.reset();
}

void BehaviourTask::onReset()
{
  if (behaviour_)
    behaviour_->halt();
  behaviour_.reset();
}

}  // namespace asm_executive
