/// @file faults.cpp
/// Fault injection: triggers, the change each fault makes to the world, expiry.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "asm_planner/plan.h"
#include "sim_internal.h"

namespace asm_sim
{
namespace
{
constexpr double AHEAD_CLEAR = 0.3;  ///< an obstacle ahead: never closer to the robot or its load

const char* const FAULT_NAMES[] = {"TRANSIENT_OBSTACLE",   "PERMANENT_OBSTACLE", "WHEEL_STALL",
                                   "MARKERS_OCCLUDED",     "GRASP_FAILURE",      "DROP_IN_TRANSIT",
                                   "MISALIGNED_PLACEMENT", "BRACE_FAILURE",      "ESTOP"};

double param(const Fault& f, const char* name, double fallback)
{
  const auto it = f.params.find(name);
  return it == f.params.end() ? fallback : it->second;
}
}  // namespace

const char* faultTypeName(FaultType type)
{
  return FAULT_NAMES[static_cast<int>(type)];
}

bool faultTypeFromName(const std::string& name, FaultType& type)
{
  for (int i = 0; i <= static_cast<int>(FaultType::ESTOP); ++i)
    if (name == FAULT_NAMES[i])
    {
      type = static_cast<FaultType>(i);
      return true;
    }
  return false;
}

int SimWorld::injectFault(const Fault& fault)
{
  FaultRecord r;
  r.id = static_cast<int>(faults_.size());
  r.fault = fault;
  r.injected = time_;
  faults_.push_back(r);
  return r.id;
}

bool SimWorld::estopActive() const
{
  return estop_;
}

void SimWorld::clearEstop()
{
  estop_ = false;
  for (auto& r : faults_)
    if (r.fault.type == FaultType::ESTOP && r.fired)
      r.expired = true;
}

bool SimWorld::faultActive(FaultType type) const
{
  for (const auto& r : faults_)
    if (r.fault.type == type && r.fired && !r.expired)
      return true;
  return false;
}

bool SimWorld::consumeFault(FaultType type, int component, FaultRecord** record)
{
  for (auto& r : faults_)
  {
    if (r.fault.type != type || !r.fired || r.expired)
      continue;
    if (!r.fault.target.empty() &&
        (component < 0 || model_->component(component).id != r.fault.target))
      continue;
    if (r.fault.duration <= 0.0)
      r.expired = true;  // a one-shot fault
    r.applied = true;
    if (r.effect.empty())
      r.effect = std::string(faultTypeName(type)) + " made the behaviour fail";
    *record = &r;
    return true;
  }
  return false;
}

void SimWorld::fireWhenReady(FaultRecord& r)
{
  const Fault& f = r.fault;
  const bool placed_ahead =
      (f.type == FaultType::TRANSIENT_OBSTACLE || f.type == FaultType::PERMANENT_OBSTACLE) &&
      !(f.params.count("x") && f.params.count("y"));
  // An obstacle "on the path ahead" needs a path: ahead of a robot at rest it would test nothing
  // (or stand where the next drive turns, blocking the step for good). A path whose rest is
  // shorter than the distance has no room for it: its goal is under or beside the robot (in
  // truth, which may be off the goal the robot believes it has reached), and an obstacle there
  // would overlap the robot itself.
  if (placed_ahead && !(goto_ && state_.running() && obstacleAhead(f)))
    r.armed = true;
  else
    fire(r);
}

void SimWorld::fireNextBehaviourFaults(BehaviourKind kind)
{
  for (auto& r : faults_)
    if (!r.fired && !r.armed && r.fault.trigger == FaultTrigger::NEXT_BEHAVIOUR &&
        r.fault.behaviour == kind)
      fireWhenReady(r);
}

void SimWorld::updateFaults()
{
  for (auto& r : faults_)
  {
    if (r.fired)
      continue;
    const Fault& f = r.fault;
    if (r.armed || f.trigger == FaultTrigger::NOW ||
        (f.trigger == FaultTrigger::AT_STEP && step_count_ >= f.at_step) ||
        (f.trigger == FaultTrigger::AT_BEHAVIOUR_STEP && behaviour_steps_ >= f.at_step) ||
        (f.trigger == FaultTrigger::AFTER_TIME && time_ >= r.injected + f.after - 1e-9))
      fireWhenReady(r);
  }
  for (auto& r : faults_)
  {
    if (!r.fired || r.expired)
      continue;
    const Fault& f = r.fault;
    double duration = f.duration;
    if (f.type == FaultType::TRANSIENT_OBSTACLE && duration <= 0.0)
      duration = 3.0;
    if (f.type == FaultType::DROP_IN_TRANSIT)
    {
      // In transit: while a Goto carries it. A drop between behaviours (just after the grasp)
      // would end no behaviour, and the executive would drive on believing it holds it.
      if (carried_ >= 0 && goto_ && state_.running() &&
          (f.target.empty() || f.target == model_->component(carried_).id) &&
          time_ >= r.fire_time + param(f, "delay", 0.0) - 1e-9)
        applyDrop(r);
      continue;
    }
    if (f.type == FaultType::PERMANENT_OBSTACLE || duration <= 0.0)
      continue;
    if (time_ >= r.fire_time + duration - 1e-9)
    {
      r.expired = true;
      for (auto it = fault_bodies_.begin(); it != fault_bodies_.end();)
      {
        if (it->first == r.id)
        {
          collision_->remove(it->second);
          it = fault_bodies_.erase(it);
        }
        else
          ++it;
      }
      if (f.type == FaultType::ESTOP && !faultActive(FaultType::ESTOP))
        estop_ = false;
      r.effect += "; over";
    }
  }
}

double SimWorld::reachAhead() const
{
  double reach = model_->goal().manipulator.footprint[0] / 2;
  if (carried_ >= 0)
  {
    const auto& c = model_->component(carried_);
    reach = std::max(reach, model_->goal().manipulator.approach_standoff +
                                std::fabs(std::cos(carried_yaw_)) * c.size[0] / 2 +
                                std::fabs(std::sin(carried_yaw_)) * c.size[1] / 2);
  }
  return reach;
}

double SimWorld::aheadDistance(double distance) const
{
  return std::max(distance, reachAhead() + AHEAD_CLEAR);
}

std::optional<Pose2D> SimWorld::obstacleAhead(const Fault& f) const
{
  const double size = param(f, "size", 0.4);
  const double distance = aheadDistance(param(f, "distance", 1.2) + size / 2);
  if (!goto_)
    return Pose2D{truth_.x + distance * std::cos(truth_.yaw),
                  truth_.y + distance * std::sin(truth_.yaw), truth_.yaw};
  const Goto& g = *goto_;
  auto at = [&g](double s)
  {
    for (size_t i = 1; i < g.path.size(); ++i)
      if (s <= g.cumulative[i] + 1e-9)
      {
        const double seg = g.cumulative[i] - g.cumulative[i - 1];
        const double t = seg > 1e-9 ? (s - g.cumulative[i - 1]) / seg : 1.0;
        return Pose2D{g.path[i - 1].x + t * (g.path[i].x - g.path[i - 1].x),
                      g.path[i - 1].y + t * (g.path[i].y - g.path[i - 1].y),
                      std::atan2(g.path[i].y - g.path[i - 1].y, g.path[i].x - g.path[i - 1].x)};
      }
    return g.path.back();
  };
  auto from_robot = [this](const Pose2D& p) { return std::hypot(p.x - truth_.x, p.y - truth_.y); };
  // `distance` along the path and as the crow flies: a path that backs out and turns comes
  // back past the robot.
  for (double s = g.s + distance; s <= g.length + 1e-9; s += 0.05)
    if (from_robot(at(s)) >= distance)
      return at(s);
  // Past the end of a short path: on the goal, unless the goal is so near the robot (in truth,
  // which may be off the goal it believes it has reached) that the box would overlap it or what
  // it carries, whichever way it turns.
  const auto& fp = model_->goal().manipulator.footprint;
  const double around = std::max(std::hypot(fp[0], fp[1]) / 2, reachAhead());
  const Pose2D goal = at(g.length);
  if (from_robot(goal) >= around + AHEAD_CLEAR + size / 2)
    return goal;
  return std::nullopt;
}

void SimWorld::fire(FaultRecord& r)
{
  r.fired = true;
  r.fire_time = time_;
  const Fault& f = r.fault;
  std::ostringstream eff;
  eff.precision(3);
  switch (f.type)
  {
    case FaultType::TRANSIENT_OBSTACLE:
    case FaultType::PERMANENT_OBSTACLE:
    {
      const double size = param(f, "size", 0.4), height = param(f, "height", 1.0);
      std::optional<Pose2D> at;
      if (f.params.count("x") && f.params.count("y"))
        at = Pose2D{f.params.at("x"), f.params.at("y"), 0.0};
      else
        at = obstacleAhead(f);  // fireWhenReady() waits until there is room for it
      if (!at)
        throw std::logic_error("fault " + std::to_string(r.id) + ": no room ahead to place it");
      const int body =
          collision_->addBox("fault obstacle " + std::to_string(r.id), {{size, size, height}},
                             {at->x, at->y, height / 2, at->yaw}, GROUP_STATIC);
      if (f.type == FaultType::TRANSIENT_OBSTACLE)
        fault_bodies_.emplace_back(r.id, body);
      // Millimetres: the campaign checks after the fact what the box cut off.
      eff << "obstacle " << size << " m at (" << std::fixed << std::setprecision(3) << at->x << ", "
          << at->y << "), yaw " << at->yaw;
      r.applied = true;
      break;
    }
    case FaultType::WHEEL_STALL:
      eff << "wheels stalled";
      r.applied = true;
      break;
    case FaultType::MARKERS_OCCLUDED:
    {
      std::vector<int> ids;
      const int c = f.target.empty() ? -1 : componentIndex(f.target);
      if (c >= 0)
        for (int k = 0; k < asm_planner::MARKERS_PER_COMPONENT; ++k)
          ids.push_back(c * asm_planner::MARKERS_PER_COMPONENT + k);
      else if (timed_ && timed_->kind == BehaviourKind::ALIGN)
        ids = timed_->align.markers;
      else
        for (int k = 0; k < model_->size() * asm_planner::MARKERS_PER_COMPONENT; ++k)
          ids.push_back(k);
      addOccluders(r, ids);
      eff << ids.size() << " markers occluded";
      r.applied = true;
      break;
    }
    case FaultType::GRASP_FAILURE:
    case FaultType::MISALIGNED_PLACEMENT:
    case FaultType::BRACE_FAILURE:
      eff << "armed";
      break;
    case FaultType::DROP_IN_TRANSIT:
      eff << "armed";
      break;
    case FaultType::ESTOP:
      estop_ = true;
      v_cmd_ = w_cmd_ = v_actual_ = w_actual_ = 0.0;
      finish(ResultCode::ESTOP, "emergency stop (fault " + std::to_string(r.id) + ")");
      eff << "emergency stop";
      r.applied = true;
      break;
  }
  r.effect = eff.str();
}

void SimWorld::applyDrop(FaultRecord& r)
{
  const int c = carried_;
  const auto& comp = model_->component(c);
  ComponentState& s = components_[c];
  carried_ = -1;
  BodyPose p = s.pose;
  p.z = comp.size[2] / 2 + 1e-3;
  s.location = ComponentLocation::DROPPED;
  setComponentPose(c, p);
  collision_->setGroup(s.body, GROUP_COMPONENT);
  r.applied = true;
  r.expired = true;
  std::ostringstream eff;
  eff.precision(3);
  eff << comp.id << " fell to the floor at (" << p.x << ", " << p.y << ")";
  r.effect = eff.str();
  finish(ResultCode::DROPPED, comp.id + " dropped in transit");
}

void SimWorld::addOccluders(FaultRecord& r, const std::vector<int>& markers)
{
  const int n = model_->size() * asm_planner::MARKERS_PER_COMPONENT;
  for (int id : markers)
  {
    if (id < 0 || id >= n)
      continue;
    const Marker m = marker(id);
    const int c = id / asm_planner::MARKERS_PER_COMPONENT;
    const auto& size = model_->component(c).size;
    const double face = (id % 2 == 0 ? size[1] : size[0]) + 0.1;
    const double yaw = std::atan2(m.normal[1], m.normal[0]);
    const int body = collision_->addBox("occluder of marker " + std::to_string(id),
                                        {{0.02, face, size[2] + 0.1}},
                                        {m.position[0] + 0.06 * m.normal[0],
                                         m.position[1] + 0.06 * m.normal[1], m.position[2], yaw},
                                        GROUP_OCCLUDER);
    fault_bodies_.emplace_back(r.id, body);
  }
}

}  // namespace asm_sim
