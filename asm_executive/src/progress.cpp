/// @file progress.cpp
/// Progress as YAML (yaml-cpp).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "asm_executive/progress.h"

namespace asm_executive
{
namespace
{
void emitPose(YAML::Emitter& e, const Pose2D& p)
{
  e << YAML::Flow << YAML::BeginSeq << p.x << p.y << p.yaw << YAML::EndSeq;
}

void emitPath(YAML::Emitter& e, const std::vector<Pose2D>& path)
{
  e << YAML::BeginSeq;
  for (const Pose2D& p : path)
    emitPose(e, p);
  e << YAML::EndSeq;
}

void emitInts(YAML::Emitter& e, const std::vector<int>& v)
{
  e << YAML::Flow << YAML::BeginSeq;
  for (int i : v)
    e << i;
  e << YAML::EndSeq;
}

void emitCrane(YAML::Emitter& e, const CraneParams& c)
{
  e << YAML::BeginMap;
  e << YAML::Key << "needed" << YAML::Value << c.needed;
  e << YAML::Key << "component" << YAML::Value << c.component;
  e << YAML::Key << "component_id" << YAML::Value << c.component_id;
  e << YAML::Key << "hook" << YAML::Value;
  emitPose(e, c.hook);
  e << YAML::Key << "dx" << YAML::Value << c.dx;
  e << YAML::Key << "dy" << YAML::Value << c.dy;
  e << YAML::EndMap;
}

void emitStep(YAML::Emitter& e, const StepParams& s)
{
  e << YAML::BeginMap;
  e << YAML::Key << "component" << YAML::Value << s.component;
  e << YAML::Key << "component_id" << YAML::Value << s.component_id;
  e << YAML::Key << "approach" << YAML::Value << s.approach;
  e << YAML::Key << "source" << YAML::Value;
  emitInts(e, s.source);
  e << YAML::Key << "storage" << YAML::Value;
  emitPose(e, s.storage);
  e << YAML::Key << "retrieve_path" << YAML::Value;
  emitPath(e, s.retrieve_path);
  e << YAML::Key << "install_path" << YAML::Value;
  emitPath(e, s.install_path);
  e << YAML::Key << "retrieve_markers" << YAML::Value;
  emitInts(e, s.retrieve_markers);
  e << YAML::Key << "install_markers" << YAML::Value;
  emitInts(e, s.install_markers);
  e << YAML::Key << "install_pose" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : s.install_pose)
    e << v;
  e << YAML::EndSeq;
  e << YAML::Key << "connections" << YAML::Value << YAML::Flow << s.connections;
  e << YAML::Key << "brace" << YAML::Value;
  emitCrane(e, s.brace);
  e << YAML::Key << "reposition" << YAML::Value;
  emitCrane(e, s.reposition);
  e << YAML::Key << "cost" << YAML::Value << s.cost;
  e << YAML::EndMap;
}

/// Reading with the path of the field in errors.
struct Reader
{
  std::string error;

  bool fail(const std::string& field, const std::string& problem)
  {
    if (error.empty())
      error = field + ": " + problem;
    return false;
  }

  template <typename T>
  bool scalar(const YAML::Node& n, const std::string& field, T& out)
  {
    if (!n || !n.IsScalar())
      return fail(field, "missing or not a scalar");
    try
    {
      out = n.as<T>();
    }
    catch (const YAML::Exception&)
    {
      return fail(field, "not a valid value ('" + n.Scalar() + "')");
    }
    return true;
  }

  bool pose(const YAML::Node& n, const std::string& field, Pose2D& p)
  {
    if (!n || !n.IsSequence() || n.size() != 3)
      return fail(field, "must be [x, y, yaw]");
    return scalar(n[0], field + "[0]", p.x) && scalar(n[1], field + "[1]", p.y) &&
           scalar(n[2], field + "[2]", p.yaw);
  }

  bool path(const YAML::Node& n, const std::string& field, std::vector<Pose2D>& out)
  {
    if (!n || !n.IsSequence())
      return fail(field, "must be a list of [x, y, yaw]");
    out.assign(n.size(), Pose2D());
    for (std::size_t i = 0; i < n.size(); ++i)
      if (!pose(n[i], field + "[" + std::to_string(i) + "]", out[i]))
        return false;
    return true;
  }

  template <typename T>
  bool list(const YAML::Node& n, const std::string& field, std::vector<T>& out)
  {
    if (!n || !n.IsSequence())
      return fail(field, "must be a list");
    out.assign(n.size(), T());
    for (std::size_t i = 0; i < n.size(); ++i)
      if (!scalar(n[i], field + "[" + std::to_string(i) + "]", out[i]))
        return false;
    return true;
  }

  bool crane(const YAML::Node& n, const std::string& field, CraneParams& c)
  {
    if (!n || !n.IsMap())
      return fail(field, "must be a map");
    return scalar(n["needed"], field + ".needed", c.needed) &&
           scalar(n["component"], field + ".component", c.component) &&
           scalar(n["component_id"], field + ".component_id", c.component_id) &&
           pose(n["hook"], field + ".hook", c.hook) && scalar(n["dx"], field + ".dx", c.dx) &&
           scalar(n["dy"], field + ".dy", c.dy);
  }

  bool step(const YAML::Node& n, const std::string& f, StepParams& s)
  {
    if (!n || !n.IsMap())
      return fail(f, "must be a map");
    const YAML::Node ip = n["install_pose"];
    if (!ip || !ip.IsSequence() || ip.size() != 4)
      return fail(f + ".install_pose", "must be [x, y, z, yaw]");
    for (std::size_t i = 0; i < 4; ++i)
      if (!scalar(ip[i], f + ".install_pose[" + std::to_string(i) + "]", s.install_pose[i]))
        return false;
    return scalar(n["component"], f + ".component", s.component) &&
           scalar(n["component_id"], f + ".component_id", s.component_id) &&
           scalar(n["approach"], f + ".approach", s.approach) &&
           list(n["source"], f + ".source", s.source) &&
           pose(n["storage"], f + ".storage", s.storage) &&
           path(n["retrieve_path"], f + ".retrieve_path", s.retrieve_path) &&
           path(n["install_path"], f + ".install_path", s.install_path) &&
           list(n["retrieve_markers"], f + ".retrieve_markers", s.retrieve_markers) &&
           list(n["install_markers"], f + ".install_markers", s.install_markers) &&
           list(n["connections"], f + ".connections", s.connections) &&
           crane(n["brace"], f + ".brace", s.brace) &&
           crane(n["reposition"], f + ".reposition", s.reposition) &&
           scalar(n["cost"], f + ".cost", s.cost);
  }
};
}  // namespace

Progress makeProgress(const WorldState& world, const std::vector<StepParams>& steps, int next_step)
{
  Progress p;
  p.installed.assign(world.installed.begin(), world.installed.end());
  p.carried = world.carried;
  p.braced = world.braced;
  p.has_robot_pose = world.has_robot_pose;
  p.robot_pose = world.robot_pose;
  p.structure_dx = world.structure_dx;
  p.structure_dy = world.structure_dy;
  p.recoveries = world.recoveries;
  p.in_flight = world.in_flight;
  p.steps = steps;
  p.next_step = next_step;
  return p;
}

void applyProgress(const Progress& progress, WorldState& world)
{
  world.installed = std::set<int>(progress.installed.begin(), progress.installed.end());
  world.carried = progress.carried;
  world.braced = progress.braced;
  world.has_robot_pose = progress.has_robot_pose;
  world.robot_pose = progress.robot_pose;
  world.structure_dx = progress.structure_dx;
  world.structure_dy = progress.structure_dy;
  world.recoveries = progress.recoveries;
  world.in_flight = progress.in_flight;
}

std::string progressToYaml(const Progress& p)
{
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "asm_executive_progress" << YAML::Value << 1;
  e << YAML::Key << "installed" << YAML::Value;
  emitInts(e, p.installed);
  e << YAML::Key << "carried" << YAML::Value << p.carried;
  e << YAML::Key << "braced" << YAML::Value << p.braced;
  e << YAML::Key << "has_robot_pose" << YAML::Value << p.has_robot_pose;
  e << YAML::Key << "robot_pose" << YAML::Value;
  emitPose(e, p.robot_pose);
  e << YAML::Key << "structure_offset" << YAML::Value << YAML::Flow << YAML::BeginSeq
    << p.structure_dx << p.structure_dy << YAML::EndSeq;
  const RecoveryCounters& r = p.recoveries;
  e << YAML::Key << "recoveries" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "contingency" << YAML::Value << r.contingency;
  e << YAML::Key << "repair" << YAML::Value << r.repair;
  e << YAML::Key << "repair_succeeded" << YAML::Value << r.repair_succeeded;
  e << YAML::Key << "replan" << YAML::Value << r.replan;
  e << YAML::Key << "replan_succeeded" << YAML::Value << r.replan_succeeded;
  e << YAML::Key << "operator_requests" << YAML::Value << r.operator_requests;
  e << YAML::EndMap;
  if (p.in_flight.active())
  {
    e << YAML::Key << "in_flight" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "op" << YAML::Value << inFlightOpName(p.in_flight.op);
    e << YAML::Key << "component" << YAML::Value << p.in_flight.component;
    e << YAML::EndMap;
  }
  e << YAML::Key << "next_step" << YAML::Value << p.next_step;
  e << YAML::Key << "steps" << YAML::Value << YAML::BeginSeq;
  for (const StepParams& s : p.steps)
    emitStep(e, s);
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

bool progressFromYaml(const std::string& text, Progress& progress, std::string* error)
{
  Reader r;
  Progress p;
  YAML::Node root;
  try
  {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& ex)
  {
    if (error)
      *error = std::string("not YAML: ") + ex.what();
    return false;
  }
  bool ok = root.IsMap() || r.fail("progress", "must be a map");
  int version = 0;
  ok = ok && r.scalar(root["asm_executive_progress"], "asm_executive_progress", version);
  if (ok && version != 1)
    ok = r.fail("asm_executive_progress", "unknown version " + std::to_string(version));
  ok = ok && r.list(root["installed"], "installed", p.installed) &&
       r.scalar(root["carried"], "carried", p.carried) &&
       r.scalar(root["braced"], "braced", p.braced) &&
       r.scalar(root["has_robot_pose"], "has_robot_pose", p.has_robot_pose) &&
       r.pose(root["robot_pose"], "robot_pose", p.robot_pose) &&
       r.scalar(root["next_step"], "next_step", p.next_step);
  if (ok)
  {
    const YAML::Node rc = root["recoveries"];
    RecoveryCounters& c = p.recoveries;
    ok = (rc && rc.IsMap()) || r.fail("recoveries", "must be a map");
    ok = ok && r.scalar(rc["contingency"], "recoveries.contingency", c.contingency) &&
         r.scalar(rc["repair"], "recoveries.repair", c.repair) &&
         r.scalar(rc["repair_succeeded"], "recoveries.repair_succeeded", c.repair_succeeded) &&
         r.scalar(rc["replan"], "recoveries.replan", c.replan) &&
         r.scalar(rc["replan_succeeded"], "recoveries.replan_succeeded", c.replan_succeeded) &&
         r.scalar(rc["operator_requests"], "recoveries.operator_requests", c.operator_requests);
  }
  if (ok && root["structure_offset"])  // optional: absent in files of older executives
  {
    std::vector<double> d;
    ok = r.list(root["structure_offset"], "structure_offset", d);
    if (ok && (d.size() != 2 || !std::isfinite(d[0]) || !std::isfinite(d[1])))
      ok = r.fail("structure_offset", "must be [dx, dy], two finite numbers (m)");
    if (ok)
    {
      p.structure_dx = d[0];
      p.structure_dy = d[1];
    }
  }
  if (ok && root["in_flight"])  // optional: absent while no gripper operation is in flight
  {
    const YAML::Node f = root["in_flight"];
    std::string op;
    ok = f.IsMap() || r.fail("in_flight", "must be a map");
    ok = ok && r.scalar(f["op"], "in_flight.op", op) &&
         r.scalar(f["component"], "in_flight.component", p.in_flight.component);
    if (ok && (!parseInFlightOp(op, p.in_flight.op) || !p.in_flight.active()))
      ok = r.fail("in_flight.op", "must be GRASP, INSTALL or PLACE, not \"" + op + "\"");
    if (ok && p.in_flight.component < 0)
      ok = r.fail("in_flight.component", "must be a component index (>= 0)");
  }
  if (ok)
  {
    const YAML::Node steps = root["steps"];
    ok = (steps && steps.IsSequence()) || r.fail("steps", "must be a list");
    for (std::size_t i = 0; ok && i < steps.size(); ++i)
    {
      p.steps.emplace_back();
      ok = r.step(steps[i], "steps[" + std::to_string(i) + "]", p.steps.back());
    }
  }
  if (ok && (p.next_step < 0 || p.next_step > static_cast<int>(p.steps.size())))
    ok = r.fail("next_step", "must lie in 0 .. " + std::to_string(p.steps.size()));
  if (!ok)
  {
    if (error)
      *error = r.error;
    return false;
  }
  progress = std::move(p);
  return true;
}

bool reconcileInFlight(Progress& p, int held, std::string& message)
{
  const InFlight f = p.in_flight;
  auto done = [&](std::string what)
  {
    message = std::move(what);
    p.in_flight = InFlight();
    p.carried = held;
    return true;
  };
  if (!f.active())
  {
    if (held == p.carried)
      return done("");
    message = "the progress says " +
              (p.carried >= 0 ? "the robot holds component " + std::to_string(p.carried)
                              : std::string("the gripper is empty")) +
              " but the gripper " +
              (held >= 0 ? "holds component " + std::to_string(held) : std::string("is empty")) +
              ", and no gripper operation was in flight";
    return false;
  }
  const std::string c = std::to_string(f.component);
  const std::string op = inFlightOpName(f.op);
  if (held >= 0 && held != f.component)
  {
    message = "the gripper holds component " + std::to_string(held) + " while " + op + " of " + c +
              " was in flight";
    return false;
  }
  if (held == f.component)
    return done(op + " of " + c + " was in flight: the gripper holds it" +
                (f.op == InFlight::Op::GRASP ? " (the grasp finished)" : " (not done)"));
  switch (f.op)
  {
    case InFlight::Op::INSTALL:
      p.installed.insert(std::upper_bound(p.installed.begin(), p.installed.end(), f.component),
                         f.component);
      p.installed.erase(std::unique(p.installed.begin(), p.installed.end()), p.installed.end());
      return done("INSTALL of " + c + " finished while the executive was down: installed");
    case InFlight::Op::PLACE:
      return done("PLACE of " + c + " finished while the executive was down: back in its slot");
    default:
      return done("GRASP of " + c + " was in flight and the gripper is empty: not grasped");
  }
}

bool saveProgress(const std::string& path, const Progress& progress, std::string* error)
{
  // Written beside the file and renamed over it (atomic on POSIX): an executive killed while it
  // saves leaves the previous progress whole, never half a file it cannot resume from.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (out)
      out << progressToYaml(progress);
    out.flush();
    if (!out)
    {
      if (error)
        *error = tmp + ": cannot write";
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    if (error)
      *error = path + ": cannot replace with " + tmp + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

bool loadProgress(const std::string& path, Progress& progress, std::string* error)
{
  std::ifstream in(path);
  if (!in)
  {
    if (error)
      *error = path + ": cannot read";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string e;
  if (!progressFromYaml(text.str(), progress, &e))
  {
    if (error)
      *error = path + ": " + e;
    return false;
  }
  return true;
}

}  // namespace asm_executive
