// The goal reader's value readers: mappings, sequences, numbers, strings, ids, poses, rects.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "goal_reader_parser.h"

namespace asm_planner
{
namespace detail
{
namespace reader
{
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

}  // namespace reader
}  // namespace detail
}  // namespace asm_planner
