#include <yaml-cpp/yaml.h>

#include <limits>

#include "goal_reader_parser.h"

namespace asm_planner
{
namespace detail
{
namespace reader
{
bool Parser::parseRoot(const YAML::Node& root, GoalSpec& goal)
{
  const YAML::Mark m = root.Mark();
  const Item top{root, oneBased(m.line), oneBased(m.column), ""};
  if (!root.IsMap())
  {
    error(top, "the top level must be a mapping, found " + describe(root));
    return false;
  }
  Fields f;
  openMap(top, {"name", "structure", "placement", "environment", "robots", "planner"},
          {"name", "structure", "placement", "environment", "robots"}, f);
  if (const Item* it = find(f, "name"))
    readString(*it, goal.name);
  if (const Item* it = find(f, "structure"))
    parseStructure(*it, goal.structure);
  if (const Item* it = find(f, "placement"))
    readPose(*it, goal.placement);
  if (const Item* it = find(f, "environment"))
    parseEnvironment(*it, goal.environment);
  goal.crane.workspace = goal.environment.bounds;  // default unless robots.crane.workspace
  if (const Item* it = find(f, "robots"))
    parseRobots(*it, goal);
  if (const Item* it = find(f, "planner"))
    parsePlanner(*it, goal.planner);
  return true;
}

void Parser::parseStructure(const Item& at, StructureSpec& st)
{
  Fields f;
  if (!openMap(at, {"node_size", "beam_section", "nodes", "beams"}, {"nodes", "beams"}, f))
    return;
  if (const Item* it = find(f, "node_size"))
    readNumbers(*it, st.node_size, true);
  if (const Item* it = find(f, "beam_section"))
    readNumbers(*it, st.beam_section, true);
  std::vector<Item> elements;
  const Item* nodes = find(f, "nodes");
  if (nodes && openSequence(*nodes, "nodes", elements))
  {
    if (elements.empty())
      error(*nodes, "must hold at least one node");
    for (const Item& e : elements)
    {
      Fields nf;
      NodeSpec n;
      n.line = e.line;
      if (openMap(e, {"id", "position"}, {"id", "position"}, nf))
      {
        if (const Item* it = find(nf, "id"))
          readId(*it, n.id);
        if (const Item* it = find(nf, "position"))
          readNumbers(*it, n.position, false);
      }
      st.nodes.push_back(n);
    }
  }
  const Item* beams = find(f, "beams");
  if (beams && openSequence(*beams, "beams", elements))
  {
    for (const Item& e : elements)
    {
      Fields bf;
      BeamSpec b;
      b.line = e.line;
      if (openMap(e, {"id", "nodes"}, {"id", "nodes"}, bf))
      {
        if (const Item* it = find(bf, "id"))
          readId(*it, b.id);
        std::vector<Item> ends;
        const Item* bn = find(bf, "nodes");
        if (bn && openSequence(*bn, "2 node ids", ends))
        {
          if (ends.size() != 2)
            error(*bn, "expected 2 node ids, found " + std::to_string(ends.size()));
          else
            for (std::size_t k = 0; k < 2; ++k)
              readId(ends[k], b.nodes[k]);
        }
      }
      st.beams.push_back(b);
    }
  }
}

void Parser::parseEnvironment(const Item& at, EnvironmentSpec& env)
{
  Fields f;
  if (!openMap(at, {"bounds", "wall_thickness", "wall_height", "obstacles", "storage"},
               {"bounds", "storage"}, f))
    return;
  if (const Item* it = find(f, "bounds"))
    readRect(*it, env.bounds);
  if (const Item* it = find(f, "wall_thickness"))
    readPositive(*it, env.wall_thickness);
  if (const Item* it = find(f, "wall_height"))
    readPositive(*it, env.wall_height);
  std::vector<Item> elements;
  const Item* obstacles = find(f, "obstacles");
  if (obstacles && openSequence(*obstacles, "obstacles", elements))
  {
    for (const Item& e : elements)
    {
      ObstacleSpec ob;
      parseObstacle(e, ob);
      env.obstacles.push_back(ob);
    }
  }
  if (const Item* it = find(f, "storage"))
    parseStorage(*it, env.storage);
}

void Parser::parseObstacle(const Item& at, ObstacleSpec& ob)
{
  Fields f;
  if (!openMap(at, {"id", "center", "size", "yaw", "height"}, {"id", "center", "size"}, f))
    return;
  if (const Item* it = find(f, "id"))
    readId(*it, ob.id);
  if (const Item* it = find(f, "center"))
    readNumbers(*it, ob.center, false);
  if (const Item* it = find(f, "size"))
    readNumbers(*it, ob.size, true);
  if (const Item* it = find(f, "yaw"))
    readDouble(*it, ob.yaw);
  if (const Item* it = find(f, "height"))
    readPositive(*it, ob.height);
}

void Parser::parseStorage(const Item& at, StorageSpec& storage)
{
  Fields f;
  if (!openMap(at, {"area", "slots"}, {"area", "slots"}, f))
    return;
  if (const Item* it = find(f, "area"))
    readRect(*it, storage.area);
  std::vector<Item> elements;
  const Item* slots = find(f, "slots");
  if (slots && openSequence(*slots, "slots", elements))
  {
    for (const Item& e : elements)
    {
      Fields sf;
      StorageSlotSpec slot;
      if (openMap(e, {"component", "pose"}, {"component", "pose"}, sf))
      {
        if (const Item* it = find(sf, "component"))
          readId(*it, slot.component);
        if (const Item* it = find(sf, "pose"))
          readPose(*it, slot.pose);
      }
      storage.slots.push_back(slot);
    }
  }
}

void Parser::parseRobots(const Item& at, GoalSpec& goal)
{
  Fields f;
  if (!openMap(at, {"manipulator", "crane"}, {"manipulator"}, f))
    return;
  Fields mf;
  const Item* man = find(f, "manipulator");
  if (man && openMap(*man,
                     {"footprint", "reach", "approach_standoff", "approach_positions", "max_speed",
                      "carry_height", "start"},
                     {"start"}, mf))
  {
    ManipulatorSpec& m = goal.manipulator;
    if (const Item* it = find(mf, "footprint"))
      readNumbers(*it, m.footprint, true);
    if (const Item* it = find(mf, "reach"))
      readPositive(*it, m.reach);
    if (const Item* it = find(mf, "approach_standoff"))
      readPositive(*it, m.approach_standoff);
    long long n = 0;
    if (const Item* it = find(mf, "approach_positions"); it && readInt(*it, n))
    {
      if (n < 1 || n > 8)
        error(*it, "must be between 1 and 8, found " + std::to_string(n));
      else
        m.approach_positions = static_cast<int>(n);
    }
    if (const Item* it = find(mf, "max_speed"))
      readPositive(*it, m.max_speed);
    if (const Item* it = find(mf, "carry_height"); it && readNonNegative(*it, m.carry_height) &&
                                                   m.carry_height >= goal.environment.wall_height)
      error(*it, "must be below environment.wall_height (" +
                     detail::formatNumber(goal.environment.wall_height) +
                     "): a carried component would pass over the walls");
    if (const Item* it = find(mf, "start"))
      readPose(*it, m.start);
  }
  Fields cf;
  const Item* crane = find(f, "crane");
  if (crane && openMap(*crane, {"workspace", "max_reposition"}, {}, cf))
  {
    if (const Item* it = find(cf, "workspace"))
      readRect(*it, goal.crane.workspace);
    if (const Item* it = find(cf, "max_reposition"))
      readNonNegative(*it, goal.crane.max_reposition);
  }
}

void Parser::parsePlanner(const Item& at, PlannerOptionsSpec& planner)
{
  Fields f;
  if (!openMap(at, {"graph", "search", "internal_rule", "seed", "manipulation_cost", "time_limit"},
               {}, f))
    return;
  std::string s;
  if (const Item* it = find(f, "graph"); it && readString(*it, s))
  {
    if (s == "base" || s == "extended")
      planner.graph = s;
    else
      error(*it, "must be 'base' or 'extended', found " + quoteScalar(s));
  }
  if (const Item* it = find(f, "search"); it && readString(*it, s))
  {
    if (s == "lazy" || s == "eager")
      planner.search = s;
    else
      error(*it, "must be 'lazy' or 'eager', found " + quoteScalar(s));
  }
  if (const Item* it = find(f, "internal_rule"); it && readString(*it, s))
  {
    if (s == "unreachable" || s == "closed_cell" || s == "none")
      planner.internal_rule = s;
    else
      error(*it, "must be 'unreachable', 'closed_cell' or 'none', found " + quoteScalar(s));
  }
  long long seed = 0;
  if (const Item* it = find(f, "seed"); it && readInt(*it, seed))
  {
    if (seed < 0 || seed > static_cast<long long>(std::numeric_limits<unsigned>::max()))
      error(*it, "must be between 0 and " + std::to_string(std::numeric_limits<unsigned>::max()) +
                     ", found " + std::to_string(seed));
    else
      planner.seed = static_cast<unsigned>(seed);
  }
  if (const Item* it = find(f, "manipulation_cost"))
    readNonNegative(*it, planner.manipulation_cost);
  if (const Item* it = find(f, "time_limit"))
    readNonNegative(*it, planner.time_limit);
}

}  // namespace reader
}  // namespace detail

namespace detail
{
bool readGoal(const YAML::Node& root, GoalSpec& goal, GoalErrorSink& sink)
{
  return reader::Parser(sink).parseRoot(root, goal);
}

}  // namespace detail
}  // namespace asm_planner
