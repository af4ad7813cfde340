/// @file test_executive_contingency.cpp
/// Level 1, contingencies: retries (after relocalising Aligns), Reinstall and PickUpAgain (a
/// misaligned placement, drops noticed by a Goto, by an Align, during the install; the operator
/// when the component cannot be picked up where it fell), and the Redock before an install.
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

TEST_F(RecoveryTest, ComponentDroppedTwiceOnOneDriveIsPickedUpTwice)
{
  // Campaign run 46: the second drop went to a repair that fetched the component from its
  // empty slot while it lay across the aisle.
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::DROPPED), 2);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  EXPECT_TRUE(operator_.requests.empty());
  EXPECT_EQ(modesOf("InstallComponent/Manipulate/c1"),
            (std::vector<ManipulateMode>{ManipulateMode::GRASP, ManipulateMode::GRASP,
                                         ManipulateMode::INSTALL}));
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 3);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);
  EXPECT_EQ(ex->world().recoveries.contingency, 2);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, ADropNotPickedUpWhereItFellGoesToTheOperatorNotThePlanner)
{
  // The grasp on the floor fails with its retries: the planner would fetch the component from
  // its slot, where it is not.
  auto ex = make();
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::DROPPED));
  factory_.add("InstallComponent/Manipulate/c1", Script::fail(FailureType::GRASP_FAILED), 3);
  operator_.answers.push_back(Decision::abort());
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  ASSERT_EQ(operator_.requests.size(), 1u);
  const Failure& f = operator_.requests[0].failure;
  EXPECT_EQ(f.type, FailureType::DROPPED);
  EXPECT_EQ(f.component_id, "c1");
  const std::string history = f.describe();
  EXPECT_NE(history.find("c1 lies on the floor where it fell"), std::string::npos) << history;
  EXPECT_EQ(modesOf("InstallComponent/Manipulate/c1"),
            (std::vector<ManipulateMode>(3, ManipulateMode::GRASP)));
  EXPECT_EQ(ex->world().carried, -1);
}

TEST_F(RecoveryTest, DropsBeyondThePickupAttemptsGoToTheOperator)
{
  ExecutiveConfig config;
  config.pickup_attempts = 1;
  auto ex = make(config);
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::DROPPED), 2);
  operator_.answers.push_back(Decision::abort());
  EXPECT_EQ(run(*ex), NodeStatus::FAILED);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  ASSERT_EQ(operator_.requests.size(), 1u);
  EXPECT_EQ(operator_.requests[0].failure.type, FailureType::DROPPED);
  EXPECT_EQ(modesOf("InstallComponent/Manipulate/c1"),
            (std::vector<ManipulateMode>{ManipulateMode::GRASP}));
}

TEST_F(RecoveryTest, AnInstallAlignThatFindsTheBaseOffItsPoseDrivesBackFirst)
{
  // Campaign run 39: the Align after a 12 m drive found the base 0.5 m past its install pose,
  // and the install went on from there.
  ExecutiveConfig config;
  config.redock_distance = 0.15;
  config.redock_yaw = 0.2;
  auto ex = make(config);
  const Pose2D end = plan_.steps[1].install_path.back();
  factory_.add("InstallComponent/Align/c1", Script::okAt(Pose2D{end.x + 0.5, end.y, end.yaw}));
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(
      startedFor("InstallComponent", "c1"),
      (std::vector<std::string>{INSTALL_GOTO_C1, "InstallComponent/Align/c1", INSTALL_GOTO_C1,
                                "InstallComponent/Align/c1", "InstallComponent/Manipulate/c1"}));
  std::vector<BehaviourParams> gotos;
  for (std::size_t i = 0; i < factory_.started.size(); ++i)
    if (factory_.started[i] == INSTALL_GOTO_C1)
      gotos.push_back(factory_.params[i]);
  ASSERT_EQ(gotos.size(), 2u);
  ASSERT_EQ(gotos[1].waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(gotos[1].waypoints[0].x, end.x);
  EXPECT_DOUBLE_EQ(gotos[1].waypoints[0].y, end.y);
  EXPECT_TRUE(gotos[1].carrying);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  EXPECT_EQ(ex->world().installed, (std::set<int>{0, 1, 2}));
}

TEST_F(RecoveryTest, ABaseCloseToItsPoseOrARedockThatCannotDriveGoesOnToTheInstall)
{
  ExecutiveConfig config;
  config.redock_distance = 0.15;
  config.redock_yaw = 0.2;
  auto ex = make(config);
  const Pose2D c1 = plan_.steps[1].install_path.back();
  const Pose2D c2 = plan_.steps[2].install_path.back();
  // c1: 10 cm off and turned 0.1 rad: within the tolerance. c2: turned 0.5 rad, and the drive
  // back is blocked (with its retries): the install goes on from where the base stands.
  factory_.add("InstallComponent/Align/c1", Script::okAt(Pose2D{c1.x, c1.y + 0.1, c1.yaw + 0.1}));
  factory_.add("InstallComponent/Align/c2", Script::okAt(Pose2D{c2.x, c2.y, c2.yaw + 0.5}));
  factory_.add("InstallComponent/Goto/c2", Script::ok());
  factory_.add("InstallComponent/Goto/c2", Script::fail(FailureType::BLOCKED), 3);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count(INSTALL_GOTO_C1), 1);
  EXPECT_EQ(factory_.count("InstallComponent/Goto/c2"), 4);
  EXPECT_EQ(factory_.count("InstallComponent/Manipulate/c2"), 1);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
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

TEST_F(RecoveryTest, ABlindBaseBlockedWithoutALoadTurnsAndLooksAroundBeforeItsRetry)
{
  // Campaign run 34: blocked facing away from every marker, 35 cm from where it believed, the
  // base kept its belief through every retry, repair and re-plan.
  ExecutiveConfig config;
  config.relocalise_on_retry = true;
  config.look_around = true;
  auto ex = make(config);
  const std::string retrieve_goto = "RetrieveComponent/Goto/c1";
  const std::string retrieve_align = "RetrieveComponent/Align/c1";
  factory_.add(retrieve_goto, Script::fail(FailureType::BLOCKED));  // stops at (1, 2, 0)
  // Blind on the spot and after the quarter turn left; the quarter turn right sees a marker.
  factory_.add(retrieve_align, Script::fail(FailureType::MARKERS_NOT_VISIBLE), 2);
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(startedFor("RetrieveComponent", "c1"),
            (std::vector<std::string>{retrieve_goto, retrieve_align, retrieve_goto, retrieve_align,
                                      retrieve_goto, retrieve_align, retrieve_goto, retrieve_align,
                                      "RetrieveComponent/Manipulate/c1"}));
  std::vector<BehaviourParams> gotos;
  for (std::size_t i = 0; i < factory_.started.size(); ++i)
    if (factory_.started[i] == retrieve_goto)
      gotos.push_back(factory_.params[i]);
  ASSERT_EQ(gotos.size(), 4u);
  for (int k : {1, 2})  // the turns: in place where the Goto stopped
  {
    ASSERT_EQ(gotos[k].waypoints.size(), 1u);
    EXPECT_DOUBLE_EQ(gotos[k].waypoints[0].x, 1.0);
    EXPECT_DOUBLE_EQ(gotos[k].waypoints[0].y, 2.0);
  }
  EXPECT_NEAR(gotos[1].waypoints[0].yaw, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(gotos[2].waypoints[0].yaw, -M_PI / 2.0, 1e-12);
  ASSERT_EQ(gotos[3].waypoints.size(), gotos[0].waypoints.size());  // the retry: the plan's
  EXPECT_DOUBLE_EQ(gotos[3].waypoints.back().x, gotos[0].waypoints.back().x);
  EXPECT_EQ(ex->world().recoveries.contingency, 1);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
}

TEST_F(RecoveryTest, ABlindBaseWithALoadDoesNotTurnAround)
{
  ExecutiveConfig config;
  config.relocalise_on_retry = true;
  config.look_around = true;
  auto ex = make(config);
  factory_.add(INSTALL_GOTO_C1, Script::fail(FailureType::BLOCKED));
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE));
  EXPECT_EQ(run(*ex), NodeStatus::SUCCEEDED);
  EXPECT_EQ(
      startedFor("InstallComponent", "c1"),
      (std::vector<std::string>{INSTALL_GOTO_C1, "InstallComponent/Align/c1", INSTALL_GOTO_C1,
                                "InstallComponent/Align/c1", "InstallComponent/Manipulate/c1"}));
}
