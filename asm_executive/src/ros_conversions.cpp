/// @file ros_conversions.cpp
/// asm_msgs <-> asm_executive_core conversions.
#include "ros_conversions.h"

#include <algorithm>
#include <cmath>

#include <asm_msgs/BehaviourOutcome.h>
#include <asm_msgs/Outcome.h>
#include <asm_msgs/TaskNode.h>

namespace asm_executive
{
void ComponentMap::add(int index, const std::string& id)
{
  if (index < 0 || id.empty())
    return;
  by_id_[id] = index;
  by_index_[index] = id;
}

void ComponentMap::setPick(int index, const Pose2D& pick)
{
  picks_[index] = pick;
}

void ComponentMap::learn(const asm_msgs::AssemblyPlan& plan)
{
  for (const asm_msgs::AssemblyStep& s : plan.steps)
  {
    add(s.component, s.component_id);
    if (s.brace.needed)
      add(s.brace.component, s.brace.component_id);
    if (s.reposition.needed)
      add(s.reposition.component, s.reposition.component_id);
  }
  for (const asm_msgs::SetupTask& t : plan.setup)
    add(t.component, t.component_id);
}

int ComponentMap::index(const std::string& id) const
{
  const auto i = by_id_.find(id);
  return i == by_id_.end() ? -1 : i->second;
}

std::string ComponentMap::id(int index) const
{
  if (index < 0)
    return "";
  const auto i = by_index_.find(index);
  return i == by_index_.end() ? "#" + std::to_string(index) : i->second;
}

std::vector<int> ComponentMap::indices(const std::vector<std::string>& ids,
                                       std::vector<std::string>* unknown) const
{
  std::vector<int> out;
  for (const std::string& s : ids)
  {
    const int i = index(s);
    if (i >= 0)
      out.push_back(i);
    else if (unknown)
      unknown->push_back(s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> ComponentMap::ids(const std::vector<int>& indices) const
{
  std::vector<std::string> out;
  out.reserve(indices.size());
  for (int i : indices)
    out.push_back(id(i));
  return out;
}

bool ComponentMap::pick(int index, Pose2D& pose) const
{
  const auto i = picks_.find(index);
  if (i == picks_.end())
    return false;
  pose = i->second;
  return true;
}

Pose2D fromPose(const geometry_msgs::Pose& pose)
{
  const auto& q = pose.orientation;
  Pose2D p;
  p.x = pose.position.x;
  p.y = pose.position.y;
  p.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return p;
}

geometry_msgs::Pose toPose(const Pose2D& pose)
{
  geometry_msgs::Pose p;
  p.position.x = pose.x;
  p.position.y = pose.y;
  p.orientation.z = std::sin(pose.yaw / 2.0);
  p.orientation.w = std::cos(pose.yaw / 2.0);
  return p;
}

geometry_msgs::Pose2D toPose2D(const Pose2D& pose)
{
  geometry_msgs::Pose2D p;
  p.x = pose.x;
  p.y = pose.y;
  p.theta = pose.yaw;
  return p;
}

Pose2D fromPose2D(const geometry_msgs::Pose2D& pose)
{
  return Pose2D{pose.x, pose.y, pose.theta};
}

namespace
{
std::vector<Pose2D> fromPath(const std::vector<geometry_msgs::Pose>& path)
{
  std::vector<Pose2D> out;
  out.reserve(path.size());
  for (const geometry_msgs::Pose& p : path)
    out.push_back(fromPose(p));
  return out;
}

CraneParams fromCrane(const asm_msgs::CraneStep& c)
{
  CraneParams p;
  p.needed = c.needed;
  p.component = c.component;
  p.component_id = c.component_id;
  p.hook = fromPose(c.hook);
  p.dx = c.dx;
  p.dy = c.dy;
  return p;
}

Pose2D pickOr(const ComponentMap& components, int index, const Pose2D& fallback)
{
  Pose2D p;
  return components.pick(index, p) ? p : fallback;
}
}  // namespace

StepParams fromStep(const asm_msgs::AssemblyStep& step, const ComponentMap& components)
{
  StepParams s;
  s.component = step.component;
  s.component_id = step.component_id;
  s.approach = step.approach;
  s.source = components.indices(step.source);
  s.storage = fromPose(step.storage);
  s.retrieve_path = fromPath(step.retrieve_path);
  if (s.retrieve_path.empty())
    s.retrieve_path.push_back(pickOr(components, step.component, s.storage));
  s.install_path = fromPath(step.install_path);
  if (s.install_path.empty())
    s.install_path.push_back(fromPose(step.approach_pose));
  for (int k = 0; k < 4; ++k)
    s.retrieve_markers.push_back(4 * step.component + k);
  s.install_markers.assign(step.align_markers.begin(), step.align_markers.end());
  const Pose2D ip = fromPose(step.install_pose);
  s.install_pose = {{step.install_pose.position.x, step.install_pose.position.y,
                     step.install_pose.position.z, ip.yaw}};
  s.connections = step.connections;
  s.brace = fromCrane(step.brace);
  s.reposition = fromCrane(step.reposition);
  s.cost = step.cost;
  return s;
}

SetupTaskParams fromSetupTask(const asm_msgs::SetupTask& task, const ComponentMap& components)
{
  SetupTaskParams t;
  if (!parseSetupKind(task.type, t.kind))
    t.kind = SetupKind::RETURN_COMPONENT;
  t.component = task.component;
  t.component_id = task.component_id;
  t.path = fromPath(task.path);
  t.slot = fromPose(task.slot);
  if (t.path.empty() && t.kind == SetupKind::RETURN_COMPONENT)
    t.path.push_back(pickOr(components, task.component, t.slot));
  t.cost = task.cost;
  return t;
}

PlanData fromPlan(const asm_msgs::AssemblyPlan& plan, const ComponentMap& components)
{
  PlanData p;
  p.initial = components.indices(plan.initial);
  for (const asm_msgs::SetupTask& t : plan.setup)
    p.setup.push_back(fromSetupTask(t, components));
  for (const asm_msgs::AssemblyStep& s : plan.steps)
    p.steps.push_back(fromStep(s, components));
  return p;
}

asm_msgs::Obstacle toObstacle(const Obstacle& obstacle)
{
  asm_msgs::Obstacle o;
  o.id = obstacle.id;
  o.pose = toPose(Pose2D{obstacle.x, obstacle.y, obstacle.yaw});
  o.size.x = obstacle.size_x;
  o.size.y = obstacle.size_y;
  o.size.z = obstacle.height;
  return o;
}

Obstacle fromObstacle(const asm_msgs::Obstacle& obstacle)
{
  Obstacle o;
  o.id = obstacle.id;
  const Pose2D p = fromPose(obstacle.pose);
  o.x = p.x;
  o.y = p.y;
  o.yaw = p.yaw;
  o.size_x = obstacle.size.x;
  o.size_y = obstacle.size.y;
  o.height = obstacle.size.z > 0.0 ? obstacle.size.z : 1.0;
  return o;
}

asm_msgs::FailureReport toFailureReport(const Failure& failure)
{
  asm_msgs::FailureReport r;
  r.subtask = failure.subtask;
  r.behaviour = failure.behaviour;
  r.failure = failureTypeName(failure.type);
  r.robot_pose_known = failure.has_robot_pose;
  if (failure.has_robot_pose)
    r.robot_pose = toPose(failure.robot_pose);
  r.carrying = failure.carrying;
  const double p = std::isfinite(failure.progress) ? failure.progress : 0.0;
  r.progress = std::min(1.0, std::max(0.0, p));
  if (failure.obstacle)
    r.obstacles.push_back(toObstacle(*failure.obstacle));
  r.structure_offset.x = failure.structure_dx;
  r.structure_offset.y = failure.structure_dy;
  return r;
}

bool failureFromBehaviourCode(int code, FailureType& type)
{
  using O = asm_msgs::BehaviourOutcome;
  static const std::map<int, FailureType> TYPES = {
      {O::BLOCKED, FailureType::BLOCKED},
      {O::STALLED, FailureType::STALLED},
      {O::MARKERS_NOT_VISIBLE, FailureType::MARKERS_NOT_VISIBLE},
      {O::GRASP_FAILED, FailureType::GRASP_FAILED},
      {O::MISALIGNED, FailureType::MISALIGNED},
      {O::BRACE_FAILED, FailureType::BRACE_FAILED},
      {O::REPOSITION_FAILED, FailureType::REPOSITION_FAILED},
      {O::CONNECTION_FAILED, FailureType::CONNECTION_FAILED},
      {O::COLLISION_STOP, FailureType::COLLISION_STOP},
      {O::TIMEOUT, FailureType::TIMEOUT},
      {O::PREEMPTED, FailureType::PREEMPTED},
      {O::DROPPED, FailureType::DROPPED},
      {O::ESTOP, FailureType::ESTOP},
  };
  const auto t = TYPES.find(code);
  if (t == TYPES.end())
    return false;
  type = t->second;
  return true;
}

OutcomeCode outcomeFromCode(int code)
{
  static_assert(asm_msgs::Outcome::SUCCESS == static_cast<int>(OutcomeCode::SUCCESS));
  static_assert(asm_msgs::Outcome::NO_REPAIR == static_cast<int>(OutcomeCode::NO_REPAIR));
  static_assert(asm_msgs::Outcome::TIMEOUT == static_cast<int>(OutcomeCode::TIMEOUT));
  if (code < 0 || code > static_cast<int>(OutcomeCode::TIMEOUT))
    return OutcomeCode::INVALID_REQUEST;
  return static_cast<OutcomeCode>(code);
}

asm_msgs::RecoveryCounts toRecoveryCounts(const RecoveryCounters& counters)
{
  asm_msgs::RecoveryCounts c;
  c.contingency = counters.contingency;
  c.repair = counters.repair;
  c.repair_succeeded = counters.repair_succeeded;
  c.replan = counters.replan;
  c.replan_succeeded = counters.replan_succeeded;
  c.operator_requests = counters.operator_requests;
  c.last_failure = counters.last_failure;
  return c;
}

asm_msgs::TaskTree toTaskTree(const std::vector<NodeSnapshot>& nodes, const WorldState& world,
                              const ComponentMap& components)
{
  asm_msgs::TaskTree t;
  for (const NodeSnapshot& n : nodes)
  {
    asm_msgs::TaskNode m;
    m.index = n.index;
    m.parent = n.parent;
    m.depth = n.depth;
    m.name = n.name;
    m.kind = n.kind;
    m.state = static_cast<uint8_t>(n.status);
    m.state_name = nodeStatusName(n.status);
    m.params = n.params;
    m.handlers = n.handlers;
    m.waiting = n.waiting;
    m.recovery_of = n.recovery_of;
    if (n.last_failure)
      m.last_failure = n.last_failure->describe();
    t.nodes.push_back(std::move(m));
  }
  t.installed = components.ids(std::vector<int>(world.installed.begin(), world.installed.end()));
  t.carried = components.id(world.carried);
  t.braced = components.id(world.braced);
  t.recoveries = toRecoveryCounts(world.recoveries);
  return t;
}

}  // namespace asm_executive
