#include <cstdio>
#include <sstream>

#include "asm_planner/goal_parser.h"
#include "goal_internal.h"

namespace asm_planner
{
namespace
{
using detail::formatNumber;
using detail::formatNumbers;

/// A string as a YAML scalar: plain when it reads back as the same string, else double-quoted.
std::string scalar(const std::string& s)
{
  bool plain = !s.empty() && ((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z'));
  for (char c : s)
  {
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    plain = plain && word;
  }
  if (s == "null" || s == "Null" || s == "NULL")
    plain = false;
  if (plain)
    return s;
  std::string out = "\"";
  for (char ch : s)
  {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\')
    {
      out += '\\';
      out += ch;
    }
    else if (c < 0x20 || c == 0x7f)
    {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    }
    else
    {
      out += ch;
    }
  }
  return out + "\"";
}

std::string pose(const Pose2D& p)
{
  return "{x: " + formatNumber(p.x) + ", y: " + formatNumber(p.y) +
         ", yaw: " + formatNumber(p.yaw) + "}";
}

std::string rect(const Rect& r)
{
  return "{min: " + formatNumbers(r.min) + ", max: " + formatNumbers(r.max) + "}";
}

}  // namespace

std::string goalToYaml(const GoalSpec& goal)
{
  std::ostringstream out;
  const StructureSpec& st = goal.structure;
  const EnvironmentSpec& env = goal.environment;
  const ManipulatorSpec& man = goal.manipulator;
  out << "name: " << scalar(goal.name) << "\n";
  out << "structure:\n";
  out << "  node_size: " << formatNumbers(st.node_size) << "\n";
  out << "  beam_section: " << formatNumbers(st.beam_section) << "\n";
  out << "  nodes:" << (st.nodes.empty() ? " []" : "") << "\n";
  for (const NodeSpec& n : st.nodes)
    out << "    - {id: " << scalar(n.id) << ", position: " << formatNumbers(n.position) << "}\n";
  out << "  beams:" << (st.beams.empty() ? " []" : "") << "\n";
  for (const BeamSpec& b : st.beams)
    out << "    - {id: " << scalar(b.id) << ", nodes: [" << scalar(b.nodes[0]) << ", "
        << scalar(b.nodes[1]) << "]}\n";
  out << "placement: " << pose(goal.placement) << "\n";
  out << "environment:\n";
  out << "  bounds: " << rect(env.bounds) << "\n";
  out << "  wall_thickness: " << formatNumber(env.wall_thickness) << "\n";
  out << "  wall_height: " << formatNumber(env.wall_height) << "\n";
  out << "  obstacles:" << (env.obstacles.empty() ? " []" : "") << "\n";
  for (const ObstacleSpec& o : env.obstacles)
    out << "    - {id: " << scalar(o.id) << ", center: " << formatNumbers(o.center)
        << ", size: " << formatNumbers(o.size) << ", yaw: " << formatNumber(o.yaw)
        << ", height: " << formatNumber(o.height) << "}\n";
  out << "  storage:\n";
  out << "    area: " << rect(env.storage.area) << "\n";
  out << "    slots:" << (env.storage.slots.empty() ? " []" : "") << "\n";
  for (const StorageSlotSpec& s : env.storage.slots)
    out << "      - {component: " << scalar(s.component) << ", pose: " << pose(s.pose) << "}\n";
  out << "robots:\n";
  out << "  manipulator:\n";
  out << "    footprint: " << formatNumbers(man.footprint) << "\n";
  out << "    reach: " << formatNumber(man.reach) << "\n";
  out << "    approach_standoff: " << formatNumber(man.approach_standoff) << "\n";
  out << "    approach_positions: " << man.approach_positions << "\n";
  out << "    max_speed: " << formatNumber(man.max_speed) << "\n";
  if (man.carry_height > 0.0)  // 0: as the files (and their fingerprints) before it existed
    out << "    carry_height: " << formatNumber(man.carry_height) << "\n";
  out << "    start: " << pose(man.start) << "\n";
  out << "  crane:\n";
  out << "    workspace: " << rect(goal.crane.workspace) << "\n";
  out << "    max_reposition: " << formatNumber(goal.crane.max_reposition) << "\n";
  out << "planner:\n";
  out << "  graph: " << scalar(goal.planner.graph) << "\n";
  out << "  search: " << scalar(goal.planner.search) << "\n";
  out << "  internal_rule: " << scalar(goal.planner.internal_rule) << "\n";
  out << "  seed: " << goal.planner.seed << "\n";
  out << "  manipulation_cost: " << formatNumber(goal.planner.manipulation_cost) << "\n";
  out << "  time_limit: " << formatNumber(goal.planner.time_limit) << "\n";
  return out.str();
}

}  // namespace asm_planner
