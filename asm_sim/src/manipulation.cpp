/// @file manipulation.cpp
/// The timed behaviours: Manipulate (grasp, place / install, return, release), Brace (and
/// release), Reposition (the crane moves the braced structure) and Align (markers -> odometry).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "asm_planner/motion_world.h"
#include "sim_internal.h"

namespace asm_sim
{
namespace
{
bool inside(const asm_planner::Rect& r, double x, double y)
{
  return x >= r.min[0] - 1e-9 && x <= r.max[0] + 1e-9 && y >= r.min[1] - 1e-9 &&
         y <= r.max[1] + 1e-9;
}

std::string fmt(double x, double y)
{
  std::ostringstream s;
  s.precision(3);
  s << "(" << x << ", " << y << ")";
  return s.str();
}
}  // namespace

const BehaviourState& SimWorld::startAlign(const AlignRequest& request)
{
  begin(BehaviourKind::ALIGN);
  if (!state_.running())
    return state_;
  timed_.reset(new Timed);
  timed_->kind = BehaviourKind::ALIGN;
  timed_->duration = config_.align_time;
  timed_->align = request;
  fireNextBehaviourFaults(BehaviourKind::ALIGN);
  return state_;
}

const BehaviourState& SimWorld::startManipulate(const ManipulateRequest& request)
{
  begin(BehaviourKind::MANIPULATE);
  if (!state_.running())
    return state_;
  const int c = request.component;
  if (c < 0 || c >= model_->size())
  {
    finish(ResultCode::GRASP_FAILED, "manipulate: no component " + std::to_string(c));
    return state_;
  }
  const std::string& id = model_->component(c).id;
  std::string problem;
  double duration = config_.place_time;
  switch (request.action)
  {
    case ManipulateAction::GRASP:
      problem = checkGrasp(c);
      if (request.approach < 0 ||
          request.approach >= static_cast<int>(model_->component(c).approaches.size()))
        problem = "no approach " + std::to_string(request.approach) + " for " + id;
      duration = config_.grasp_time;
      break;
    case ManipulateAction::PLACE:
    {
      if (carried_ != c)
        problem = "the gripper does not hold " + id;
      else
      {
        const BodyPose t = structureToWorld(request.pose);
        const double d = std::hypot(t.x - odom_.x, t.y - odom_.y);
        if (d > model_->goal().manipulator.reach + 0.05)
        {
          std::ostringstream s;
          s << "install pose " << fmt(t.x, t.y) << " is " << d << " m away, beyond reach "
            << model_->goal().manipulator.reach;
          finish(ResultCode::MISALIGNED, s.str());
          return state_;
        }
      }
      break;
    }
    case ManipulateAction::RETURN:
    {
      const auto& slot = model_->component(c).storage;
      if (carried_ != c)
        problem = "the gripper does not hold " + id;
      else if (std::hypot(slot.x - truth_.x, slot.y - truth_.y) >
               model_->goal().manipulator.reach + 1e-6)
        problem = "slot of " + id + " out of reach";
      duration = config_.release_time;
      break;
    }
    case ManipulateAction::RELEASE:
      if (carried_ != c)
        problem = "the gripper does not hold " + id;
      duration = config_.release_time;
      break;
  }
  if (!problem.empty())
  {
    finish(ResultCode::GRASP_FAILED, problem);
    return state_;
  }
  timed_.reset(new Timed);
  timed_->kind = BehaviourKind::MANIPULATE;
  timed_->duration = duration;
  timed_->manipulate = request;
  fireNextBehaviourFaults(BehaviourKind::MANIPULATE);
  return state_;
}

bool SimWorld::reorientCarried(int approach)
{
  if (carried_ < 0 || approach < 0 ||
      approach >= static_cast<int>(model_->component(carried_).approaches.size()))
    return false;
  carried_yaw_ = asm_planner::MotionWorld::carriedYaw(*model_, carried_, approach);
  updateCarried();
  return true;
}

std::string SimWorld::checkGrasp(int c) const
{
  const auto& comp = model_->component(c);
  const ComponentState& s = components_[c];
  if (carried_ >= 0)
    return "already holding " + model_->component(carried_).id;
  if (s.location == ComponentLocation::INSTALLED)
    return comp.id + " is installed";
  if (braced_ == c)
    return comp.id + " is held by the crane";
  const double d = std::hypot(s.pose.x - truth_.x, s.pose.y - truth_.y);
  std::ostringstream msg;
  msg.precision(3);
  if (d > model_->goal().manipulator.reach + 1e-6)
  {
    msg << comp.id << " at " << fmt(s.pose.x, s.pose.y) << " is " << d << " m away, beyond reach "
        << model_->goal().manipulator.reach;
    return msg.str();
  }
  const double bearing =
      wrapAngle(std::atan2(s.pose.y - truth_.y, s.pose.x - truth_.x) - truth_.yaw);
  if (std::fabs(bearing) > 0.6)
  {
    msg << comp.id << " is not in front of the arm (bearing " << bearing << " rad)";
    return msg.str();
  }
  if (s.location == ComponentLocation::STORED)
  {
    const double dp = std::hypot(comp.pick.x - truth_.x, comp.pick.y - truth_.y);
    const double dy = std::fabs(wrapAngle(comp.pick.yaw - truth_.yaw));
    if (dp > config_.pick_tolerance || dy > config_.pick_yaw_tolerance)
    {
      msg << "base " << dp << " m / " << dy << " rad from the pick pose of " << comp.id
          << " (tolerance " << config_.pick_tolerance << " m / " << config_.pick_yaw_tolerance
          << " rad)";
      return msg.str();
    }
  }
  return {};
}

const BehaviourState& SimWorld::startBrace(const BraceRequest& request)
{
  begin(BehaviourKind::BRACE);
  if (!state_.running())
    return state_;
  FaultRecord* rec = nullptr;
  if (consumeFault(FaultType::BRACE_FAILURE, request.component, &rec))
  {
    finish(ResultCode::BRACE_FAILED, "crane refuses (fault " + std::to_string(rec->id) + ")");
    return state_;
  }
  if (!request.release)
  {
    const int c = request.component;
    if (c < 0 || c >= model_->size())
    {
      finish(ResultCode::BRACE_FAILED, "brace: no component " + std::to_string(c));
      return state_;
    }
    const ComponentState& s = components_[c];
    if (s.location != ComponentLocation::INSTALLED && s.location != ComponentLocation::MISPLACED)
    {
      finish(ResultCode::BRACE_FAILED, model_->component(c).id + " is not part of the structure");
      return state_;
    }
    if (!inside(model_->goal().crane.workspace, s.pose.x, s.pose.y))
    {
      finish(ResultCode::BRACE_FAILED, model_->component(c).id + " at " + fmt(s.pose.x, s.pose.y) +
                                           " is outside the crane workspace");
      return state_;
    }
  }
  timed_.reset(new Timed);
  timed_->kind = BehaviourKind::BRACE;
  timed_->duration = request.release ? config_.brace_time / 3 : config_.brace_time;
  timed_->brace = request;
  fireNextBehaviourFaults(BehaviourKind::BRACE);
  return state_;
}

const BehaviourState& SimWorld::startReposition(const RepositionRequest& request)
{
  begin(BehaviourKind::REPOSITION);
  if (!state_.running())
    return state_;
  FaultRecord* rec = nullptr;
  const double d = std::hypot(request.dx, request.dy);
  const auto& crane = model_->goal().crane;
  std::ostringstream msg;
  if (consumeFault(FaultType::BRACE_FAILURE, braced_, &rec))
    msg << "crane refuses (fault " << rec->id << ")";
  else if (braced_ < 0)
    msg << "nothing braced";
  else if (d > crane.max_reposition + 1e-9)
    msg << "reposition by " << d << " m exceeds the crane's limit " << crane.max_reposition;
  // The offset is from the structure's placement, not from where the last reposition left it:
  // the crane holds the structure at its placement shifted by the closing joint's misalignment.
  // (Added up, a 6 x 6 lattice's 36 cell closings walked the structure 25 cm off the place the
  // planner's drives were planned round.)
  const Pose2D& home = model_->goal().placement;
  RepositionRequest move = request;
  move.dx = home.x + request.dx - placement_.x;
  move.dy = home.y + request.dy - placement_.y;
  if (msg.str().empty() && braced_ >= 0)
  {
    const BodyPose& p = components_[braced_].pose;
    if (!inside(crane.workspace, p.x + move.dx, p.y + move.dy))
      msg << "hook would leave the crane workspace at " << fmt(p.x + move.dx, p.y + move.dy);
  }
  if (!msg.str().empty())
  {
    finish(ResultCode::BRACE_FAILED, msg.str());
    return state_;
  }
  timed_.reset(new Timed);
  timed_->kind = BehaviourKind::REPOSITION;
  timed_->duration = std::hypot(move.dx, move.dy) / config_.crane_speed;
  timed_->reposition = move;
  fireNextBehaviourFaults(BehaviourKind::REPOSITION);
  return state_;
}

void SimWorld::stepTimed(double h)
{
  Timed& t = *timed_;
  t.elapsed += h;
  state_.progress = t.duration > 0 ? std::min(0.99, t.elapsed / t.duration) : 0.99;
  if (t.elapsed + 1e-9 < t.duration)
    return;
  switch (t.kind)
  {
    case BehaviourKind::ALIGN:
      completeAlign();
      break;
    case BehaviourKind::MANIPULATE:
      completeManipulate();
      break;
    case BehaviourKind::BRACE:
      completeBrace();
      break;
    default:
      finish(ResultCode::SUCCESS, "done");
      break;
  }
}

void SimWorld::completeAlign()
{
  const AlignRequest& r = timed_->align;
  const std::vector<int> seen = visibleMarkers(r.markers);
  std::ostringstream ids;
  for (int id : seen)
    ids << " " << id;
  if (static_cast<int>(seen.size()) < r.min_visible)
  {
    std::ostringstream msg;
    msg << "saw " << seen.size() << " of " << r.markers.size() << " requested markers (need "
        << r.min_visible << "):" << ids.str();
    finish(ResultCode::MARKERS_NOT_VISIBLE, msg.str());
    return;
  }
  odom_.x = truth_.x + rng_.normal(config_.align_residual);
  odom_.y = truth_.y + rng_.normal(config_.align_residual);
  odom_.yaw = wrapAngle(truth_.yaw + rng_.normal(config_.align_residual / 5));
  belief_std_ = config_.align_residual;
  belief_travel_ = 0.0;
  finish(ResultCode::SUCCESS, "odometry corrected with markers" + ids.str());
}

void SimWorld::completeManipulate()
{
  const ManipulateRequest r = timed_->manipulate;
  const int c = r.component;
  const auto& comp = model_->component(c);
  ComponentState& s = components_[c];
  FaultRecord* rec = nullptr;
  switch (r.action)
  {
    case ManipulateAction::GRASP:
    {
      const std::string problem = checkGrasp(c);
      if (!problem.empty())
      {
        finish(ResultCode::GRASP_FAILED, problem);
        return;
      }
      if (consumeFault(FaultType::GRASP_FAILURE, c, &rec))
      {
        // The gripper slips: the component is knocked within its slot.
        const double off =
            rec->fault.params.count("offset") ? rec->fault.params.at("offset") : 0.03;
        const double a = 2.0 * M_PI * rng_.uniform();
        BodyPose p = s.pose;
        p.x += off * std::cos(a);
        p.y += off * std::sin(a);
        setComponentPose(c, p);
        rec->applied = true;
        rec->effect = comp.id + " knocked by " + std::to_string(off) + " m";
        finish(ResultCode::GRASP_FAILED, "gripper slipped off " + comp.id);
        return;
      }
      carried_ = c;
      carried_yaw_ = asm_planner::MotionWorld::carriedYaw(*model_, c, r.approach);
      s.location = ComponentLocation::CARRIED;
      // Carried at its installed height, or lifted over the structure (carry_height).
      const double lift = model_->goal().manipulator.carry_height;
      s.pose.z = lift > 0.0 ? lift + comp.size[2] / 2 + 1e-3 : comp.center[2];
      collision_->setGroup(s.body, GROUP_ROBOT);
      updateCarried();
      finish(ResultCode::SUCCESS, "holding " + comp.id);
      return;
    }
    case ManipulateAction::PLACE:
    {
      // The arm puts it where the target is relative to where the robot believes it stands.
      const BodyPose target = structureToWorld(r.pose);
      const double c0 = std::cos(odom_.yaw), s0 = std::sin(odom_.yaw);
      const double rx = c0 * (target.x - odom_.x) + s0 * (target.y - odom_.y);
      const double ry = -s0 * (target.x - odom_.x) + c0 * (target.y - odom_.y);
      const double ryaw = wrapAngle(target.yaw - odom_.yaw);
      const double c1 = std::cos(truth_.yaw), s1 = std::sin(truth_.yaw);
      BodyPose put{truth_.x + c1 * rx - s1 * ry + rng_.normal(config_.place_noise),
                   truth_.y + s1 * rx + c1 * ry + rng_.normal(config_.place_noise), target.z,
                   wrapAngle(truth_.yaw + ryaw)};
      if (consumeFault(FaultType::MISALIGNED_PLACEMENT, c, &rec))
      {
        const auto& prm = rec->fault.params;
        put.x += prm.count("dx") ? prm.at("dx") : 0.1;
        put.y += prm.count("dy") ? prm.at("dy") : 0.0;
        put.yaw = wrapAngle(put.yaw + (prm.count("dyaw") ? prm.at("dyaw") : 0.0));
        rec->applied = true;
        rec->effect = comp.id + " placed offset";
      }
      const double err = std::hypot(put.x - target.x, put.y - target.y);
      // Nodes look the same every quarter turn, beams every half turn.
      const double period = comp.kind == asm_planner::ComponentKind::NODE ? M_PI / 2 : M_PI;
      const double yaw_err = std::fabs(std::remainder(put.yaw - target.yaw, period));
      carried_ = -1;
      collision_->setGroup(s.body, GROUP_COMPONENT);
      std::ostringstream msg;
      msg.precision(3);
      if (err > config_.install_tolerance || yaw_err > config_.install_yaw_tolerance)
      {
        s.location = ComponentLocation::MISPLACED;
        setComponentPose(c, put);
        msg << comp.id << " put at " << fmt(put.x, put.y) << ", " << err << " m / " << yaw_err
            << " rad from its install pose (tolerance " << config_.install_tolerance << " m / "
            << config_.install_yaw_tolerance << " rad)";
        finish(ResultCode::MISALIGNED, msg.str());
        return;
      }
      s.location = ComponentLocation::INSTALLED;  // the connectors pull it home
      setComponentPose(c, target);
      msg << comp.id << " installed (error " << err << " m); connected to";
      for (const auto& other : r.connections)
      {
        const int o = componentIndex(other);
        if (o < 0 || components_[o].location != ComponentLocation::INSTALLED)
          continue;
        connections_.emplace_back(std::min(c, o), std::max(c, o));
        msg << " " << other;
      }
      finish(ResultCode::SUCCESS, msg.str());
      return;
    }
    case ManipulateAction::RETURN:
    case ManipulateAction::RELEASE:
    {
      carried_ = -1;
      collision_->setGroup(s.body, GROUP_COMPONENT);
      if (r.action == ManipulateAction::RETURN)
      {
        s.location = ComponentLocation::STORED;
        setComponentPose(
            c, {comp.storage.x, comp.storage.y, comp.size[2] / 2 + 1e-3, comp.storage.yaw});
        finish(ResultCode::SUCCESS, comp.id + " back in its slot");
      }
      else
      {
        s.location = ComponentLocation::DROPPED;
        BodyPose p = s.pose;
        p.z = comp.size[2] / 2 + 1e-3;
        setComponentPose(c, p);
        finish(ResultCode::SUCCESS, comp.id + " released on the floor");
      }
      return;
    }
  }
}

void SimWorld::completeBrace()
{
  const BraceRequest& r = timed_->brace;
  if (r.release)
  {
    braced_ = -1;
    finish(ResultCode::SUCCESS, "brace released");
    return;
  }
  braced_ = r.component;
  finish(ResultCode::SUCCESS, "crane holds " + model_->component(r.component).id);
}

void SimWorld::stepReposition(double h)
{
  Timed& t = *timed_;
  const double total = std::hypot(t.reposition.dx, t.reposition.dy);
  const double inc = std::min(config_.crane_speed * h, total - t.moved);
  const double ux = total > 0 ? t.reposition.dx / total : 0.0;
  const double uy = total > 0 ? t.reposition.dy / total : 0.0;
  auto shift = [&](double d)
  {
    for (size_t i = 0; i < components_.size(); ++i)
    {
      const auto loc = components_[i].location;
      if (loc != ComponentLocation::INSTALLED && loc != ComponentLocation::MISPLACED)
        continue;
      BodyPose p = components_[i].pose;
      p.x += ux * d;
      p.y += uy * d;
      setComponentPose(static_cast<int>(i), p);
    }
    placement_.x += ux * d;
    placement_.y += uy * d;
  };
  if (inc > 0)
  {
    shift(inc);
    if (!robotContacts(truth_).empty())
    {
      shift(-inc);
      finish(ResultCode::COLLISION_STOP, "the moving structure would hit the robot");
      return;
    }
    t.moved += inc;
  }
  state_.progress = total > 0 ? std::min(0.99, t.moved / total) : 0.99;
  if (t.moved >= total - 1e-9)
  {
    std::ostringstream msg;
    msg << "structure moved by (" << t.reposition.dx << ", " << t.reposition.dy << ")";
    finish(ResultCode::SUCCESS, msg.str());
  }
}

}  // namespace asm_sim
