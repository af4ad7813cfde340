/// @file sim_world.cpp
/// SimWorld: building the world from the goal, stepping, behaviour bookkeeping, markers and the
/// camera. The base, the manipulator / crane and the faults live in their own sources.
#include "asm_sim/sim_world.h"

#include <algorithm>
#include <cmath>

#include "asm_planner/motion_world.h"
#include "asm_planner/plan.h"
#include "sim_internal.h"

namespace asm_sim
{
const char* resultName(ResultCode code)
{
  switch (code)
  {
    case ResultCode::SUCCESS:
      return "SUCCESS";
    case ResultCode::BLOCKED:
      return "BLOCKED";
    case ResultCode::STALLED:
      return "STALLED";
    case ResultCode::MARKERS_NOT_VISIBLE:
      return "MARKERS_NOT_VISIBLE";
    case ResultCode::GRASP_FAILED:
      return "GRASP_FAILED";
    case ResultCode::MISALIGNED:
      return "MISALIGNED";
    case ResultCode::BRACE_FAILED:
      return "BRACE_FAILED";
    case ResultCode::COLLISION_STOP:
      return "COLLISION_STOP";
    case ResultCode::TIMEOUT:
      return "TIMEOUT";
    case ResultCode::PREEMPTED:
      return "PREEMPTED";
    case ResultCode::DROPPED:
      return "DROPPED";
    case ResultCode::ESTOP:
      return "ESTOP";
  }
  return "UNKNOWN";
}

const char* behaviourName(BehaviourKind kind)
{
  switch (kind)
  {
    case BehaviourKind::NONE:
      return "none";
    case BehaviourKind::GOTO:
      return "goto";
    case BehaviourKind::ALIGN:
      return "align";
    case BehaviourKind::MANIPULATE:
      return "manipulate";
    case BehaviourKind::BRACE:
      return "brace";
    case BehaviourKind::REPOSITION:
      return "reposition";
  }
  return "unknown";
}

const char* locationName(ComponentLocation location)
{
  switch (location)
  {
    case ComponentLocation::STORED:
      return "STORED";
    case ComponentLocation::CARRIED:
      return "CARRIED";
    case ComponentLocation::INSTALLED:
      return "INSTALLED";
    case ComponentLocation::MISPLACED:
      return "MISPLACED";
    case ComponentLocation::DROPPED:
      return "DROPPED";
  }
  return "UNKNOWN";
}

double Rng::uniform()
{
  uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

double Rng::normal(double stddev)
{
  if (has_spare_)
  {
    has_spare_ = false;
    return spare_ * stddev;
  }
  double u1 = uniform();
  const double u2 = uniform();
  if (u1 < 1e-300)
    u1 = 1e-300;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2) * stddev;
}

SimWorld::SimWorld(const asm_planner::GoalSpec& goal, const SimConfig& config, uint64_t seed)
    : model_(new asm_planner::AssemblyModel(goal)),
      config_(config),
      rng_(seed),
      collision_(new CollisionWorld)
{
  if (config_.max_speed <= 0.0)
    config_.max_speed = goal.manipulator.max_speed;
  slip_bias_[0] = rng_.normal(config_.slip_bias_std);
  slip_bias_[1] = rng_.normal(config_.slip_bias_std);
  placement_ = goal.placement;
  buildWorld();
  resetRobot(goal.manipulator.start);
}

SimWorld::~SimWorld() = default;

void SimWorld::buildWorld()
{
  const auto& env = model_->goal().environment;
  const double t = env.wall_thickness, h = env.wall_height;
  const double x0 = env.bounds.min[0], y0 = env.bounds.min[1];
  const double x1 = env.bounds.max[0], y1 = env.bounds.max[1];
  const double w = x1 - x0 + 2 * t, l = y1 - y0 + 2 * t;
  collision_->addBox("floor", {{w + 2, l + 2, 0.1}}, {(x0 + x1) / 2, (y0 + y1) / 2, -0.05, 0},
                     GROUP_STATIC);
  collision_->addBox("wall south", {{w, t, h}}, {(x0 + x1) / 2, y0 - t / 2, h / 2, 0},
                     GROUP_STATIC);
  collision_->addBox("wall north", {{w, t, h}}, {(x0 + x1) / 2, y1 + t / 2, h / 2, 0},
                     GROUP_STATIC);
  collision_->addBox("wall west", {{t, l, h}}, {x0 - t / 2, (y0 + y1) / 2, h / 2, 0}, GROUP_STATIC);
  collision_->addBox("wall east", {{t, l, h}}, {x1 + t / 2, (y0 + y1) / 2, h / 2, 0}, GROUP_STATIC);
  for (const auto& o : env.obstacles)
    addObstacle(o);
  components_.resize(model_->size());
  for (int i = 0; i < model_->size(); ++i)
  {
    const auto& c = model_->component(i);
    ComponentState& s = components_[i];
    s.location = ComponentLocation::STORED;
    s.pose = {c.storage.x, c.storage.y, c.size[2] / 2 + 1e-3, c.storage.yaw};
    s.body = collision_->addBox("component " + c.id, c.size, s.pose, GROUP_COMPONENT);
  }
  const auto& fp = model_->goal().manipulator.footprint;
  robot_body_ =
      collision_->addBox("robot base", {{fp[0], fp[1], asm_planner::ROBOT_HEIGHT - 0.02}},
                         {0, 0, 0.02 + (asm_planner::ROBOT_HEIGHT - 0.02) / 2, 0}, GROUP_ROBOT);
}

int SimWorld::addObstacle(const asm_planner::ObstacleSpec& o)
{
  return collision_->addBox("obstacle " + o.id, {{o.size[0], o.size[1], o.height}},
                            {o.center[0], o.center[1], o.height / 2, o.yaw}, GROUP_STATIC);
}

void SimWorld::resetRobot(const Pose2D& pose)
{
  truth_ = pose;
  odom_ = pose;
  belief_std_ = belief_travel_ = 0.0;
  v_cmd_ = w_cmd_ = v_actual_ = w_actual_ = 0.0;
  BodyPose p = collision_->pose(robot_body_);
  collision_->setPose(robot_body_, {pose.x, pose.y, p.z, pose.yaw});
  updateCarried();
}

int SimWorld::componentIndex(const std::string& id) const
{
  return model_->indexOf(id);
}

void SimWorld::setComponentPose(int c, const BodyPose& pose)
{
  components_[c].pose = pose;
  collision_->setPose(components_[c].body, pose);
}

BodyPose SimWorld::structureToWorld(const std::array<double, 4>& pose) const
{
  const double c = std::cos(placement_.yaw), s = std::sin(placement_.yaw);
  return {placement_.x + c * pose[0] - s * pose[1], placement_.y + s * pose[0] + c * pose[1],
          pose[2], wrapAngle(placement_.yaw + pose[3])};
}

std::vector<int> SimWorld::robotContacts(const Pose2D& pose) const
{
  const int mask = GROUP_STATIC | GROUP_COMPONENT;
  std::vector<int> ignore{robot_body_};
  if (carried_ >= 0)
    ignore.push_back(components_[carried_].body);
  const BodyPose base = collision_->pose(robot_body_);
  std::vector<int> hits = collision_->overlaps(collision_->size(robot_body_),
                                               {pose.x, pose.y, base.z, pose.yaw}, mask, ignore);
  if (carried_ >= 0)
  {
    const auto& c = model_->component(carried_);
    const double d = model_->goal().manipulator.approach_standoff;
    const BodyPose cp{pose.x + d * std::cos(pose.yaw), pose.y + d * std::sin(pose.yaw),
                      components_[carried_].pose.z, pose.yaw + carried_yaw_};
    const double m = 2 * asm_planner::CARRY_MARGIN;
    // As in the planner, the carried component may touch the installed components it is about
    // to be connected to (docking against them is how it is installed).
    std::vector<int> carried_ignore = ignore;
    for (int n : model_->neighbours(carried_))
      if (components_[n].location == ComponentLocation::INSTALLED)
        carried_ignore.push_back(components_[n].body);
    for (int b : collision_->overlaps({{c.size[0] - m, c.size[1] - m, c.size[2] - m}}, cp, mask,
                                      carried_ignore))
      hits.push_back(b);
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  return hits;
}

void SimWorld::updateCarried()
{
  if (carried_ < 0)
    return;
  const double d = model_->goal().manipulator.approach_standoff;
  setComponentPose(carried_,
                   {truth_.x + d * std::cos(truth_.yaw), truth_.y + d * std::sin(truth_.yaw),
                    components_[carried_].pose.z, wrapAngle(truth_.yaw + carried_yaw_)});
}

const BehaviourState& SimWorld::begin(BehaviourKind kind)
{
  if (state_.running())
    finish(ResultCode::PREEMPTED, std::string("preempted by ") + behaviourName(kind));
  goto_.reset();
  timed_.reset();
  previous_ = state_;
  state_ = BehaviourState();
  state_.kind = kind;
  state_.status = BehaviourStatus::RUNNING;
  state_.started = time_;
  state_.message = "running";
  if (estopActive())
    finish(ResultCode::ESTOP, "emergency stop active");
  return state_;
}

void SimWorld::finish(ResultCode code, const std::string& message)
{
  if (!state_.running())
    return;
  state_.status =
      code == ResultCode::SUCCESS ? BehaviourStatus::SUCCEEDED : BehaviourStatus::FAILED;
  state_.code = code;
  state_.message = message;
  if (code == ResultCode::SUCCESS)
    state_.progress = 1.0;
  goto_.reset();
  timed_.reset();
}

void SimWorld::preempt()
{
  finish(ResultCode::PREEMPTED, "preempted");
}

void SimWorld::step(double dt)
{
  if (!(dt > 0.0))
    return;
  ++step_count_;
  if (state_.running())
    ++behaviour_steps_;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / config_.max_substep - 1e-9)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i)
    substep(h);
}

void SimWorld::substep(double h)
{
  updateFaults();
  if (estopActive())
  {
    v_cmd_ = w_cmd_ = v_actual_ = w_actual_ = 0.0;
    finish(ResultCode::ESTOP, "emergency stop");
  }
  else if (state_.running() && state_.kind == BehaviourKind::GOTO)
    stepGoto(h);
  else
  {
    if (v_cmd_ != 0.0 || w_cmd_ != 0.0)
      driveBase(0.0, 0.0, h);
    if (state_.running() && state_.kind == BehaviourKind::REPOSITION)
      stepReposition(h);
    else if (state_.running())
      stepTimed(h);
  }
  time_ += h;
}

const BehaviourState& SimWorld::runUntilDone(double dt, double max_time)
{
  const double end = time_ + max_time;
  while (state_.running() && time_ < end)
    step(dt);
  return state_;
}

Marker SimWorld::marker(int id) const
{
  const int c = id / asm_planner::MARKERS_PER_COMPONENT;
  const int side = id % asm_planner::MARKERS_PER_COMPONENT;
  const auto& size = model_->component(c).size;
  const BodyPose& p = components_[c].pose;
  static const double dirs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const double lx = dirs[side][0] * size[0] / 2, ly = dirs[side][1] * size[1] / 2;
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw);
  Marker m;
  m.id = id;
  m.position = {{p.x + cy * lx - sy * ly, p.y + sy * lx + cy * ly, p.z}};
  m.normal = {{cy * dirs[side][0] - sy * dirs[side][1], sy * dirs[side][0] + cy * dirs[side][1]}};
  return m;
}

std::array<double, 3> SimWorld::cameraPosition(const Pose2D& pose) const
{
  const double d = model_->goal().manipulator.footprint[0] / 2 + 0.02;
  return {
      {pose.x + d * std::cos(pose.yaw), pose.y + d * std::sin(pose.yaw), config_.camera_height}};
}

std::vector<int> SimWorld::visibleMarkers(const std::vector<int>& ids) const
{
  std::vector<int> seen;
  const auto cam = cameraPosition(truth_);
  const int n = model_->size() * asm_planner::MARKERS_PER_COMPONENT;
  for (int id : ids)
  {
    if (id < 0 || id >= n)
      continue;
    const Marker m = marker(id);
    const double dx = m.position[0] - cam[0], dy = m.position[1] - cam[1];
    const double dz = m.position[2] - cam[2];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (dist > config_.camera_range || dist < 1e-6)
      continue;
    if (std::fabs(wrapAngle(std::atan2(dy, dx) - truth_.yaw)) > config_.camera_fov / 2)
      continue;
    // Facing the camera: the face is seen at less than ~84 degrees from its normal.
    const double planar = std::hypot(dx, dy);
    if (planar < 1e-6 || -(m.normal[0] * dx + m.normal[1] * dy) / planar < 0.1)
      continue;
    const std::array<double, 3> end{
        {m.position[0] + 0.01 * m.normal[0], m.position[1] + 0.01 * m.normal[1], m.position[2]}};
    if (collision_->rayTest(cam, end, GROUP_ALL, {robot_body_}) < 0)
      seen.push_back(id);
  }
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  return seen;
}

}  // namespace asm_sim
