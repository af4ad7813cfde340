#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "goal_internal.h"

namespace asm_planner
{
namespace
{
using detail::GoalErrorSink;

/// A YAML node with the position to blame and its field path.
struct Item
{
  YAML::Node node;
  int line = 0;
  int column = 0;
  std::string path;
};

int oneBased(int v)
{
  return v >= 0 ? v + 1 : 0;
}

/// A value of a mapping, found by its key.
struct Field
{
  std::string name;
  Item item;
};

/// Quoted, shortened text of a scalar for messages.
std::string quoteScalar(const std::string& text)
{
  std::string out;
  for (char ch : text.substr(0, 40))
    out += (static_cast<unsigned char>(ch) < 0x20) ? '?' : ch;
  return "'" + out + (text.size() > 40 ? "...'" : "'");
}

/// What a node is, for "found ..." in messages.
std::string describe(const YAML::Node& n)
{
  switch (n.Type())
  {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return (n.Tag() == "!" ? "the string " : "") + quoteScalar(n.Scalar());
    default:
      return "nothing";
  }
}

bool isIdChar(char c)
{
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

/// Reads the YAML tree of a goal into a GoalSpec, reporting every local problem (unknown or
/// missing fields, wrong types, values out of range). Cross-field checks come later.
class Parser
{
 public:
  explicit Parser(GoalErrorSink& sink) : sink_(sink) {}

  /// False when the document is not a mapping (nothing worth validating further).
  bool parseRoot(const YAML::Node& root, GoalSpec& goal);

 private:
  using Fields = std::vector<Field>;

  void error(const Item& at, const std::string& problem)
  {
    sink_.add(at.line, at.column, at.path, problem);
  }

  Item child(const YAML::Node& key, const YAML::Node& value, const std::string& path)
  {
    // Empty values report the position after the key; blame the key instead.
    const YAML::Mark m = value.IsNull() ? key.Mark() : value.Mark();
    Item it{value, oneBased(m.line), oneBased(m.column), path};
    sink_.setMark(it.path, it.line, it.column);
    return it;
  }

  const Item* find(const Fields& fields, const char* name) const
  {
    for (const Field& f : fields)
      if (f.name == name)
        return &f.item;
    return nullptr;
  }

  bool openMap(const Item& at, std::initializer_list<const char*> allowed,
               std::initializer_list<const char*> required, Fields& fields);
  bool openSequence(const Item& at, const std::string& what, std::vector<Item>& elements);

  bool readDouble(const Item& at, double& out);
  /// A number > 0 (or >= 0 when `zero_allowed`).
  bool readLimited(const Item& at, double& out, bool zero_allowed);
  bool readPositive(const Item& at, double& out) { return readLimited(at, out, false); }
  bool readNonNegative(const Item& at, double& out) { return readLimited(at, out, true); }
  bool readInt(const Item& at, long long& out);
  bool readString(const Item& at, std::string& out);
  bool readId(const Item& at, std::string& out);
  template <std::size_t N>
  bool readNumbers(const Item& at, std::array<double, N>& out, bool positive);
  bool readPose(const Item& at, Pose2D& out);
  bool readRect(const Item& at, Rect& out);

  void parseStructure(const Item& at, StructureSpec& st);
  void parseEnvironment(const Item& at, EnvironmentSpec& env);
  void parseObstacle(const Item& at, ObstacleSpec& ob);
  void parseStorage(const Item& at, StorageSpec& storage);
  void parseRobots(const Item& at, GoalSpec& goal);
  void parsePlanner(const Item& at, PlannerOptionsSpec& planner);

  GoalErrorSink& sink_;
};

bool Parser::openMap(const Item& at, std::initializer_list<const char*> allowed,
                     std::initializer_list<const char*> required, Fields& fields)
{
  fields.clear();
  if (!at.node.IsMap())
  {
    error(at, "expected a mapping, found " + describe(at.node));
    return false;
  }
  const std::string prefix = at.path.empty() ? "" : at.path + ".";
  for (const auto& kv : at.node)
  {
    const YAML::Mark km = kv.first.Mark();
    if (!kv.first.IsScalar())
    {
      error(Item{kv.first, oneBased(km.line), oneBased(km.column), at.path},
            "field names must be plain words, found " + describe(kv.first));
      continue;
    }
    const std::string name = kv.first.Scalar();
    Item key_item{kv.first, oneBased(km.line), oneBased(km.column), prefix + name};
    bool known = false;
    for (const char* a : allowed)
      known = known || name == a;
    if (!known)
    {
      std::string list;
      for (const char* a : allowed)
        list += (list.empty() ? "" : ", ") + std::string(a);
      error(key_item, "unknown field (expected one of: " + list + ")");
      continue;
    }
    if (const Item* first = find(fields, name.c_str()))
    {
      error(key_item, "duplicate field (first given at line " + std::to_string(first->line) + ")");
      continue;
    }
    fields.push_back(Field{name, child(kv.first, kv.second, prefix + name)});
  }
  for (const char* r : required)
  {
    if (!find(fields, r))
      error(Item{at.node, at.line, at.column, prefix + r}, "missing required field");
  }
  return true;
}

bool Parser::openSequence(const Item& at, const std::string& what, std::vector<Item>& elements)
{
  elements.clear();
  if (!at.node.IsSequence())
  {
    error(at, "expected a sequence of " + what + ", found " + describe(at.node));
    return false;
  }
  std::size_t i = 0;
  for (const auto& e : at.node)
  {
    const YAML::Mark m = e.Mark();
    Item it{e, oneBased(m.line), oneBased(m.column), at.path + "[" + std::to_string(i++) + "]"};
    if (it.line == 0)
    {
      it.line = at.line;
      it.column = at.column;
    }
    sink_.setMark(it.path, it.line, it.column);
    elements.push_back(it);
  }
  return true;
}

bool Parser::readDouble(const Item& at, double& out)
{
  if (!at.node.IsScalar() || at.node.Tag() == "!")
  {
    error(at, "expected a number, found " + describe(at.node));
    return false;
  }
  std::string text = at.node.Scalar();
  std::string body = text;
  if (!body.empty() && (body[0] == '+' || body[0] == '-'))
    body = body.substr(1);
  if (body == ".inf" || body == ".Inf" || body == ".INF" || body == ".nan" || body == ".NaN" ||
      body == ".NAN")
  {
    error(at, "must be a finite number, found " + text);
    return false;
  }
  if (!text.empty() && text[0] == '+')
    text = text.substr(1);
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, v);
  if (res.ec == std::errc::result_out_of_range && res.ptr == end)
  {
    // Too large is an error; too small (1e-400) is zero, as strtod reads it.
    v = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(v) || std::fabs(v) >= 1.0)
    {
      error(at, "must be a finite number, found " + at.node.Scalar());
      return false;
    }
    out = v;
    return true;
  }
  if (text.empty() || res.ec != std::errc() || res.ptr != end)
  {
    error(at, "expected a number, found " + describe(at.node));
    return false;
  }
  if (!std::isfinite(v))
  {
    error(at, "must be a finite number, found " + quoteScalar(at.node.Scalar()));
    return false;
  }
  out = v;
  return true;
}

bool Parser::readLimited(const Item& at, double& out, bool zero_allowed)
{
  double v = 0.0;
  if (!readDouble(at, v))
    return false;
  if (zero_allowed ? v < 0.0 : !(v > 0.0))
  {
    error(at, std::string(zero_allowed ? "must be >= 0" : "must be > 0") + ", found " +
                  detail::formatNumber(v));
    return false;
  }
  out = v;
  return true;
}

bool Parser::readInt(const Item& at, long long& out)
{
  if (!at.node.IsScalar() || at.node.Tag() == "!")
  {
    error(at, "expected an integer, found " + describe(at.node));
    return false;
  }
  std::string text = at.node.Scalar();
  if (!text.empty() && text[0] == '+')
    text = text.substr(1);
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, v);
  if (text.empty() || res.ec != std::errc() || res.ptr != end)
  {
    error(at, "expected an integer, found " + describe(at.node));
    return false;
  }
  out = v;
  return true;
}

bool Parser::readString(const Item& at, std::string& out)
{
  if (!at.node.IsScalar())
  {
    error(at, "expected a string, found " + describe(at.node));
    return false;
  }
  if (at.node.Scalar().empty())
  {
    error(at, "must not be empty");
    return false;
  }
  out = at.node.Scalar();
  return true;
}

bool Parser::readId(const Item& at, std::string& out)
{
  std::string s;
  if (!readString(at, s))
    return false;
  for (char c : s)
  {
    if (!isIdChar(c))
    {
      error(at, "an id may hold only letters, digits, '_', '-' and '.', found " + quoteScalar(s));
      return false;
    }
  }
  out = s;
  return true;
}

template <std::size_t N>
bool Parser::readNumbers(const Item& at, std::array<double, N>& out, bool positive)
{
  const std::string what = std::to_string(N) + " numbers";
  std::vector<Item> elements;
  if (!openSequence(at, what, elements))
    return false;
  if (elements.size() != N)
  {
    error(at, "expected " + what + ", found " + std::to_string(elements.size()));
    return false;
  }
  bool ok = true;
  std::array<double, N> v = out;
  for (std::size_t i = 0; i < N; ++i)
    ok = (positive ? readPositive(elements[i], v[i]) : readDouble(elements[i], v[i])) && ok;
  if (ok)
    out = v;
  return ok;
}

bool Parser::readPose(const Item& at, Pose2D& out)
{
  Fields f;
  if (!openMap(at, {"x", "y", "yaw"}, {"x", "y"}, f))
    return false;
  const Item* x = find(f, "x");
  const Item* y = find(f, "y");
  const Item* yaw = find(f, "yaw");
  Pose2D p = out;
  bool ok = x && y;  // missing ones were reported by openMap
  if (x)
    ok = readDouble(*x, p.x) && ok;
  if (y)
    ok = readDouble(*y, p.y) && ok;
  if (yaw)
    ok = readDouble(*yaw, p.yaw) && ok;
  if (ok)
    out = p;
  return ok;
}

bool Parser::readRect(const Item& at, Rect& out)
{
  Fields f;
  if (!openMap(at, {"min", "max"}, {"min", "max"}, f))
    return false;
  const Item* mn = find(f, "min");
  const Item* mx = find(f, "max");
  Rect r;
  const bool ok_min = mn && readNumbers(*mn, r.min, false);
  const bool ok_max = mx && readNumbers(*mx, r.max, false);
  if (!ok_min || !ok_max)
    return false;
  if (!(r.min[0] < r.max[0] && r.min[1] < r.max[1]))
  {
    error(at, "min must be less than max in x and y, found min " + detail::formatNumbers(r.min) +
                  ", max " + detail::formatNumbers(r.max));
    return false;
  }
  out = r;
  return true;
}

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
                      "start"},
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
}  // namespace

namespace detail
{
bool readGoal(const YAML::Node& root, GoalSpec& goal, GoalErrorSink& sink)
{
  return Parser(sink).parseRoot(root, goal);
}

}  // namespace detail
}  // namespace asm_planner
