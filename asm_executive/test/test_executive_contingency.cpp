/// @file test_executive_contingency.cpp
/// Level 1, contingencies: retries (after relocalising Aligns), Reinstall and PickUpAgain (a
/// misaligned placement, a drop noticed by a Goto, by an Align, during the install), and the
/// repair when the component cannot be grasped where it fell.
#include <algorithm>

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

TEST_F(RecoveryTest, ContingencyAloneRecoversKnownFailures)
{
  auto ex = make();
  factory_.add("RetrieveComponent/Align/c0", Script::fail(FailureType::MARKERS_NOT_VISIBLE), 3);
  factory_.add("InstallComponent/Goto/c2", Script::fail(FailureType::STALLED), 2);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count("RetrieveComponent/Align/c0"), 4);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  EXPECT_TRUE(operator_.requests.empty());
  EXPECT_EQ(ex->world().recoveries.contingency, 5);
}

TEST_F(RecoveryTest, MisalignedInstallIsGraspedAgainAndReinstalled)
{
  auto ex = make();
  factory_.add("InstallComponent/Manipulate/c1", Script::fail(FailureType::MISALIGNED), 1);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  // INSTALL (misaligned), then the Reinstall fallback: GRASP where it lies, INSTALL.
  EXPECT_EQ(modesOf("InstallComponent/Manipulate/c1"),
            (std::vector<ManipulateMode>{ManipulateMode::INSTALL, ManipulateMode::GRASP,
                                         ManipulateMode::INSTALL}));
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  EXPECT_EQ(ex->world().recoveries.contingency, 1);
  EXPECT_NE(ex->world().recoveries.last_failure.find("MISALIGNED"), std::string::npos);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ex->world().carried, -1);
}

TEST_F(RecoveryTest, DroppedComponentIsGraspedAgainWhereItFell)
{
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::DROPPED));
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  // The drive, GRASP where it fell, the drive again, then the install.
  const std::vector<std::string> c1 = startedFor("InstallComponent", "c1");
  ASSERT_GE(c1.size(), 4u);
  EXPECT_EQ(c1[0], INSTALL_GOTO_C1);
  EXPECT_EQ(c1[1], "InstallComponent/Manipulate/c1");
  EXPECT_EQ(c1[2], INSTALL_GOTO_C1);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);
  EXPECT_EQ(ex->world().recoveries.contingency, 1);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, DropNoticedByTheAlignBeforeTheInstallIsGraspedAgain)
{
  // The drop ends whichever behaviour runs: here the Align before the install (a campaign run
  // lost n1_1 this way, fetched anew from its empty slot).
  auto ex = make();
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::DROPPED));
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  const std::vector<std::string> c1 = startedFor("InstallComponent", "c1");
  EXPECT_EQ(c1, (std::vector<std::string>{
                    INSTALL_GOTO_C1, "InstallComponent/Align/c1", "InstallComponent/Manipulate/c1",
                    "InstallComponent/Align/c1", "InstallComponent/Manipulate/c1"}));
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);
  EXPECT_EQ(ex->world().recoveries.contingency, 1);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ex->world().carried, -1);
}

TEST_F(RecoveryTest, DropDuringTheInstallIsGraspedAgainAndReinstalled)
{
  auto ex = make();
  factory_.add("InstallComponent/Manipulate/c1", Script::fail(FailureType::DROPPED), 1);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(modesOf("InstallComponent/Manipulate/c1"),
            (std::vector<ManipulateMode>{ManipulateMode::INSTALL, ManipulateMode::GRASP,
                                         ManipulateMode::INSTALL}));
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, DroppedComponentIsRetrievedAgainAfterRepair)
{
  // Not graspable where it fell: the step is repaired and the component fetched anew.
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::DROPPED));
  factory_.add("InstallComponent/Manipulate/c1", Script::fail(FailureType::GRASP_FAILED), 1);
  repairWith([](StepParams&) {});
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls, 1);
  EXPECT_FALSE(planner_.repair_failures[0].carrying);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 2);
  EXPECT_EQ(factory_.count("BraceStructure/Brace/c1"), 1);  // the brace held
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, BlockedGotoAlignsOnAnyMarkerBeforeEachRetry)
{
  ExecutiveConfig config;
  config.relocalise_on_retry = true;
  auto ex = make(config);
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 2);
  // Where the base stopped no marker is in view the first time: the retry follows anyway.
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE), 1);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  std::vector<std::string> kinds;  // what ran for c1's install, in order
  std::vector<int> every;          // the markers of every step of the plan
  for (const StepParams& step : plan_.steps)
    for (const auto* set : {&step.retrieve_markers, &step.install_markers})
      every.insert(every.end(), set->begin(), set->end());
  std::sort(every.begin(), every.end());
  every.erase(std::unique(every.begin(), every.end()), every.end());
  int relocalising = 0;
  for (const BehaviourParams& p : factory_.params)
  {
    if (p.subtask != "InstallComponent" || p.component_id != "c1")
      continue;
    kinds.push_back(behaviourKindName(p.kind));
    if (p.kind == BehaviourKind::ALIGN && p.markers == every)
      ++relocalising;
  }
  EXPECT_EQ(relocalising, 2) << "one before each of the two retries";
  const std::vector<std::string> expected = {"Goto", "Align", "Goto",      "Align",
                                             "Goto", "Align", "Manipulate"};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(ex->world().recoveries.contingency, 2);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
}

TEST_F(RecoveryTest, BlindAlignAlignsOnAnyMarkerBeforeItsRetry)
{
  ExecutiveConfig config;
  config.relocalise_on_retry = true;
  auto ex = make(config);
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE), 1);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  std::vector<std::size_t> align_markers;  // how many markers each Align of c1's install asked
  for (const BehaviourParams& p : factory_.params)
    if (p.subtask == "InstallComponent" && p.component_id == "c1" && p.kind == BehaviourKind::ALIGN)
      align_markers.push_back(p.markers.size());
  ASSERT_EQ(align_markers.size(), 3u) << "the Align, the relocalising one, the retry";
  EXPECT_EQ(align_markers[0], align_markers[2]);
  EXPECT_GT(align_markers[1], align_markers[0]);  // every marker of the plan
  EXPECT_EQ(ex->world().recoveries.contingency, 1);
}

TEST_F(RecoveryTest, APutBackOutOfReachAlignsOnAnyMarkerBeforeItsRetry)
{
  // Campaign run 18: the base stopped 22 cm short of the put-back pose it believed it stood
  // at, and every retry of the put-down (the same drive, from the same belief) failed again.
  ExecutiveConfig config;
  config.relocalise_on_retry = true;
  auto ex = make(config);
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED), 3);
  factory_.add("ReturnComponent/ReturnComponent/c1", Script::fail(FailureType::GRASP_FAILED), 1);
  replanToGoal();
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  std::vector<std::string> kinds;  // what ran for the put-back, in order
  for (const BehaviourParams& p : factory_.params)
    if (p.subtask == "ReturnComponent")
      kinds.push_back(behaviourKindName(p.kind));
  const std::vector<std::string> expected = {"ReturnComponent", "Align", "ReturnComponent"};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(ex->world().carried, -1);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(planner_.replan_calls, 1);  // the retry did it: no second re-plan
}
