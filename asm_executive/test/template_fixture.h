/// @file template_fixture.h
/// What the template tests share: a fixture with fake behaviours, planner, operator and a
/// manual clock, a run-to-the-end loop, and the InstallComponent behaviours of a component.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "asm_executive/executive.h"
#include "fakes.h"

namespace asm_executive
{
namespace test
{
/// Ticks `ex` until it ends (every tick advances `clock` by 0.1 s); the number of ticks.
inline int runToEnd(Executive& ex, ManualClock& clock, int max = 1000)
{
  int n = 0;
  while (!isTerminal(ex.tick()) && ++n < max)
    clock.advance(0.1);
  return n;
}

/// The behaviours of sub-task `subtask` started for component `id`, in order
/// ("InstallComponent/Goto", ...); the parameters of its Gotos in `gotos` when given.
inline std::vector<std::string> subTaskBehaviours(const FakeFactory& factory,
                                                  const std::string& subtask, const std::string& id,
                                                  std::vector<BehaviourParams>* gotos = nullptr)
{
  const std::string head = subtask + "/";
  const std::string tail = "/" + id;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < factory.started.size(); ++i)
  {
    const std::string& k = factory.started[i];
    if (k.rfind(head, 0) != 0 || k.find(tail) == std::string::npos)
      continue;
    names.push_back(k.substr(0, k.find(tail)));
    if (gotos && factory.params[i].kind == BehaviourKind::GOTO)
      gotos->push_back(factory.params[i]);
  }
  return names;
}

/// subTaskBehaviours of InstallComponent.
inline std::vector<std::string> installBehaviours(const FakeFactory& factory, const std::string& id,
                                                  std::vector<BehaviourParams>* gotos = nullptr)
{
  return subTaskBehaviours(factory, "InstallComponent", id, gotos);
}

class TemplateTest : public ::testing::Test
{
 protected:
  FakeFactory factory_;
  FakePlanner planner_;
  FakeOperator operator_;
  ManualClock clock_;
};
}  // namespace test
}  // namespace asm_executive
