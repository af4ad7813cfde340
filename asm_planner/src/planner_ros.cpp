#include "planner_ros.h"

#include <algorithm>
#include <cmath>

namespace asm_planner
{
namespace node
{
namespace
{
std_msgs::ColorRGBA color(float r, float g, float b, float a)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

geometry_msgs::Point point(double x, double y, double z)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

/// A marker of `type` in `world`, namespace `ns`, id `id`, identity pose.
visualization_msgs::Marker marker(const std::string& ns, int id, int type, const ros::Time& stamp)
{
  visualization_msgs::Marker m;
  m.header.frame_id = WORLD_FRAME;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  return m;
}

/// A box standing at (x, y, z centre) with yaw and edge lengths.
visualization_msgs::Marker box(const std::string& ns, int id, const Pose2D& at, double z, double sx,
                               double sy, double sz, const std_msgs::ColorRGBA& c,
                               const ros::Time& stamp)
{
  visualization_msgs::Marker m = marker(ns, id, visualization_msgs::Marker::CUBE, stamp);
  m.pose = toPoseMsg(at, z);
  m.scale.x = sx;
  m.scale.y = sy;
  m.scale.z = sz;
  m.color = c;
  return m;
}

visualization_msgs::Marker path(const std::string& ns, int id, const std::vector<Pose2D>& poses,
                                double z, const std_msgs::ColorRGBA& c, const ros::Time& stamp)
{
  visualization_msgs::Marker m = marker(ns, id, visualization_msgs::Marker::LINE_STRIP, stamp);
  m.scale.x = 0.04;
  m.color = c;
  for (const Pose2D& p : poses)
    m.points.push_back(point(p.x, p.y, z));
  return m;
}

bool finite(const geometry_msgs::Point& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

std::vector<std::string> idsOf(const std::vector<int>& indices, const AssemblyModel& model)
{
  std::vector<std::string> ids;
  ids.reserve(indices.size());
  for (int i : indices)
    ids.push_back(i >= 0 && i < model.size() ? model.component(i).id : std::to_string(i));
  return ids;
}

asm_msgs::CraneStep toCraneMsg(const CraneStep& step, const AssemblyModel& model)
{
  asm_msgs::CraneStep m;
  m.needed = step.needed;
  m.component = step.component;
  const bool known = step.component >= 0 && step.component < model.size();
  m.component_id = known ? model.component(step.component).id : "";
  // The hook holds the component at its installed height.
  m.hook = toPoseMsg(step.hook, known ? model.component(step.component).center[2] : 0.0);
  m.dx = step.dx;
  m.dy = step.dy;
  return m;
}
}  // namespace

geometry_msgs::Pose toPoseMsg(const Pose2D& pose, double z)
{
  geometry_msgs::Pose m;
  m.position.x = pose.x;
  m.position.y = pose.y;
  m.position.z = z;
  m.orientation.z = std::sin(pose.yaw / 2.0);
  m.orientation.w = std::cos(pose.yaw / 2.0);
  return m;
}

std::vector<geometry_msgs::Pose> toPoseMsgs(const std::vector<Pose2D>& poses)
{
  std::vector<geometry_msgs::Pose> out;
  out.reserve(poses.size());
  for (const Pose2D& p : poses)
    out.push_back(toPoseMsg(p));
  return out;
}

bool fromPoseMsg(const geometry_msgs::Pose& msg, Pose2D& pose, std::string& error)
{
  const geometry_msgs::Quaternion& q = msg.orientation;
  if (!finite(msg.position) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) ||
      !std::isfinite(q.w))
  {
    error = "the pose must be finite";
    return false;
  }
  pose.x = msg.position.x;
  pose.y = msg.position.y;
  // Yaw of the rotation about z; the formula holds for quaternions of any non-zero length.
  const bool zero = q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w == 0.0;
  pose.yaw = zero ? 0.0
                  : std::atan2(2.0 * (q.w * q.z + q.x * q.y),
                               q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z);
  return true;
}

asm_msgs::Outcome toOutcomeMsg(const Outcome& outcome)
{
  asm_msgs::Outcome m;
  m.code = static_cast<uint8_t>(outcome.code);
  m.name = statusName(outcome.code);
  m.message = outcome.message;
  return m;
}

asm_msgs::Component toComponentMsg(const AssemblyModel& model, int index)
{
  const Component& c = model.component(index);
  asm_msgs::Component m;
  m.index = c.index;
  m.id = c.id;
  m.kind = c.kind == ComponentKind::BEAM ? asm_msgs::Component::BEAM : asm_msgs::Component::NODE;
  if (c.kind == ComponentKind::BEAM)
    m.ends = {model.component(c.ends[0]).id, model.component(c.ends[1]).id};
  m.pose = toPoseMsg(Pose2D{c.center[0], c.center[1], c.yaw}, c.center[2]);
  m.size.x = c.size[0];
  m.size.y = c.size[1];
  m.size.z = c.size[2];
  m.storage = toPoseMsg(c.storage);
  m.pick = toPoseMsg(c.pick);
  m.approaches = toPoseMsgs(c.approaches);
  return m;
}

asm_msgs::SetupTask toSetupTaskMsg(const SetupTask& task)
{
  asm_msgs::SetupTask m;
  m.type = task.type;
  m.component = task.component;
  m.component_id = task.component_id;
  m.path = toPoseMsgs(task.path);
  m.slot = toPoseMsg(task.slot);
  m.cost = task.cost;
  return m;
}

asm_msgs::AssemblyPlan toPlanMsg(const Plan& plan, const AssemblyModel& model)
{
  asm_msgs::AssemblyPlan m;
  m.header.frame_id = WORLD_FRAME;
  m.goal_name = plan.goal_name;
  m.graph = plan.graph;
  m.search = plan.search;
  m.cost_model = plan.cost_model;
  m.seed = plan.seed;
  m.initial = idsOf(plan.initial, model);
  for (const SetupTask& t : plan.setup)
    m.setup.push_back(toSetupTaskMsg(t));
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
  {
    const PlanStep& s = plan.steps[i];
    asm_msgs::AssemblyStep sm;
    sm.index = static_cast<int32_t>(i);
    sm.component = s.component;
    sm.component_id = s.component_id;
    sm.approach = s.approach;
    sm.robot_from = toPoseMsg(s.robot_from);
    sm.storage = toPoseMsg(s.storage);
    sm.approach_pose = toPoseMsg(s.approach_pose);
    sm.source = idsOf(s.source, model);
    sm.target = idsOf(s.target, model);
    sm.retrieve_path = toPoseMsgs(s.retrieve_path);
    sm.install_path = toPoseMsgs(s.install_path);
    sm.brace = toCraneMsg(s.brace, model);
    sm.reposition = toCraneMsg(s.reposition, model);
    sm.align_markers.assign(s.align_markers.begin(), s.align_markers.end());
    sm.connections = s.connections;
    sm.install_pose = toPoseMsg(Pose2D{s.install_pose[0], s.install_pose[1], s.install_pose[3]},
                                s.install_pose[2]);
    sm.cost = s.cost;
    sm.drive_to_storage = s.drive_to_storage;
    sm.drive_to_install = s.drive_to_install;
    sm.manipulation = s.manipulation;
    sm.clearance = s.clearance;
    m.steps.push_back(sm);
  }
  m.cost = plan.cost;
  return m;
}

asm_msgs::PlanStatistics toStatisticsMsg(const SearchStats& stats)
{
  asm_msgs::PlanStatistics m;
  m.expansions = stats.expansions;
  m.generated = stats.generated;
  m.edges_impassable = stats.edges_impassable;
  m.iterations = stats.iterations;
  m.planning_time = stats.seconds;
  m.weight = stats.weight;
  m.cost_bound = stats.cost_bound;
  m.runs = stats.runs;
  return m;
}

asm_msgs::GraphCounts toCountsMsg(const GraphCounts& counts)
{
  asm_msgs::GraphCounts m;
  m.components = counts.components;
  m.approach_positions = counts.approach_positions;
  m.vertices = counts.vertices;
  m.edges = counts.edges;
  m.traces = static_cast<double>(counts.traces);
  m.ext_vertices = counts.ext_vertices;
  m.ext_edges = counts.ext_edges;
  m.ext_traces = static_cast<double>(counts.ext_traces);
  m.count_time = counts.seconds;
  return m;
}

bool idToIndex(const std::string& id, const AssemblyModel& model, const std::string& what,
               int& index, std::string& error)
{
  index = id.empty() ? -1 : model.indexOf(id);
  if (!id.empty() && index < 0)
  {
    error = what + ": '" + id + "' is not a component of goal '" + model.goal().name + "'";
    return false;
  }
  return true;
}

bool idsToIndices(const std::vector<std::string>& ids, const AssemblyModel& model,
                  const std::string& what, std::vector<int>& indices, std::string& error)
{
  indices.clear();
  for (const std::string& id : ids)
  {
    int i = -1;
    if (id.empty() || !idToIndex(id, model, what, i, error))
    {
      if (id.empty())
        error = what + ": an empty component id";
      return false;
    }
    if (std::find(indices.begin(), indices.end(), i) != indices.end())
    {
      error = what + ": component '" + id + "' is named twice";
      return false;
    }
    indices.push_back(i);
  }
  std::sort(indices.begin(), indices.end());
  return true;
}

bool fromObstacleMsgs(const std::vector<asm_msgs::Obstacle>& msgs, std::size_t first_number,
                      std::vector<ObstacleSpec>& obstacles, std::string& error)
{
  obstacles.clear();
  for (std::size_t i = 0; i < msgs.size(); ++i)
  {
    const asm_msgs::Obstacle& m = msgs[i];
    ObstacleSpec o;
    o.id = m.id.empty() ? "observed_" + std::to_string(first_number + i) : m.id;
    Pose2D centre;
    if (!fromPoseMsg(m.pose, centre, error) || !std::isfinite(m.size.x) ||
        !std::isfinite(m.size.y) || !std::isfinite(m.size.z) || !(m.size.x > 0) || !(m.size.y > 0))
    {
      error = "observed obstacle '" + o.id +
              "' needs a finite pose and a positive, finite footprint size";
      return false;
    }
    o.center = {{centre.x, centre.y}};
    o.yaw = centre.yaw;
    o.size = {{m.size.x, m.size.y}};
    o.height = m.size.z > 0 ? m.size.z : 1.0;
    obstacles.push_back(o);
  }
  return true;
}

bool fromImpassableMsgs(const std::vector<asm_msgs::ImpassableEdge>& msgs,
                        const AssemblyModel& model, std::vector<ImpassableEdge>& edges,
                        std::string& error)
{
  edges.clear();
  for (std::size_t i = 0; i < msgs.size(); ++i)
  {
    const std::string what = "impassable[" + std::to_string(i) + "]";
    ImpassableEdge e;
    if (!idsToIndices(msgs[i].state, model, what + ".state", e.state, error))
      return false;
    if (msgs[i].component.empty())
    {
      error = what + ".component: an edge needs the component it installs";
      return false;
    }
    if (!idToIndex(msgs[i].component, model, what + ".component", e.component, error))
      return false;
    if (msgs[i].approach < -1 || msgs[i].approach >= model.approachCount())
    {
      error = what + ".approach: " + std::to_string(msgs[i].approach) + " is neither -1 nor 0.." +
              std::to_string(model.approachCount() - 1);
      return false;
    }
    e.approach = msgs[i].approach;
    edges.push_back(e);
  }
  return true;
}

std::vector<geometry_msgs::TransformStamped> staticFrames(const GoalSpec& goal,
                                                          const ros::Time& stamp)
{
  std::vector<geometry_msgs::TransformStamped> frames(2);
  const Rect& area = goal.environment.storage.area;
  const Pose2D poses[2] = {goal.placement, Pose2D{area.min[0], area.min[1], 0.0}};
  const char* children[2] = {STRUCTURE_FRAME, STORAGE_FRAME};
  for (int i = 0; i < 2; ++i)
  {
    geometry_msgs::TransformStamped& t = frames[i];
    t.header.stamp = stamp;
    t.header.frame_id = WORLD_FRAME;
    t.child_frame_id = children[i];
    const geometry_msgs::Pose p = toPoseMsg(poses[i]);
    t.transform.translation.x = p.position.x;
    t.transform.translation.y = p.position.y;
    t.transform.translation.z = p.position.z;
    t.transform.rotation = p.orientation;
  }
  return frames;
}

visualization_msgs::MarkerArray makeMarkers(const AssemblyModel& model,
                                            const std::vector<ObstacleSpec>& observed,
                                            const Plan* plan, const ros::Time& stamp)
{
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;
  Marker clear = marker("", 0, Marker::CUBE, stamp);
  clear.action = Marker::DELETEALL;
  array.markers.push_back(clear);
  const GoalSpec& goal = model.goal();
  const EnvironmentSpec& env = goal.environment;

  // Room: the floor and the four walls just outside the bounds.
  const double x0 = env.bounds.min[0], y0 = env.bounds.min[1];
  const double x1 = env.bounds.max[0], y1 = env.bounds.max[1];
  const double t = env.wall_thickness, h = env.wall_height;
  const double w = x1 - x0, d = y1 - y0;
  const std_msgs::ColorRGBA wall = color(0.6f, 0.6f, 0.6f, 0.5f);
  array.markers.push_back(box("room", 0, {(x0 + x1) / 2, (y0 + y1) / 2, 0}, -0.005, w, d, 0.01,
                              color(0.85f, 0.85f, 0.85f, 0.4f), stamp));
  array.markers.push_back(
      box("room", 1, {(x0 + x1) / 2, y0 - t / 2, 0}, h / 2, w + 2 * t, t, h, wall, stamp));
  array.markers.push_back(
      box("room", 2, {(x0 + x1) / 2, y1 + t / 2, 0}, h / 2, w + 2 * t, t, h, wall, stamp));
  array.markers.push_back(
      box("room", 3, {x0 - t / 2, (y0 + y1) / 2, 0}, h / 2, t, d, h, wall, stamp));
  array.markers.push_back(
      box("room", 4, {x1 + t / 2, (y0 + y1) / 2, 0}, h / 2, t, d, h, wall, stamp));

  int id = 0;
  for (const ObstacleSpec& o : env.obstacles)
    array.markers.push_back(box("obstacles", id++, {o.center[0], o.center[1], o.yaw}, o.height / 2,
                                o.size[0], o.size[1], o.height, color(0.55f, 0.35f, 0.2f, 0.9f),
                                stamp));
  id = 0;
  for (const ObstacleSpec& o : observed)
    array.markers.push_back(box("observed_obstacles", id++, {o.center[0], o.center[1], o.yaw},
                                o.height / 2, o.size[0], o.size[1], o.height,
                                color(0.9f, 0.1f, 0.1f, 0.9f), stamp));

  // Storage: the area, and every component lying in its slot.
  const Rect& area = env.storage.area;
  array.markers.push_back(box("storage", 0,
                              {(area.min[0] + area.max[0]) / 2, (area.min[1] + area.max[1]) / 2, 0},
                              0.0, area.max[0] - area.min[0], area.max[1] - area.min[1], 0.01,
                              color(0.9f, 0.8f, 0.2f, 0.25f), stamp));
  const std_msgs::ColorRGBA node_color = color(0.2f, 0.4f, 0.9f, 0.8f);
  const std_msgs::ColorRGBA beam_color = color(0.9f, 0.55f, 0.1f, 0.8f);
  for (const Component& c : model.components())
  {
    const std_msgs::ColorRGBA& cc = c.kind == ComponentKind::NODE ? node_color : beam_color;
    array.markers.push_back(box("storage", 1 + c.index, c.storage, c.size[2] / 2, c.size[0],
                                c.size[1], c.size[2], cc, stamp));
    std_msgs::ColorRGBA target = cc;
    target.a = 0.45f;
    array.markers.push_back(box("structure", c.index, {c.center[0], c.center[1], c.yaw},
                                c.center[2], c.size[0], c.size[1], c.size[2], target, stamp));
  }
  if (!plan)
    return array;

  // The plan: drive paths (retrieve blue, carrying green), setup paths (red), step numbers.
  // A step without waypoints (the proxy cost model) drives straight: robot -> pick -> approach.
  id = 0;
  for (const PlanStep& s : plan->steps)
  {
    const bool known = s.component >= 0 && s.component < model.size();
    std::vector<Pose2D> retrieve = s.retrieve_path, install = s.install_path;
    if (retrieve.empty() && known)
      retrieve = {s.robot_from, model.component(s.component).pick};
    if (install.empty() && known)
      install = {model.component(s.component).pick, s.approach_pose};
    if (retrieve.size() >= 2)
      array.markers.push_back(
          path("plan_paths", id, retrieve, 0.05, color(0.1f, 0.6f, 1.0f, 0.9f), stamp));
    if (install.size() >= 2)
      array.markers.push_back(
          path("plan_paths", id + 1, install, 0.07, color(0.1f, 0.8f, 0.2f, 0.9f), stamp));
    id += 2;
  }
  id = 0;
  for (const SetupTask& task : plan->setup)
  {
    if (task.path.size() >= 2)
      array.markers.push_back(
          path("setup_paths", id, task.path, 0.09, color(0.9f, 0.2f, 0.2f, 0.9f), stamp));
    ++id;
  }
  for (std::size_t i = 0; i < plan->steps.size(); ++i)
  {
    const PlanStep& s = plan->steps[i];
    if (s.component < 0 || s.component >= model.size())
      continue;
    const Component& c = model.component(s.component);
    Marker text = marker("step_numbers", static_cast<int>(i), Marker::TEXT_VIEW_FACING, stamp);
    text.pose.position = point(c.center[0], c.center[1], c.center[2] + c.size[2] / 2 + 0.25);
    text.scale.z = 0.3;
    text.color = color(1.0f, 1.0f, 1.0f, 1.0f);
    text.text = std::to_string(i + 1);
    array.markers.push_back(text);
  }
  return array;
}

}  // namespace node
}  // namespace asm_planner
