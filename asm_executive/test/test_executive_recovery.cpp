/// @file test_executive_recovery.cpp
/// The recovery levels in the paper's order: contingency retries, repair, re-plan with setup
/// tasks, operator decisions (RETRY, DONE_BY_HAND, ABORT); halting; operator mode. The
/// contingencies alone are in test_executive_contingency.cpp, the safe state before the
/// operator in test_executive_safe_state.cpp.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "asm_executive/executive.h"
#include "recovery_fixture.h"

using namespace asm_executive;
using asm_executive::test::completeFrom;
using asm_executive::test::FakeFactory;
using asm_executive::test::FakeOperator;
using asm_executive::test::FakePlanner;
using asm_executive::test::makePlan;
using asm_executive::test::Script;

using asm_executive::test::INSTALL_GOTO_C1;
using asm_executive::test::RecoveryTest;

TEST_F(RecoveryTest, EscalationOrderIsRetryRepairReplanOperator)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 100);
  operator_.answers.push_back(Decision::abort("test"));
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);

  const std::vector<std::string> expected = {"start " + INSTALL_GOTO_C1,
                                             "start " + INSTALL_GOTO_C1,
                                             "start " + INSTALL_GOTO_C1,
                                             "repair 1",
                                             "replan",
                                             "replan",
                                             "operator"};
  EXPECT_EQ(eventsFrom(INSTALL_GOTO_C1), expected);
  EXPECT_EQ(planner_.repair_calls, 1);
  // INFEASIBLE with the failed edge impassable, then again with it allowed (INFEASIBLE too).
  ASSERT_EQ(planner_.replan_calls, 2);
  EXPECT_EQ(planner_.replan_queries[0].impassable.size(), 1u);
  EXPECT_TRUE(planner_.replan_queries[1].impassable.empty());
  EXPECT_EQ(operator_.requests.size(), 1u);
  const RecoveryCounters& c = ex->world().recoveries;
  EXPECT_EQ(c.contingency, 2);
  EXPECT_EQ(c.repair, 1);
  EXPECT_EQ(c.repair_succeeded, 0);
  EXPECT_EQ(c.replan, 1);
  EXPECT_EQ(c.operator_requests, 1);

  // What each level was told.
  const Failure& f = planner_.repair_failures[0];
  EXPECT_EQ(f.type, FailureType::BLOCKED);
  EXPECT_EQ(f.behaviour, "Goto");
  EXPECT_EQ(f.subtask, "InstallComponent");
  EXPECT_EQ(f.step, 1);
  EXPECT_EQ(f.component_id, "c1");
  EXPECT_TRUE(f.carrying);
  EXPECT_TRUE(f.has_robot_pose);
  const ReplanQuery& q = planner_.replan_queries[0];
  EXPECT_EQ(q.installed, std::vector<int>{0});
  EXPECT_EQ(q.carried, 1);
  EXPECT_EQ(q.braced, 0);
  ASSERT_EQ(q.impassable.size(), 1u);
  EXPECT_EQ(q.impassable[0].state, std::vector<int>{0});
  EXPECT_EQ(q.impassable[0].component, 1);
  const DecisionContext& d = operator_.requests[0];
  EXPECT_EQ(d.step, 1);
  EXPECT_EQ(d.component_id, "c1");
  EXPECT_EQ(d.carried, 1);
  EXPECT_NE(d.reason.find("replan: INFEASIBLE"), std::string::npos) << d.reason;
  EXPECT_EQ(d.failure.history.size(), 3u);  // contingency, repair, replan

  // ABORT: the assembly fails, nothing is left running.
  ASSERT_TRUE(ex->failure().has_value());
  EXPECT_EQ(ex->failure()->type, FailureType::ABORTED);
  EXPECT_NE(ex->failure()->message.find("BLOCKED"), std::string::npos);
  expectNothingRunning(*ex);
  EXPECT_EQ(factory_.running, 0);
}

TEST_F(RecoveryTest, RepairOfInstallDoesNotRetrieveTheCarriedComponentAgain)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  const Pose2D detour{7.0, 7.0, 0.5};
  repairWith(
      [&](StepParams& s)
      {
        s.approach = 1;
        s.install_path = {s.install_path.front(), detour, Pose2D{1.0, 2.0, 0.0}};
      });
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls, 1);
  EXPECT_EQ(planner_.replan_calls, 0);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);
  EXPECT_EQ(factory_.count("RetrieveComponent/Align/c1"), 1);
  EXPECT_EQ(factory_.count("RetrieveComponent/Manipulate/c1"), 1);
  EXPECT_EQ(factory_.count("BraceStructure/Brace/c1"), 1);
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 4);
  // The last install drive used the repaired path.
  const BehaviourParams* last = nullptr;
  for (const BehaviourParams& p : factory_.params)
    if (FakeFactory::keyOf(p) == INSTALL_GOTO_C1)
      last = &p;
  ASSERT_NE(last, nullptr);
  ASSERT_EQ(last->waypoints.size(), 3u);
  EXPECT_DOUBLE_EQ(last->waypoints[1].x, detour.x);
  const auto& step = dynamic_cast<const AssembleComponent&>(ex->tree()->child(1));
  EXPECT_EQ(step.repairs(), 1);
  EXPECT_EQ(step.step().approach, 1);
  EXPECT_EQ(ex->progress().steps[1].approach, 1);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ex->world().recoveries.repair_succeeded, 1);
  // The latest recovery (the repair) names the failure it acted on.
  EXPECT_NE(ex->world().recoveries.last_failure.find("BLOCKED"), std::string::npos)
      << ex->world().recoveries.last_failure;
}

TEST_F(RecoveryTest, RepairOfRetrieveRerunsRetrieveWithNewParameters)
{
  auto ex = make();
  factory_.add("RetrieveComponent/Align/c0", Script::fail(FailureType::MARKERS_NOT_VISIBLE), 4);
  repairWith([](StepParams& s) { s.retrieve_markers = {100, 101}; });
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls, 1);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c0"), 2);
  EXPECT_EQ(factory_.count("RetrieveComponent/Align/c0"), 5);
  EXPECT_EQ(factory_
                .params[std::find(factory_.started.begin(), factory_.started.end(),
                                  "RetrieveComponent/Manipulate/c0") -
                        factory_.started.begin() - 1]
                .markers,
            (std::vector<int>{100, 101}));
}

TEST_F(RecoveryTest, RepairCanReparameteriseTheFollowingSteps)
{
  auto ex = make();
  factory_.add("InstallComponent/Goto/c0", Script::fail(FailureType::BLOCKED), 3);
  planner_.on_repair = [this](int step, const Failure&)
  {
    RepairAnswer a;
    a.code = OutcomeCode::SUCCESS;
    a.step = plan_.steps[static_cast<std::size_t>(step)];
    a.following = {plan_.steps[1], plan_.steps[2]};
    a.following[0].retrieve_path = {Pose2D{9.0, 9.0, 0.0}};
    return a;
  };
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  const auto it =
      std::find(factory_.started.begin(), factory_.started.end(), "RetrieveComponent/Goto/c1");
  ASSERT_NE(it, factory_.started.end());
  const BehaviourParams& p =
      factory_.params[static_cast<std::size_t>(it - factory_.started.begin())];
  ASSERT_EQ(p.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(p.waypoints[0].x, 9.0);
}

TEST_F(RecoveryTest, AfterARepairTheReplanBacksOutAlongTheDriveAsFirstPlanned)
{
  // Campaign run 6: the carrying drive stopped in a turn; the repairs planned a turn in place
  // from there, which stopped too. Backing out along the repaired drive (a few centimetres
  // from where the robot stood) found no way; the drive it came along is the plan's.
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 100);
  int repairs = 0;
  planner_.on_repair = [this, &repairs](int step, const Failure&)
  {
    RepairAnswer a;
    a.code = OutcomeCode::SUCCESS;
    a.step = plan_.steps[static_cast<std::size_t>(step)];
    a.step->install_path = {Pose2D{5.0 + repairs, 5.0, 2.4}, Pose2D{5.0 + repairs, 5.0, 0.8}};
    ++repairs;
    return a;
  };
  replanToGoal();
  run(*ex);
  ASSERT_GE(repairs, 1);
  ASSERT_GE(planner_.replan_calls, 1);
  const std::vector<Pose2D>& planned = plan_.steps[1].install_path;
  const std::vector<Pose2D>& retrace = planner_.replan_queries[0].retrace;
  ASSERT_EQ(retrace.size(), planned.size());
  for (std::size_t i = 0; i < planned.size(); ++i)
  {
    EXPECT_EQ(retrace[i].x, planned[i].x);
    EXPECT_EQ(retrace[i].y, planned[i].y);
    EXPECT_EQ(retrace[i].yaw, planned[i].yaw);
  }
}

TEST_F(RecoveryTest, ARepairBeforeTheGraspChangesTheDriveToBackOutAlong)
{
  // The retrieve drive was repaired, with a new install drive: that is the one the robot
  // carries along, and the one a re-plan backs out along.
  auto ex = make();
  factory_.add("RetrieveComponent/Goto/c1", Script::fail(FailureType::BLOCKED), 3);
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 100);
  const std::vector<Pose2D> repaired{Pose2D{1.0, 2.0, 0.0}, Pose2D{3.0, 2.0, 0.0}};
  int repairs = 0;
  planner_.on_repair = [this, &repairs, &repaired](int step, const Failure&)
  {
    RepairAnswer a;
    if (repairs++ > 0)
    {
      a.code = OutcomeCode::NO_REPAIR;
      return a;
    }
    a.code = OutcomeCode::SUCCESS;
    a.step = plan_.steps[static_cast<std::size_t>(step)];
    a.step->install_path = repaired;
    return a;
  };
  replanToGoal();
  run(*ex);
  ASSERT_GE(planner_.replan_calls, 1);
  const std::vector<Pose2D>& retrace = planner_.replan_queries[0].retrace;
  ASSERT_EQ(retrace.size(), repaired.size());
  EXPECT_EQ(retrace[0].x, repaired[0].x);
  EXPECT_EQ(retrace[1].x, repaired[1].x);
}

TEST_F(RecoveryTest, AReplanKnowsWhereTheRepositionLeftTheStructure)
{
  // Step 3 (c2) moves the structure 1 cm (its RepositionStructure), then its carrying drive
  // fails: the re-plan's setup drives are planned round the structure where it stands.
  auto ex = make();
  factory_.add("InstallComponent/Goto/c2", Script::fail(FailureType::BLOCKED), 3);
  replanToGoal();
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  ASSERT_EQ(planner_.replan_calls, 1);
  EXPECT_EQ(planner_.replan_queries[0].carried, 2);
  EXPECT_DOUBLE_EQ(planner_.replan_queries[0].structure_dx, plan_.steps[2].reposition.dx);
  EXPECT_DOUBLE_EQ(planner_.replan_queries[0].structure_dy, plan_.steps[2].reposition.dy);
  EXPECT_DOUBLE_EQ(ex->world().structure_dx, plan_.steps[2].reposition.dx);
}

TEST_F(RecoveryTest, ARepositionStoppedPartWayLeavesTheStructurePartWay)
{
  // Step 3's RepositionStructure stops half-way at every start (the moving structure would
  // hit the robot): each start moved the structure half of what was left to move, and the
  // repair is asked with the structure where the crane left it, not at its placement.
  auto ex = make();
  const std::string key = "RepositionStructure/Reposition/c2";
  factory_.add(key, Script::fail(FailureType::COLLISION_STOP, 1, 0.5), 20);
  int starts_at_repair = -1;
  planner_.on_repair = [&](int, const Failure&)
  {
    if (starts_at_repair < 0)
      starts_at_repair = factory_.count(key);
    RepairAnswer a;
    a.code = OutcomeCode::NO_REPAIR;
    return a;
  };
  replanToGoal();
  run(*ex);
  ASSERT_GE(planner_.repair_calls, 1);
  ASSERT_GT(starts_at_repair, 0);
  const double left = std::pow(0.5, starts_at_repair);
  const CraneParams& move = plan_.steps[2].reposition;
  ASSERT_NE(move.dx, 0.0);
  EXPECT_NEAR(planner_.repair_failures[0].structure_dx, move.dx * (1.0 - left), 1e-12);
  EXPECT_NEAR(planner_.repair_failures[0].structure_dy, move.dy * (1.0 - left), 1e-12);
  ASSERT_GE(planner_.replan_calls, 1);
  EXPECT_NEAR(planner_.replan_queries[0].structure_dx, move.dx * (1.0 - left), 1e-12);
}

TEST_F(RecoveryTest, NoRepairReplansWithSetupTasksFirst)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  replanToGoal();
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls, 1);
  ASSERT_EQ(planner_.replan_calls, 1);
  EXPECT_EQ(planner_.replan_queries[0].carried, 1);
  EXPECT_EQ(planner_.replan_queries[0].braced, 0);
  // The carrying drive it was on, for a ReturnComponent that must back out along it.
  const StepParams& failed = plan_.steps[1];
  ASSERT_EQ(planner_.replan_queries[0].retrace.size(), failed.install_path.size());
  EXPECT_EQ(planner_.replan_queries[0].retrace.back().x, failed.install_path.back().x);
  EXPECT_EQ(planner_.replan_queries[0].retrace_approach, failed.approach);
  // No reposition yet (step 3 has the plan's only one): the structure at its placement.
  EXPECT_EQ(planner_.replan_queries[0].structure_dx, 0.0);
  EXPECT_EQ(planner_.replan_queries[0].structure_dy, 0.0);
  EXPECT_TRUE(operator_.requests.empty());

  // Tree: step 1 (done), ReturnComponent, ReleaseBrace, the new steps for c1 and c2.
  const AssembleStructure& root = *ex->tree();
  ASSERT_EQ(root.childCount(), 5u);
  EXPECT_EQ(root.child(0).name(), "AssembleComponent");
  EXPECT_EQ(root.child(1).name(), "ReturnComponent");
  EXPECT_EQ(root.child(2).name(), "ReleaseBrace");
  EXPECT_EQ(dynamic_cast<const AssembleComponent&>(root.child(3)).step().component_id, "c1");
  EXPECT_EQ(dynamic_cast<const AssembleComponent&>(root.child(3)).step().approach, 11);
  EXPECT_EQ(root.generation(), 2);
  EXPECT_EQ(ex->progress().steps.size(), 2u);

  // The setup tasks ran first, in order, then c1 was retrieved anew.
  const std::vector<std::string> after = eventsFrom("ReturnComponent/ReturnComponent/c1");
  ASSERT_GE(after.size(), 3u);
  EXPECT_EQ(after[1], "start ReleaseBrace/ReleaseBrace/c0");
  EXPECT_EQ(after[2], "start RetrieveComponent/Goto/c1");
  EXPECT_EQ(factory_.count("BraceStructure/Brace/c1"), 2);  // braced again after the release
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ex->world().carried, -1);
  EXPECT_EQ(ex->world().recoveries.replan_succeeded, 1);
}

TEST_F(RecoveryTest, InfeasibleReplanTriesTheFailedEdgeAgain)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  planner_.on_replan = [&](const ReplanQuery& q)
  {
    if (!q.impassable.empty())  // the failed edge was the only way on
      return ReplanAnswer{OutcomeCode::INFEASIBLE, "no feasible assembly sequence", {}, {}, {}};
    return completeFrom(plan_, q);
  };
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  ASSERT_EQ(planner_.replan_calls, 2);
  EXPECT_EQ(planner_.replan_queries[0].impassable.size(), 1u);
  EXPECT_TRUE(planner_.replan_queries[1].impassable.empty());
  EXPECT_EQ(planner_.replan_queries[1].carried, 1);
  const RecoveryCounters& c = ex->world().recoveries;
  EXPECT_EQ(c.replan, 1);  // one re-plan, two planner calls
  EXPECT_EQ(c.replan_succeeded, 1);
  EXPECT_EQ(c.operator_requests, 0);
  EXPECT_EQ(factory_.count("ReturnComponent"), 1);  // back to the clean state first
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, NoSetupTasksWhenNothingIsCarriedOrBraced)
{
  auto ex = make();
  factory_.add("RetrieveComponent/Goto/c0", Script::fail(FailureType::BLOCKED), 3);
  replanToGoal();
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  ASSERT_EQ(planner_.replan_calls, 1);
  EXPECT_EQ(planner_.replan_queries[0].carried, -1);
  EXPECT_EQ(planner_.replan_queries[0].braced, -1);
  EXPECT_EQ(factory_.count("ReturnComponent"), 0);
  EXPECT_EQ(factory_.count("ReleaseBrace"), 0);
  EXPECT_EQ(ex->tree()->childCount(), 3u);
}

TEST_F(RecoveryTest, FailedSetupTaskIsReplannedAgain)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  factory_.add("ReturnComponent/ReturnComponent/c1", Script::fail(FailureType::BLOCKED), 3);
  replanToGoal();
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  ASSERT_EQ(planner_.replan_calls, 2);
  EXPECT_EQ(planner_.replan_queries[1].carried, 1);  // still holding it
  EXPECT_TRUE(planner_.replan_queries[1].impassable.empty());
  EXPECT_EQ(factory_.count("ReturnComponent"), 4);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, OperatorRetryRerunsTheStepAfterWaiting)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  operator_.delay_polls = 5;
  operator_.answers.push_back(Decision::retry());
  while (operator_.requests.empty())
    ex->tick();
  // Waiting: the tree runs, nothing moves.
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(ex->tick(), NodeStatus::RUNNING);
  EXPECT_EQ(factory_.running, 0);
  const auto nodes = ex->snapshot();
  EXPECT_TRUE(nodes[0].waiting);
  EXPECT_EQ(countStatus(nodes, NodeStatus::RUNNING), 1);
  EXPECT_NE(nodes[0].handlers[1].find("waiting"), std::string::npos);

  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 4);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);  // still carrying
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, DoneByHandUpdatesTheStateAndReplans)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  int replans = 0;
  planner_.on_replan = [&](const ReplanQuery& q)
  {
    if (++replans <= 2)  // with the failed edge impassable, and with it allowed again
      return ReplanAnswer{OutcomeCode::INFEASIBLE, "blocked everywhere", {}, {}, {}};
    return completeFrom(plan_, q);
  };
  operator_.answers.push_back(Decision::doneByHand({0, 1}));
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  ASSERT_EQ(planner_.replan_calls, 3);
  const ReplanQuery& q = planner_.replan_queries[2];
  EXPECT_EQ(q.installed, (std::vector<int>{0, 1}));
  EXPECT_EQ(q.carried, -1);
  EXPECT_EQ(q.braced, -1);
  EXPECT_EQ(factory_.count("InstallComponent/Manipulate/c1"), 0);  // done by hand
  EXPECT_EQ(factory_.count("InstallComponent/Manipulate/c2"), 1);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, DoneByHandAsksAgainWhenTheReplanFails)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  operator_.answers.push_back(Decision::doneByHand({0, 1}));
  operator_.answers.push_back(Decision::abort());
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  ASSERT_EQ(operator_.requests.size(), 2u);
  EXPECT_EQ(operator_.requests[1].installed, (std::vector<int>{0, 1}));
  EXPECT_NE(operator_.requests[1].reason.find("done by hand"), std::string::npos);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1}));
  EXPECT_EQ(ex->failure()->type, FailureType::ABORTED);
}

TEST_F(RecoveryTest, AbortWithConcurrentCraneLeavesNothingRunning)
{
  ExecutiveConfig config;
  config.crane_parallel = true;
  auto ex = make(config);
  factory_.add("BraceStructure/Brace/c1", Script::hang());
  factory_.add("RetrieveComponent/Goto/c1", Script::fail(FailureType::DROPPED, 3));
  operator_.answers.push_back(Decision::abort());
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  EXPECT_EQ(ex->failure()->type, FailureType::ABORTED);
  EXPECT_EQ(ex->tree()->child(1).child(1).status(), NodeStatus::HALTED);  // the Brace
  expectNothingRunning(*ex);
  EXPECT_EQ(factory_.running, 0);
  EXPECT_GE(factory_.halts, 1);
}

TEST_F(RecoveryTest, OperatorModeAsksTheOperatorInsteadOfThePlanner)
{
  ExecutiveConfig config;
  config.operator_mode = true;
  auto ex = make(config);
  EXPECT_TRUE(ex->tree()->child(0).handlers().empty());
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  operator_.answers.push_back(Decision::retry());
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls, 0);
  EXPECT_EQ(planner_.replan_calls, 0);
  EXPECT_EQ(operator_.requests.size(), 1u);
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 4);  // 3 failed (2 retries), then the RETRY
}

TEST_F(RecoveryTest, EstopGoesStraightToTheOperator)
{
  auto ex = make();
  factory_.add("RetrieveComponent/Goto/c2", Script::fail(FailureType::ESTOP));
  operator_.answers.push_back(Decision::abort());
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c2"), 1);
  EXPECT_EQ(planner_.repair_calls, 0);
  EXPECT_EQ(planner_.replan_calls, 0);
  ASSERT_EQ(operator_.requests.size(), 1u);
  EXPECT_EQ(operator_.requests[0].failure.type, FailureType::ESTOP);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1}));
}

TEST_F(RecoveryTest, MissingBehaviourGoesToTheOperatorWhoFinishesByHand)
{
  auto ex = make();
  factory_.missing.insert(BehaviourKind::REPOSITION);
  replanToGoal();
  operator_.answers.push_back(Decision::doneByHand({0, 1, 2}));
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls, 0);
  ASSERT_EQ(operator_.requests.size(), 1u);
  EXPECT_EQ(operator_.requests[0].failure.type, FailureType::UNAVAILABLE);
  EXPECT_EQ(operator_.requests[0].failure.subtask, "RepositionStructure");
  ASSERT_EQ(planner_.replan_calls, 1);  // from the structure done by hand: nothing left
  EXPECT_EQ(planner_.replan_queries[0].installed, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ex->progress().steps.size(), 0u);
}

TEST_F(RecoveryTest, RepairLimitThenReplanThenFailureWithoutOperator)
{
  ExecutiveConfig config;
  config.max_repairs_per_step = 2;
  config.max_replans = 1;
  auto ex = make(config, false);
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::STALLED), 100);
  repairWith([](StepParams&) {});  // "repairs" that do not help
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  EXPECT_EQ(planner_.repair_calls, 2);
  EXPECT_EQ(planner_.replan_calls, 2);  // one re-plan: the failed edge impassable, then allowed
  EXPECT_EQ(ex->world().recoveries.replan, 1);
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 9);  // 3 runs of 1 + 2 retries
  ASSERT_TRUE(ex->failure().has_value());
  EXPECT_EQ(ex->failure()->type, FailureType::STALLED);
  const Failure f = *ex->failure();
  const std::vector<std::string>& h = f.history;
  ASSERT_EQ(h.size(), 3u) << f.describe();
  EXPECT_NE(h[1].find("limit of 2 repairs"), std::string::npos);
  EXPECT_NE(h[2].find("replan: INFEASIBLE"), std::string::npos);
  EXPECT_NE(h[2].find("with the failed edge allowed again: INFEASIBLE"), std::string::npos) << h[2];
  expectNothingRunning(*ex);
}

TEST_F(RecoveryTest, HaltWhileWaitingForTheOperatorWithdrawsTheRequest)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  while (operator_.requests.empty())
    ex->tick();
  ex->tick();
  ex->halt();
  EXPECT_EQ(operator_.cancels, 1);
  EXPECT_EQ(ex->status(), NodeStatus::HALTED);
  expectNothingRunning(*ex);
}

TEST_F(RecoveryTest, HaltDuringABehaviourStopsIt)
{
  auto ex = make();
  factory_.add("InstallComponent/Align/c1", Script::hang());
  while (factory_.count("InstallComponent/Align/c1") == 0)
    ex->tick();
  EXPECT_EQ(factory_.running, 1);
  ex->halt();
  EXPECT_EQ(factory_.running, 0);
  EXPECT_EQ(ex->status(), NodeStatus::HALTED);
  expectNothingRunning(*ex);
  EXPECT_EQ(ex->world().carried, 1);
  EXPECT_EQ(ex->progress().next_step, 1);
}
