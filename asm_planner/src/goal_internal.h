/// @file goal_internal.h
/// Pieces shared by goal_parser.cpp, goal_validate.cpp and goal_writer.cpp (internal header).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "asm_planner/goal.h"
#include "asm_planner/goal_parser.h"

namespace YAML
{
class Node;
}

namespace asm_planner
{
namespace detail
{
/// Most errors reported for one file; after that one last error says the list was cut.
constexpr std::size_t MAX_GOAL_ERRORS = 50;

/// Collects the errors of one goal file and remembers where each field was found, so that
/// checks made after reading can still point at a line.
class GoalErrorSink
{
 public:
  explicit GoalErrorSink(std::string file) : file_(std::move(file)) {}

  /// Records where `path` starts (1-based; 0 when unknown).
  void setMark(const std::string& path, int line, int column);

  /// Adds an error at an explicit position (1-based; 0 when unknown).
  void add(int line, int column, const std::string& path, const std::string& problem);

  /// Adds an error at the recorded position of `path` or of its nearest recorded ancestor.
  void add(const std::string& path, const std::string& problem);

  /// Adds a problem of the whole document (no position, no field).
  void addDocument(const std::string& problem) { add(0, 0, "", problem); }

  /// True when no error names `prefix` or a field below it, and the sink is not full.
  bool clean(const std::string& prefix) const;

  /// True once MAX_GOAL_ERRORS errors were collected (further ones are dropped).
  bool full() const { return errors_.size() >= MAX_GOAL_ERRORS; }

  /// The errors, with a closing note when some were dropped.
  std::vector<GoalError> take();

  const std::string& file() const { return file_; }
  bool empty() const { return errors_.empty(); }

 private:
  std::string file_;
  std::vector<GoalError> errors_;
  std::map<std::string, std::pair<int, int>> marks_;
  bool dropped_ = false;
};

/// Shortest decimal text that reads back as exactly `value` ("0.1", "5", "-2.5e-07").
std::string formatNumber(double value);

/// `[a, b, ...]` with formatNumber.
template <typename Array>
std::string formatNumbers(const Array& values)
{
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? ", " : "") + formatNumber(values[i]);
  return out + "]";
}

/// Reads the YAML tree of a goal into `goal`, reporting every local problem (unknown or missing
/// fields, wrong types, values out of range). False when the document is not a mapping.
bool readGoal(const YAML::Node& root, GoalSpec& goal, GoalErrorSink& sink);

/// Cross-field checks of a goal whose fields were read without error (ids, geometry, bounds,
/// storage, obstacles). Sections that already have errors in `sink` are skipped.
void validateGoal(const GoalSpec& goal, GoalErrorSink& sink);

}  // namespace detail
}  // namespace asm_planner
