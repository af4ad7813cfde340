#include "asm_planner/goal_parser.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "goal_internal.h"

namespace asm_planner
{
std::string GoalError::str() const
{
  std::string out = file;
  if (line > 0)
  {
    out += ":" + std::to_string(line);
    if (column > 0)
      out += ":" + std::to_string(column);
  }
  out += ": ";
  if (!field.empty())
    out += field + ": ";
  return out + problem;
}

namespace detail
{
void GoalErrorSink::setMark(const std::string& path, int line, int column)
{
  marks_.emplace(path, std::make_pair(line, column));
}

void GoalErrorSink::add(int line, int column, const std::string& path, const std::string& problem)
{
  if (full())
  {
    dropped_ = true;
    return;
  }
  errors_.push_back(GoalError{file_, line, column, path, problem});
}

void GoalErrorSink::add(const std::string& path, const std::string& problem)
{
  std::string p = path;
  while (!p.empty())
  {
    auto it = marks_.find(p);
    if (it != marks_.end())
      return add(it->second.first, it->second.second, path, problem);
    const std::size_t cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
  }
  add(0, 0, path, problem);
}

bool GoalErrorSink::clean(const std::string& prefix) const
{
  if (full())
    return false;
  // True when `a` is `b` or a field below it.
  auto within = [](const std::string& a, const std::string& b)
  {
    return a.compare(0, b.size(), b) == 0 &&
           (a.size() == b.size() || a[b.size()] == '.' || a[b.size()] == '[');
  };
  for (const GoalError& e : errors_)
  {
    // An error of an enclosing field (e.g. "robots: missing") spoils its children too.
    if (within(e.field, prefix) || (!e.field.empty() && within(prefix, e.field)))
      return false;
  }
  return true;
}

std::vector<GoalError> GoalErrorSink::take()
{
  std::vector<GoalError> out = std::move(errors_);
  if (dropped_)
    out.push_back(GoalError{file_, 0, 0, "",
                            "too many errors; stopped after " + std::to_string(MAX_GOAL_ERRORS)});
  errors_.clear();
  return out;
}

std::string formatNumber(double value)
{
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, res.ptr);
}

}  // namespace detail

namespace
{
using detail::GoalErrorSink;

int oneBased(int v)
{
  return v >= 0 ? v + 1 : 0;
}

/// Notes where each document starts and ignores everything else.
class DocumentCounter : public YAML::EventHandler
{
 public:
  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override
  {
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override
  {
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override
  {
  }
  void OnMapEnd() override {}
};

GoalParseResult parseText(const std::string& text, GoalErrorSink& sink)
{
  GoalParseResult result;
  result.goal.source = sink.file();
  try
  {
    // Count the documents first, with a guard: yaml-cpp 0.7 reports a stray token such as a
    // lone ',' as an endless series of empty documents (YAML::LoadAll never returns).
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    bool stuck = false;
    for (int round = 0; round < 4 && parser.HandleNextDocument(counter); ++round)
    {
      const std::size_t n = counter.starts.size();
      if (n >= 2 && counter.starts[n - 1].pos == counter.starts[n - 2].pos)
      {
        stuck = true;
        break;
      }
    }
    if (stuck)
    {
      const YAML::Mark m = counter.starts.back();
      const std::size_t pos = static_cast<std::size_t>(std::max(m.pos, 0));
      sink.add(oneBased(m.line), oneBased(m.column), "",
               "YAML syntax error: unexpected " +
                   (pos < text.size() ? "'" + text.substr(pos, 1) + "'" : "end of file"));
    }
    else if (counter.starts.empty())
    {
      sink.addDocument(
          "the file is empty (expected a goal mapping with name, structure, "
          "placement, environment and robots)");
    }
    else if (counter.starts.size() > 1)
    {
      const YAML::Mark m = counter.starts[1];
      sink.add(oneBased(m.line), oneBased(m.column), "",
               "a second YAML document starts here; a goal file holds exactly one");
    }
    else
    {
      const YAML::Node root = YAML::Load(text);
      if (detail::readGoal(root, result.goal, sink))
        detail::validateGoal(result.goal, sink);
    }
  }
  catch (const YAML::Exception& e)
  {
    sink.add(oneBased(e.mark.line), oneBased(e.mark.column), "", "YAML syntax error: " + e.msg);
  }
  catch (const std::exception& e)
  {
    sink.addDocument(std::string("cannot read the YAML: ") + e.what());
  }
  catch (...)
  {
    sink.addDocument("cannot read the YAML (unknown error)");
  }
  result.errors = sink.take();
  if (result.errors.empty())
  {
    result.outcome = Outcome::success("goal '" + result.goal.name + "' read from " + sink.file());
    return result;
  }
  std::string msg = result.errors.front().str();
  if (result.errors.size() > 1)
    msg += " (and " + std::to_string(result.errors.size() - 1) + " more errors)";
  result.outcome = Outcome::failure(StatusCode::INVALID_GOAL, msg);
  const std::string source = result.goal.source;
  result.goal = GoalSpec();  // never hand out a partly valid goal
  result.goal.source = source;
  return result;
}

}  // namespace

GoalParseResult parseGoalString(const std::string& yaml_text, const std::string& source_name)
{
  try
  {
    GoalErrorSink sink(source_name);
    return parseText(yaml_text, sink);
  }
  catch (...)  // e.g. std::bad_alloc: still an answer, never an exception
  {
    GoalParseResult result;
    result.goal.source = source_name;
    result.errors.push_back(GoalError{source_name, 0, 0, "", "internal error while reading"});
    result.outcome = Outcome::failure(StatusCode::INVALID_GOAL, result.errors.back().str());
    return result;
  }
}

GoalParseResult parseGoalFile(const std::string& path)
{
  std::string text;
  std::string problem;
  errno = 0;
  if (std::FILE* f = std::fopen(path.c_str(), "rb"))
  {
    char buf[65536];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0)
      text.append(buf, n);
    if (std::ferror(f))
      problem = std::string("cannot read the file: ") + std::strerror(errno ? errno : EIO);
    std::fclose(f);
  }
  else
  {
    problem = std::string("cannot open the file: ") + std::strerror(errno ? errno : ENOENT);
  }
  if (problem.empty())
    return parseGoalString(text, path);
  GoalParseResult result;
  result.goal.source = path;
  result.errors.push_back(GoalError{path, 0, 0, "", problem});
  result.outcome = Outcome::failure(StatusCode::INVALID_GOAL, result.errors.back().str());
  return result;
}

}  // namespace asm_planner
