/// @file scenario_goal.h
/// Test helper: a scenario shipped in asm_planner/scenarios, parsed.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "asm_planner/goal_parser.h"

namespace asm_planner
{
namespace test
{
/// scenarios/NAME parsed (a gtest failure naming the file and its first error when it fails).
inline GoalSpec scenarioGoal(const std::string& name)
{
  GoalParseResult r = parseGoalFile(std::string(ASM_PLANNER_SCENARIOS) + "/" + name);
  EXPECT_TRUE(r.outcome.ok()) << name << ": "
                              << (r.errors.empty() ? r.outcome.message : r.errors[0].str());
  return r.goal;
}
}  // namespace test
}  // namespace asm_planner
