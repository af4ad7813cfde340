/// @file test_executive_safe_state.cpp
/// The safe state before the operator: when no re-plan finds a way on, or none is left, the
/// setup tasks (ReturnComponent, ReleaseBrace) run first, and a setup task of that safe state
/// that fails is planned again. The other recovery levels are in test_executive_recovery.cpp.
#include <algorithm>

#include <gtest/gtest.h>

#include "asm_executive/executive.h"
#include "recovery_fixture.h"

using namespace asm_executive;
using asm_executive::test::completeFrom;
using asm_executive::test::Script;

using asm_executive::test::INSTALL_GOTO_C1;
using asm_executive::test::RecoveryTest;

TEST_F(RecoveryTest, NoPlanMakesTheRobotSafeBeforeAskingTheOperator)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  // No plan either way, but the planner knows how to put c1 back and release the brace.
  replanWithoutPlan(OutcomeCode::TIMEOUT, "no plan within 120 s");
  operator_.answers.push_back(Decision::retry());
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);

  // The setup ran before the operator was asked, who saw the robot empty-handed.
  const std::vector<std::string> after = eventsFrom("ReturnComponent/ReturnComponent/c1");
  ASSERT_GE(after.size(), 3u);
  EXPECT_EQ(after[1], "start ReleaseBrace/ReleaseBrace/c0");
  EXPECT_EQ(after[2], "operator");
  ASSERT_EQ(operator_.requests.size(), 1u);
  const DecisionContext& d = operator_.requests[0];
  EXPECT_EQ(d.carried, -1);
  EXPECT_EQ(d.braced, -1);
  EXPECT_EQ(d.step, 1);
  EXPECT_EQ(d.component_id, "c1");
  EXPECT_NE(d.reason.find("replan: TIMEOUT"), std::string::npos) << d.reason;
  EXPECT_NE(d.reason.find("safe state first (ReturnComponent c1, ReleaseBrace c0)"),
            std::string::npos)
      << d.reason;
  EXPECT_EQ(d.failure.type, FailureType::BLOCKED);

  // RETRY: the step runs again from its start of what the setup undid (c1 retrieved and the
  // structure braced again), and the assembly completes.
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 2);
  EXPECT_EQ(factory_.count("BraceStructure/Brace/c1"), 2);
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 4);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  const RecoveryCounters& c = ex->world().recoveries;
  EXPECT_EQ(c.replan, 1);
  EXPECT_EQ(c.replan_succeeded, 0);
  EXPECT_EQ(c.operator_requests, 1);
  const AssembleStructure& root = *ex->tree();
  ASSERT_EQ(root.childCount(), 6u);
  EXPECT_EQ(root.child(1).name(), "ReturnComponent");
  EXPECT_EQ(root.child(2).name(), "ReleaseBrace");
  EXPECT_EQ(root.child(3).kind(), "OperatorHold");
  EXPECT_EQ(root.child(3).status(), NodeStatus::SUCCEEDED);
  expectNothingRunning(*ex);
}

TEST_F(RecoveryTest, AbortAfterTheSafeStateLeavesTheComponentInItsSlot)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 100);
  replanWithoutPlan(OutcomeCode::INFEASIBLE, "no feasible assembly sequence");
  operator_.answers.push_back(Decision::abort("test"));
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  EXPECT_EQ(ex->failure()->type, FailureType::ABORTED);
  EXPECT_EQ(operator_.requests.size(), 1u);
  EXPECT_EQ(ex->world().carried, -1);
  EXPECT_EQ(ex->world().braced, -1);
  EXPECT_EQ(factory_.count("ReturnComponent"), 1);
  expectNothingRunning(*ex);
  EXPECT_EQ(factory_.running, 0);
}

/// One re-plan allowed; step 1's install drive (c1) is BLOCKED for good, so the re-plan's
/// plan fails the same way and the limit is reached holding c1, the crane bracing c0.
class ReplanLimitTest : public RecoveryTest
{
 protected:
  std::unique_ptr<Executive> makeBlocked()
  {
    ExecutiveConfig config;
    config.max_replans = 1;
    factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 100);
    return make(config);
  }
  /// Re-plans succeed; a setup_only request is answered with the setup tasks alone.
  void answerSetupOnly()
  {
    planner_.on_replan = [this](const ReplanQuery& q)
    {
      ReplanAnswer a = completeFrom(plan_, q);
      a.safe_setup = a.setup;
      if (q.setup_only)
      {
        a.setup.clear();
        a.steps.clear();
      }
      return a;
    };
  }
  /// The operator was asked once, told `why`, with the robot safe (nothing held, nothing
  /// braced); nothing runs.
  void expectAskedSafe(const Executive& ex, const std::string& why)
  {
    ASSERT_EQ(operator_.requests.size(), 1u);
    const DecisionContext& d = operator_.requests[0];
    EXPECT_EQ(d.carried, -1);
    EXPECT_EQ(d.braced, -1);
    EXPECT_NE(d.reason.find(why), std::string::npos) << d.reason;
    EXPECT_EQ(ex.world().carried, -1);
    EXPECT_EQ(ex.world().braced, -1);
    expectNothingRunning(ex);
  }
};

TEST_F(ReplanLimitTest, StillMakesTheRobotSafeBeforeAskingTheOperator)
{
  auto ex = makeBlocked();
  // The re-plan succeeds; at the limit only the setup tasks are asked for.
  answerSetupOnly();
  operator_.answers.push_back(Decision::abort("test"));
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  ASSERT_EQ(planner_.replan_calls, 2);
  EXPECT_FALSE(planner_.replan_queries[0].setup_only);
  EXPECT_TRUE(planner_.replan_queries[1].setup_only);
  EXPECT_EQ(planner_.replan_queries[1].carried, 1);
  EXPECT_EQ(ex->world().recoveries.replan, 1);
  // Twice ReturnComponent c1: the re-plan's setup, then the safe state before the operator.
  EXPECT_EQ(factory_.count("ReturnComponent"), 2);
  const auto returned =
      std::find(events_.rbegin(), events_.rend(), "start ReturnComponent/ReturnComponent/c1");
  const auto asked = std::find(events_.rbegin(), events_.rend(), "operator");
  ASSERT_NE(returned, events_.rend());
  ASSERT_NE(asked, events_.rend());
  EXPECT_LT(asked - events_.rbegin(), returned - events_.rbegin()) << "returned, then asked";
  expectAskedSafe(*ex,
                  "limit of 1 re-plans reached; the robot was brought to a safe state "
                  "first (ReturnComponent c1, ReleaseBrace c0)");
}

TEST_F(ReplanLimitTest, PlansTheSafeStateAgainWhenItsReturnIsBlocked)
{
  auto ex = makeBlocked();
  answerSetupOnly();
  // The re-plan's return succeeds; the safe state's is BLOCKED (and its two retries): the
  // return is planned again from where the robot stopped, and that one succeeds.
  const std::string put_back = "ReturnComponent/ReturnComponent/c1";
  factory_.add(put_back, Script::ok());
  factory_.add(put_back, Script::fail(FailureType::BLOCKED), 3);
  operator_.answers.push_back(Decision::abort("test"));
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  ASSERT_EQ(planner_.replan_calls, 3);
  EXPECT_TRUE(planner_.replan_queries[1].setup_only);
  EXPECT_TRUE(planner_.replan_queries[2].setup_only);
  EXPECT_EQ(planner_.replan_queries[2].carried, 1);
  EXPECT_EQ(ex->world().recoveries.replan, 1);
  EXPECT_EQ(factory_.count(put_back), 5);
  expectAskedSafe(*ex,
                  "the robot was brought to a safe state first (ReturnComponent c1, "
                  "ReleaseBrace c0)");
}

TEST_F(ReplanLimitTest, GivesUpTheSafeStateAfterThreeBlockedReturns)
{
  auto ex = makeBlocked();
  answerSetupOnly();
  const std::string put_back = "ReturnComponent/ReturnComponent/c1";
  factory_.add(put_back, Script::ok());
  factory_.add(put_back, Script::fail(FailureType::BLOCKED), 100);
  operator_.answers.push_back(Decision::abort("test"));
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  // The re-plan, then three safe states (each return with its two retries), then the operator.
  EXPECT_EQ(planner_.replan_calls, 4);
  EXPECT_EQ(factory_.count(put_back), 1 + 3 * 3);
  ASSERT_EQ(operator_.requests.size(), 1u);
  const DecisionContext& d = operator_.requests[0];
  EXPECT_EQ(d.carried, 1);  // still held, and the operator is told why
  EXPECT_NE(d.reason.find("the robot could not be brought to a safe state: its setup tasks "
                          "failed 3 times in a row"),
            std::string::npos)
      << d.reason;
  expectNothingRunning(*ex);
}

TEST_F(ReplanLimitTest, AsksTheOperatorWhenTheComponentCannotBeReturned)
{
  auto ex = makeBlocked();
  planner_.on_replan = [this](const ReplanQuery& q)
  {
    if (!q.setup_only)
      return completeFrom(plan_, q);
    ReplanAnswer a;
    a.code = OutcomeCode::INFEASIBLE;
    a.message = "setup: ReturnComponent of c1 to its slot: no path";
    return a;
  };
  operator_.answers.push_back(Decision::abort("test"));
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  ASSERT_EQ(planner_.replan_calls, 2);
  EXPECT_EQ(factory_.count("ReturnComponent"), 1);  // the re-plan's only
  ASSERT_EQ(operator_.requests.size(), 1u);
  const DecisionContext& d = operator_.requests[0];
  EXPECT_EQ(d.carried, 1);  // the operator is told it is still held
  EXPECT_NE(d.reason.find("limit of 1 re-plans reached; setup tasks: INFEASIBLE (setup: "
                          "ReturnComponent of c1 to its slot: no path)"),
            std::string::npos)
      << d.reason;
  expectNothingRunning(*ex);
}
