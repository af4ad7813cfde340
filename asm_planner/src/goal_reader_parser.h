/// @file goal_reader_parser.h
/// The goal reader's YAML parser (not installed): the value readers (goal_reader_values.cpp)
/// and the section parsers (goal_reader.cpp) of one class.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>
#include <vector>

#include "goal_internal.h"

namespace asm_planner
{
namespace detail
{
namespace reader
{
/// A YAML node with the position to blame and its field path.
struct Item
{
  YAML::Node node;
  int line = 0;
  int column = 0;
  std::string path;
};

inline int oneBased(int v)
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
inline std::string quoteScalar(const std::string& text)
{
  std::string out;
  for (char ch : text.substr(0, 40))
    out += (static_cast<unsigned char>(ch) < 0x20) ? '?' : ch;
  return "'" + out + (text.size() > 40 ? "...'" : "'");
}

/// What a node is, for "found ..." in messages.
inline std::string describe(const YAML::Node& n)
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

inline bool isIdChar(char c)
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

}  // namespace reader
}  // namespace detail
}  // namespace asm_planner
