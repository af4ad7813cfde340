/// @file goal_parser.h
/// Strict reading and validation of goal files. Every problem is reported as
/// `FILE:LINE:COLUMN: FIELD.PATH: problem` (line/column when yaml-cpp knows them).
#pragma once

#include <string>
#include <vector>

#include "asm_planner/goal.h"
#include "asm_planner/outcome.h"

namespace asm_planner
{
/// One validation problem.
struct GoalError
{
  std::string file;
  int line = 0;       ///< 1-based; 0 when unknown
  int column = 0;     ///< 1-based; 0 when unknown
  std::string field;  ///< dotted path, e.g. "structure.beams[2].nodes[1]" ("" for the document)
  std::string problem;

  /// `file:line:column: field: problem` (parts that are unknown are left out).
  std::string str() const;
};

/// The result of reading a goal: SUCCESS with a goal, or INVALID_GOAL with every error found.
struct GoalParseResult
{
  Outcome outcome;
  GoalSpec goal;
  std::vector<GoalError> errors;
};

/// Reads and validates a goal file. Never throws; never returns a partly valid goal as SUCCESS.
GoalParseResult parseGoalFile(const std::string& path);

/// Same for YAML text; `source_name` stands for the file name in messages.
GoalParseResult parseGoalString(const std::string& yaml_text, const std::string& source_name);

/// Writes a goal back as YAML in the documented schema (what `lattice` prints); parsing the
/// output gives the same goal.
std::string goalToYaml(const GoalSpec& goal);

}  // namespace asm_planner
