/// @file sim_ros.cpp
#include "sim_ros.h"

#include <algorithm>
#include <cmath>

#include "asm_sim/fault_io.h"
#include "asm_sim/sim_report.h"

namespace asm_sim
{
namespace
{
void setYaw(geometry_msgs::Quaternion& q, double yaw)
{
  q.x = 0.0;
  q.y = 0.0;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
}

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

std_msgs::ColorRGBA locationColour(ComponentLocation location)
{
  switch (location)
  {
    case ComponentLocation::STORED:
      return rgba(0.6f, 0.6f, 0.6f);
    case ComponentLocation::CARRIED:
      return rgba(1.0f, 0.8f, 0.0f);
    case ComponentLocation::INSTALLED:
      return rgba(0.1f, 0.8f, 0.2f);
    case ComponentLocation::MISPLACED:
      return rgba(1.0f, 0.4f, 0.0f);
    case ComponentLocation::DROPPED:
      return rgba(0.9f, 0.1f, 0.1f);
  }
  return rgba(1, 1, 1);
}

bool startsWith(const std::string& s, const char* prefix)
{
  return s.rfind(prefix, 0) == 0;
}

visualization_msgs::Marker cube(const std::string& ns, int id, const BodyPose& pose,
                                const std::array<double, 3>& size, const std_msgs::ColorRGBA& c,
                                const ros::Time& stamp)
{
  visualization_msgs::Marker m;
  m.header.frame_id = WORLD_FRAME;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = visualization_msgs::Marker::CUBE;
  m.action = visualization_msgs::Marker::ADD;
  m.pose = toMsg(pose);
  m.scale.x = size[0];
  m.scale.y = size[1];
  m.scale.z = size[2];
  m.color = c;
  return m;
}
}  // namespace

geometry_msgs::Pose2D toMsg(const Pose2D& pose)
{
  geometry_msgs::Pose2D p;
  p.x = pose.x;
  p.y = pose.y;
  p.theta = pose.yaw;
  return p;
}

Pose2D fromMsg(const geometry_msgs::Pose2D& pose)
{
  return {pose.x, pose.y, pose.theta};
}

geometry_msgs::Pose toMsg(const BodyPose& pose)
{
  geometry_msgs::Pose p;
  p.position.x = pose.x;
  p.position.y = pose.y;
  p.position.z = pose.z;
  setYaw(p.orientation, pose.yaw);
  return p;
}

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::TransformStamped transformMsg(const Pose2D& pose, const std::string& parent,
                                             const std::string& child, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = pose.x;
  t.transform.translation.y = pose.y;
  t.transform.translation.z = 0.0;
  setYaw(t.transform.rotation, pose.yaw);
  return t;
}

GotoRequest gotoRequest(const asm_msgs::GotoGoal& goal)
{
  GotoRequest r;
  for (const auto& w : goal.waypoints)
    r.waypoints.push_back(fromMsg(w));
  return r;
}

AlignRequest alignRequest(const asm_msgs::AlignGoal& goal)
{
  AlignRequest r;
  r.markers.assign(goal.markers.begin(), goal.markers.end());
  return r;
}

bool manipulateRequest(const asm_msgs::ManipulateGoal& goal, const SimWorld& world,
                       ManipulateRequest& request, std::string& error)
{
  request = ManipulateRequest();
  request.component = resolveComponent(world.model(), goal.component, goal.component_id, error);
  if (request.component < 0)
  {
    error = "manipulate: " + error;
    return false;
  }
  switch (goal.operation)
  {
    case asm_msgs::ManipulateGoal::GRASP:
      request.action = ManipulateAction::GRASP;
      request.approach = 0;
      return true;
    case asm_msgs::ManipulateGoal::INSTALL:
      request.action = ManipulateAction::PLACE;
      request.pose = {{goal.install_pose.position.x, goal.install_pose.position.y,
                       goal.install_pose.position.z, yawOf(goal.install_pose.orientation)}};
      request.connections = goal.connections;
      return true;
    case asm_msgs::ManipulateGoal::PLACE:
      request.action = ManipulateAction::RETURN;
      return true;
    default:
      error = "manipulate: unknown operation " + std::to_string(goal.operation) +
              " (GRASP=0, INSTALL=1, PLACE=2)";
      return false;
  }
}

bool braceRequest(const asm_msgs::BraceGoal& goal, const SimWorld& world, BraceRequest& request,
                  std::string& error)
{
  request = BraceRequest();
  request.release = goal.release;
  if (goal.release && goal.component < 0 && goal.component_id.empty())
    return true;  // let go of whatever is braced
  request.component = resolveComponent(world.model(), goal.component, goal.component_id, error);
  if (request.component < 0 && !goal.release)
  {
    error = "brace: " + error;
    return false;
  }
  return true;
}

RepositionRequest repositionRequest(const asm_msgs::RepositionGoal& goal)
{
  RepositionRequest r;
  r.dx = goal.dx;
  r.dy = goal.dy;
  return r;
}

asm_msgs::BehaviourOutcome outcomeMsg(const BehaviourState& state)
{
  asm_msgs::BehaviourOutcome o;
  o.code = static_cast<uint8_t>(outcomeCode(state.code, state.kind));
  o.name = outcomeName(o.code);
  o.message = state.message;
  return o;
}

std::vector<asm_msgs::Obstacle> observedObstacles(const SimWorld& world,
                                                  const BehaviourState& state)
{
  std::vector<asm_msgs::Obstacle> out;
  const CollisionWorld& cw = world.collision();
  const int b = state.obstacle_body;
  if (b < 0 || !cw.exists(b) || cw.group(b) != GROUP_STATIC)
    return out;
  const std::string& name = cw.name(b);
  if (startsWith(name, "wall") || name == "floor")
    return out;
  asm_msgs::Obstacle o;
  o.id = startsWith(name, "obstacle ") ? name.substr(9) : name;
  for (char& ch : o.id)
    if (ch == ' ')
      ch = '_';
  const BodyPose p = cw.pose(b);
  o.pose = toMsg(BodyPose{p.x, p.y, 0.0, p.yaw});
  o.size.x = cw.size(b)[0];
  o.size.y = cw.size(b)[1];
  o.size.z = cw.size(b)[2];
  out.push_back(o);
  return out;
}

geometry_msgs::Pose2D finalPose(const SimWorld& world, BehaviourKind kind)
{
  if ((kind == BehaviourKind::BRACE || kind == BehaviourKind::REPOSITION) && world.braced() >= 0)
  {
    const BodyPose& p = world.component(world.braced()).pose;
    return toMsg(Pose2D{p.x, p.y, p.yaw});
  }
  return toMsg(world.odomPose());
}

asm_msgs::SimState stateMsg(const SimWorld& world, const ros::Time& stamp)
{
  asm_msgs::SimState s;
  s.header.stamp = stamp;
  s.header.frame_id = WORLD_FRAME;
  s.step = world.stepCount();
  s.true_pose = toMsg(world.truePose());
  s.odom_pose = toMsg(world.odomPose());
  const auto& model = world.model();
  s.carried = world.carried() >= 0 ? model.component(world.carried()).id : "";
  s.braced = world.braced() >= 0 ? model.component(world.braced()).id : "";
  s.structure = toMsg(world.structurePlacement());
  for (int i = 0; i < model.size(); ++i)
  {
    const ComponentState& c = world.component(i);
    asm_msgs::SimComponentState m;
    m.id = model.component(i).id;
    m.index = i;
    m.location = static_cast<uint8_t>(c.location);
    m.location_name = locationName(c.location);
    m.pose = toMsg(c.pose);
    m.size.x = model.component(i).size[0];
    m.size.y = model.component(i).size[1];
    m.size.z = model.component(i).size[2];
    s.components.push_back(m);
  }
  for (const auto& [a, b] : world.connections())
  {
    asm_msgs::SimConnection c;
    c.a = model.component(a).id;
    c.b = model.component(b).id;
    s.connections.push_back(c);
  }
  const BehaviourState& b = world.behaviour();
  static const char* const STATUS[] = {"IDLE", "RUNNING", "SUCCEEDED", "FAILED"};
  s.behaviour = behaviourName(b.kind);
  s.behaviour_status = STATUS[static_cast<int>(b.status)];
  s.outcome = outcomeMsg(b);
  s.progress = b.progress;
  s.estop = world.estopActive();
  return s;
}

asm_msgs::SimFaultStatus faultStatusMsg(const SimWorld& world, const ros::Time& stamp)
{
  asm_msgs::SimFaultStatus s;
  s.header.stamp = stamp;
  s.header.frame_id = WORLD_FRAME;
  s.estop = world.estopActive();
  for (const FaultRecord& r : world.faults())
  {
    const asm_lcm::fault_record_t l = toLcm(r, -1);
    asm_msgs::SimFault f;
    f.id = l.id;
    f.type = l.type;
    f.target = l.target;
    f.trigger = l.trigger;
    f.injected = l.injected;
    f.fired = l.fired;
    f.applied = l.applied;
    f.expired = l.expired;
    f.fire_time = l.fire_time;
    f.effect = l.effect;
    s.faults.push_back(f);
  }
  return s;
}

visualization_msgs::MarkerArray worldMarkers(const SimWorld& world, const ros::Time& stamp)
{
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = WORLD_FRAME;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  const CollisionWorld& cw = world.collision();
  const auto& model = world.model();
  // Components by location (their bodies are drawn from the component state below).
  std::vector<int> component_bodies;
  for (int i = 0; i < model.size(); ++i)
  {
    const ComponentState& c = world.component(i);
    component_bodies.push_back(c.body);
    array.markers.push_back(cube("sim_components", i, c.pose, model.component(i).size,
                                 locationColour(c.location), stamp));
  }
  for (int b : cw.bodies())
  {
    const std::string& name = cw.name(b);
    if (name == "floor" || b == world.robotBody() ||
        std::find(component_bodies.begin(), component_bodies.end(), b) != component_bodies.end())
      continue;
    std_msgs::ColorRGBA colour = rgba(0.4f, 0.4f, 0.4f);
    std::string ns = "sim_obstacles";
    if (startsWith(name, "wall"))
    {
      colour = rgba(0.8f, 0.8f, 0.75f, 0.5f);
      ns = "sim_walls";
    }
    else if (startsWith(name, "fault"))
    {
      colour = rgba(1.0f, 0.0f, 0.0f, 0.8f);
      ns = "sim_faults";
    }
    else if (cw.group(b) == GROUP_OCCLUDER)
    {
      colour = rgba(0.6f, 0.0f, 0.8f, 0.6f);
      ns = "sim_faults";
    }
    array.markers.push_back(cube(ns, b, cw.pose(b), cw.size(b), colour, stamp));
  }
  // The robot: truth (solid) and belief (transparent).
  const int rb = world.robotBody();
  array.markers.push_back(
      cube("sim_robot", 0, cw.pose(rb), cw.size(rb), rgba(0.1f, 0.3f, 1.0f), stamp));
  const Pose2D& o = world.odomPose();
  array.markers.push_back(cube("sim_robot", 1, {o.x, o.y, cw.pose(rb).z, o.yaw}, cw.size(rb),
                               rgba(0.1f, 0.3f, 1.0f, 0.3f), stamp));
  // The crane: its workspace outline, and the hook over the braced component.
  const asm_planner::Rect& ws = model.goal().crane.workspace;
  visualization_msgs::Marker outline;
  outline.header = clear.header;
  outline.ns = "sim_crane";
  outline.id = 0;
  outline.type = visualization_msgs::Marker::LINE_STRIP;
  outline.action = visualization_msgs::Marker::ADD;
  outline.pose.orientation.w = 1.0;
  outline.scale.x = 0.03;
  outline.color = rgba(1.0f, 0.5f, 0.0f);
  const double corners[5][2] = {{ws.min[0], ws.min[1]},
                                {ws.max[0], ws.min[1]},
                                {ws.max[0], ws.max[1]},
                                {ws.min[0], ws.max[1]},
                                {ws.min[0], ws.min[1]}};
  for (const auto& c : corners)
  {
    geometry_msgs::Point p;
    p.x = c[0];
    p.y = c[1];
    p.z = 2.5;
    outline.points.push_back(p);
  }
  array.markers.push_back(outline);
  if (world.braced() >= 0)
  {
    const BodyPose& p = world.component(world.braced()).pose;
    array.markers.push_back(cube("sim_crane", 1, {p.x, p.y, (p.z + 2.5) / 2, 0.0},
                                 {{0.02, 0.02, 2.5 - p.z}}, rgba(1.0f, 0.5f, 0.0f), stamp));
  }
  return array;
}

}  // namespace asm_sim
