/// @file recovery_fixture.h
/// The fixture of the recovery tests (test_executive_recovery.cpp, test_executive_contingency.cpp):
/// a three-step plan on fake behaviours, planner and operator, with plain drives.
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "asm_executive/executive.h"
#include "fakes.h"

namespace asm_executive
{
namespace test
{
inline const std::string INSTALL_GOTO_C1 = "InstallComponent/Goto/c1";

class RecoveryTest : public ::testing::Test
{
 protected:
  void SetUp() override
  {
    factory_.events = &events_;
    planner_.events = &events_;
    operator_.events = &events_;
    plan_ = makePlan(3);
  }
  /// Recovery is tested on plain drives (one Goto per drive); docking has its own test.
  static ExecutiveConfig plainDrives(ExecutiveConfig config = ExecutiveConfig())
  {
    config.dock_align = false;
    return config;
  }
  std::unique_ptr<Executive> make(const ExecutiveConfig& given = ExecutiveConfig(),
                                  bool with_operator = true)
  {
    const ExecutiveConfig config = plainDrives(given);
    auto ex = std::make_unique<Executive>(config, factory_, planner_,
                                          with_operator ? &operator_ : nullptr, clock_);
    ex->load(plan_);
    return ex;
  }
  NodeStatus run(Executive& ex, int max = 2000)
  {
    for (int n = 0; n < max && !isTerminal(ex.tick()); ++n)
      clock_.advance(0.1);
    return ex.status();
  }
  /// The events from the first start of `key` on.
  std::vector<std::string> eventsFrom(const std::string& key) const
  {
    auto it = std::find(events_.begin(), events_.end(), "start " + key);
    return std::vector<std::string>(it, events_.end());
  }
  /// Repair answers that re-parameterise with `edit`.
  void repairWith(std::function<void(StepParams&)> edit)
  {
    planner_.on_repair = [this, edit](int step, const Failure&)
    {
      RepairAnswer a;
      a.code = OutcomeCode::SUCCESS;
      a.step = plan_.steps[static_cast<std::size_t>(step)];
      edit(*a.step);
      return a;
    };
  }
  void replanToGoal()
  {
    planner_.on_replan = [this](const ReplanQuery& q) { return completeFrom(plan_, q); };
  }
  /// Re-plans that find no plan (`code`) but still answer the setup tasks to a safe state.
  void replanWithoutPlan(OutcomeCode code, const std::string& message)
  {
    planner_.on_replan = [this, code, message](const ReplanQuery& q)
    {
      ReplanAnswer a{code, message, {}, {}, {}};
      a.safe_setup = completeFrom(plan_, q).setup;
      return a;
    };
  }
  /// The modes of every Manipulate started under `key`, in order.
  std::vector<ManipulateMode> modesOf(const std::string& key) const
  {
    std::vector<ManipulateMode> modes;
    for (const BehaviourParams& p : factory_.params)
      if (FakeFactory::keyOf(p) == key)
        modes.push_back(p.mode);
    return modes;
  }
  /// The behaviours started under `subtask` for component `id`, in order.
  std::vector<std::string> startedFor(const std::string& subtask, const std::string& id) const
  {
    std::vector<std::string> keys;
    for (const std::string& k : factory_.started)
      if (k.rfind(subtask + "/", 0) == 0 && k.find("/" + id) != std::string::npos)
        keys.push_back(k);
    return keys;
  }
  static void expectNothingRunning(const Executive& ex)
  {
    EXPECT_EQ(countStatus(ex.snapshot(), NodeStatus::RUNNING), 0) << snapshotToText(ex.snapshot());
  }

  std::vector<std::string> events_;
  FakeFactory factory_;
  FakePlanner planner_;
  FakeOperator operator_;
  ManualClock clock_;
  PlanData plan_;
};
}  // namespace test
}  // namespace asm_executive
