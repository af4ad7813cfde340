/// @file test_task_template_docking.cpp
/// The template's drives: the Align at the run-in point, looking again when it sees nothing,
/// the Aligns on the way (and the waypoints added for them on long segments), the docked
/// ReturnComponent.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "template_fixture.h"

using namespace asm_executive;
using asm_executive::test::completeFrom;
using asm_executive::test::installBehaviours;
using asm_executive::test::makePlan;
using asm_executive::test::runToEnd;
using asm_executive::test::Script;
using asm_executive::test::subTaskBehaviours;
using asm_executive::test::TemplateTest;

TEST_F(TemplateTest, DockAlignCorrectsDriftBeforeTheLastSegment)
{
  // The install drive has three waypoints: Goto to the run-in point, Align on the install
  // markers, Goto the last segment alone; the two-waypoint retrieve drive stays one Goto.
  ExecutiveConfig on;
  on.dock_align = true;
  Executive ex(on, factory_, planner_, nullptr, clock_);
  const PlanData plan = makePlan(2);
  ASSERT_EQ(plan.steps[1].install_path.size(), 3u);
  ASSERT_EQ(plan.steps[1].retrieve_path.size(), 2u);
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  std::vector<BehaviourParams> gotos;
  const std::vector<std::string> install = installBehaviours(factory_, "c1", &gotos);
  EXPECT_EQ(install, (std::vector<std::string>{"InstallComponent/Goto", "InstallComponent/Align",
                                               "InstallComponent/Goto", "InstallComponent/Align",
                                               "InstallComponent/Manipulate"}));
  ASSERT_EQ(gotos.size(), 2u);
  EXPECT_EQ(gotos[0].waypoints.size(), 2u);
  ASSERT_EQ(gotos[1].waypoints.size(), 1u);
  EXPECT_EQ(gotos[1].waypoints[0].x, plan.steps[1].install_path.back().x);
  EXPECT_EQ(gotos[1].waypoints[0].y, plan.steps[1].install_path.back().y);
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);

  // Off: one Goto per drive.
  factory_.started.clear();
  factory_.params.clear();
  ExecutiveConfig off;
  off.dock_align = false;
  Executive plain(off, factory_, planner_, nullptr, clock_);
  plain.load(plan);
  runToEnd(plain, clock_);
  EXPECT_EQ(plain.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count("InstallComponent/Goto/c1"), 1);
}

TEST_F(TemplateTest, BlindDockingAlignBacksOutAndLooksAgain)
{
  // c1's install drive: (6, -3) -> run-in (2, 1) -> end (1, 1). The Align at the run-in point
  // sees nothing once: the base backs out 0.4 m along the docking line, looks at any marker,
  // drives back, and the Align runs again. The Align at the end then sees nothing: after the
  // run-in point's Align it is optional, and the install follows.
  ExecutiveConfig on;
  on.dock_align = true;
  on.look_back_distance = 0.4;
  Executive ex(on, factory_, planner_, nullptr, clock_);
  const PlanData plan = makePlan(3);
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE));
  factory_.add("InstallComponent/Align/c1", Script::ok());  // the look from behind
  factory_.add("InstallComponent/Align/c1", Script::ok());  // the retry at the run-in point
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE));
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  std::vector<BehaviourParams> gotos;
  const std::vector<std::string> install = installBehaviours(factory_, "c1", &gotos);
  const std::string GO = "InstallComponent/Goto", LOOK = "InstallComponent/Align";
  EXPECT_EQ(install, (std::vector<std::string>{GO, LOOK, GO, LOOK, GO, LOOK, GO, LOOK,
                                               "InstallComponent/Manipulate"}));
  ASSERT_EQ(gotos.size(), 4u);
  auto at = [](const BehaviourParams& g, double x, double y)
  {
    return g.waypoints.size() == 1u && std::fabs(g.waypoints[0].x - x) < 1e-9 &&
           std::fabs(g.waypoints[0].y - y) < 1e-9;
  };
  EXPECT_TRUE(at(gotos[1], 2.4, 1.0)) << "0.4 m behind the run-in point, away from the end";
  EXPECT_TRUE(at(gotos[2], 2.0, 1.0)) << "back to the run-in point";
  EXPECT_TRUE(at(gotos[3], 1.0, 1.0)) << "the dock";
  for (const BehaviourParams& g : gotos)
    EXPECT_TRUE(g.carrying);
  // The look asks for every marker of the plan, the retry for the step's own.
  std::vector<std::size_t> asked;
  for (const BehaviourParams& p : factory_.params)
    if (p.subtask == "InstallComponent" && p.component_id == "c1" && p.kind == BehaviourKind::ALIGN)
      asked.push_back(p.markers.size());
  ASSERT_EQ(asked.size(), 4u);
  EXPECT_GT(asked[1], asked[0]);
  EXPECT_EQ(asked[2], asked[0]);
  EXPECT_EQ(ex.world().recoveries.contingency, 1);
  EXPECT_EQ(ex.world().installed, (std::set<int>{0, 1, 2}));

  // Off: the retry Aligns on the spot.
  factory_.started.clear();
  factory_.params.clear();
  ExecutiveConfig off = on;
  off.look_back_distance = 0.0;
  Executive plain(off, factory_, planner_, nullptr, clock_);
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE));
  plain.load(plan);
  runToEnd(plain, clock_);
  EXPECT_EQ(plain.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count("InstallComponent/Goto/c1"), 2);
  EXPECT_EQ(factory_.count("InstallComponent/Align/c1"), 3);  // run-in, its retry, the end
}

TEST_F(TemplateTest, BlindAlignAtTheEndOfADriveWithoutRunInBacksStraightOut)
{
  // c0's retrieve drive is one segment (0, 0) -> (5, -3, yaw 1.57): no run-in point. Its
  // Align before the grasp sees nothing once: the base backs 0.4 m straight away from what it
  // faces (to (5, -3.4)), looks, drives back to the end, and the Align runs again.
  ExecutiveConfig on;
  on.dock_align = true;
  on.look_back_distance = 0.4;
  Executive ex(on, factory_, planner_, nullptr, clock_);
  const PlanData plan = makePlan(3);
  factory_.add("RetrieveComponent/Align/c0", Script::fail(FailureType::MARKERS_NOT_VISIBLE));
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  std::vector<BehaviourParams> gotos;
  for (std::size_t i = 0; i < factory_.started.size(); ++i)
    if (factory_.started[i] == "RetrieveComponent/Goto/c0")
      gotos.push_back(factory_.params[i]);
  ASSERT_EQ(gotos.size(), 3u);
  ASSERT_EQ(gotos[1].waypoints.size(), 1u);
  EXPECT_NEAR(gotos[1].waypoints[0].x, 5.0, 1e-3);
  EXPECT_NEAR(gotos[1].waypoints[0].y, -3.4, 1e-3);
  EXPECT_NEAR(gotos[1].waypoints[0].yaw, 1.57, 1e-9);
  EXPECT_NEAR(gotos[2].waypoints[0].y, -3.0, 1e-9);
  EXPECT_FALSE(gotos[1].carrying);
  EXPECT_EQ(factory_.count("RetrieveComponent/Align/c0"), 3);  // blind, the look, the retry
}

TEST_F(TemplateTest, AlignsOnTheWayAreOptionalAndLongLastSegmentsAreNoRunIn)
{
  ExecutiveConfig on;
  on.dock_align = true;
  on.pre_align_distance = 1.5;
  PlanData plan = makePlan(3);
  // Step 2: a waypoint 2.8 m before the run-in point, where the (optional) Align happens.
  plan.steps[1].install_path = {Pose2D{6.0, -3.0, 1.57}, Pose2D{4.0, -1.0, 0.78},
                                Pose2D{2.0, 1.0, 0.0}, Pose2D{1.0, 1.0, 0.0}};
  // Step 3: its last segment is 3 m long: no run-in point (no dock Align), but the optional
  // Align 3 m before the end.
  plan.steps[2].install_path = {Pose2D{7.0, -3.0, 1.57}, Pose2D{4.0, 2.0, 0.0},
                                Pose2D{1.0, 2.0, 0.0}};
  factory_.add("InstallComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE), 1);
  Executive ex(on, factory_, planner_, nullptr, clock_);
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  std::vector<BehaviourParams> gotos;
  const std::vector<std::string> install = installBehaviours(factory_, "c1", &gotos);
  // Goto, optional Align (failed: ignored, not retried), Goto, Align, Goto, Align, install.
  EXPECT_EQ(install, (std::vector<std::string>{"InstallComponent/Goto", "InstallComponent/Align",
                                               "InstallComponent/Goto", "InstallComponent/Align",
                                               "InstallComponent/Goto", "InstallComponent/Align",
                                               "InstallComponent/Manipulate"}));
  ASSERT_EQ(gotos.size(), 3u);
  ASSERT_EQ(gotos[0].waypoints.size(), 2u);
  EXPECT_EQ(gotos[0].waypoints[1].x, 4.0);
  ASSERT_EQ(gotos[1].waypoints.size(), 2u);
  EXPECT_EQ(gotos[1].waypoints[0].x, 4.0);
  EXPECT_EQ(gotos[1].waypoints[1].x, 2.0);
  EXPECT_EQ(ex.world().recoveries.contingency, 0);
  EXPECT_EQ(installBehaviours(factory_, "c2"),
            (std::vector<std::string>{"InstallComponent/Goto", "InstallComponent/Align",
                                      "InstallComponent/Goto", "InstallComponent/Align",
                                      "InstallComponent/Manipulate"}));

  // Every align_interval of path too: step 2's 2.8 m segments each end at an Align point.
  factory_.started.clear();
  factory_.params.clear();
  ExecutiveConfig every = on;
  every.pre_align_distance = 0.0;
  every.align_interval = 2.0;
  plan.steps[1].install_path = {Pose2D{8.0, -3.0, 1.57}, Pose2D{6.0, -1.0, 0.78},
                                Pose2D{4.0, 1.0, 0.0}, Pose2D{2.0, 1.0, 0.0},
                                Pose2D{1.0, 1.0, 0.0}};
  Executive often(every, factory_, planner_, nullptr, clock_);
  often.load(plan);
  runToEnd(often, clock_);
  EXPECT_EQ(often.status(), NodeStatus::SUCCEEDED);
  // Gotos to waypoints 1, 2 and 3 (the run-in point), optional Aligns at 1 and 2, dock.
  EXPECT_EQ(factory_.count("InstallComponent/Goto/c1"), 4);
  EXPECT_EQ(factory_.count("InstallComponent/Align/c1"), 4);
}

TEST_F(TemplateTest, ALongStraightSegmentGetsWaypointsForTheAlignsOnTheWay)
{
  // A 12 m straight segment to the run-in point of a retrieve drive (no load): Aligns every
  // 3 m of it and 1.5 m before the run-in point. The base follows the same straight line,
  // stopping to look. A carrying drive keeps its waypoints (see the test above).
  ExecutiveConfig on;
  on.dock_align = true;
  on.pre_align_distance = 1.5;
  on.align_interval = 3.0;
  PlanData plan = makePlan(2);
  plan.steps[1].retrieve_path = {Pose2D{10.0, 0.0, M_PI}, Pose2D{-2.0, 0.0, M_PI},
                                 Pose2D{-3.0, 0.0, M_PI}};
  auto retrieve = [this](std::vector<BehaviourParams>& gotos)
  { return subTaskBehaviours(factory_, "RetrieveComponent", "c1", &gotos); };
  Executive ex(on, factory_, planner_, nullptr, clock_);
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  std::vector<BehaviourParams> gotos;
  const std::vector<std::string> names = retrieve(gotos);
  // 10.5 m in three pieces of 3.5 m, then the last 1.5 m, then the run-in segment.
  const std::vector<double> ends{6.5, 3.0, -0.5, -2.0, -3.0};
  ASSERT_EQ(gotos.size(), ends.size());
  for (std::size_t i = 0; i < ends.size(); ++i)
  {
    EXPECT_FALSE(gotos[i].carrying);
    EXPECT_NEAR(gotos[i].waypoints.back().x, ends[i], 1e-9) << i;
    EXPECT_NEAR(gotos[i].waypoints.back().y, 0.0, 1e-9) << i;
    EXPECT_NEAR(std::fabs(gotos[i].waypoints.back().yaw), M_PI, 1e-9) << i;
  }
  // Three optional Aligns on the way, the run-in point's, the final one; then the grasp.
  EXPECT_EQ(std::count(names.begin(), names.end(), "RetrieveComponent/Align"), 5);
  EXPECT_EQ(names.back(), "RetrieveComponent/Manipulate");
  for (std::size_t i = 0; i + 1 < names.size(); i += 2)
    EXPECT_EQ(names[i], "RetrieveComponent/Goto") << i;

  // Without Aligns on the way the segment stays whole.
  factory_.started.clear();
  factory_.params.clear();
  ExecutiveConfig off = on;
  off.pre_align_distance = 0.0;
  off.align_interval = 0.0;
  Executive plain(off, factory_, planner_, nullptr, clock_);
  plain.load(plan);
  runToEnd(plain, clock_);
  gotos.clear();
  retrieve(gotos);
  ASSERT_EQ(gotos.size(), 2u);
  EXPECT_EQ(gotos[0].waypoints.size(), 2u);
}
TEST_F(TemplateTest, DockedReturnComponentAlignsBeforeThePutBack)
{
  // A re-plan while carrying c1 returns it along a 4-waypoint path: with dock_align the setup
  // task is a sub-task: Goto to the run-in point, an optional Align on every marker (here out
  // of view: ignored), then the put-back from the end of the path.
  ExecutiveConfig on;
  on.dock_align = true;
  const PlanData plan = makePlan(3);
  planner_.on_replan = [&](const ReplanQuery& q)
  {
    ReplanAnswer a = completeFrom(plan, q);
    a.setup[0].path = {Pose2D{3.0, -3.0, 0.0}, Pose2D{6.0, -3.0, 0.0}, Pose2D{11.0, -3.0, 0.0},
                       Pose2D{11.0, -3.6, -1.57}};
    return a;
  };
  Progress saved = makeProgress(WorldState(), plan.steps, 1);
  saved.installed = {0};
  saved.carried = 1;
  Executive ex(on, factory_, planner_, &operator_, clock_);
  factory_.add("ReturnComponent/Align/c1", Script::fail(FailureType::MARKERS_NOT_VISIBLE));
  ASSERT_EQ(ex.resume(saved), OutcomeCode::SUCCESS);
  ASSERT_GE(ex.tree()->childCount(), 1u);
  EXPECT_EQ(ex.tree()->child(0).name(), "ReturnComponent");
  EXPECT_EQ(ex.tree()->child(0).kind(), "SubTask");
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  std::vector<std::string> ret;
  std::vector<BehaviourParams> params;
  for (std::size_t i = 0; i < factory_.started.size(); ++i)
    if (factory_.started[i].rfind("ReturnComponent/", 0) == 0)
    {
      ret.push_back(factory_.started[i]);
      params.push_back(factory_.params[i]);
    }
  ASSERT_EQ(ret, (std::vector<std::string>{"ReturnComponent/Goto/c1", "ReturnComponent/Align/c1",
                                           "ReturnComponent/ReturnComponent/c1"}));
  EXPECT_EQ(params[0].waypoints.size(), 3u);  // to the run-in point
  EXPECT_TRUE(params[0].carrying);
  EXPECT_GT(params[1].markers.size(), 4u);  // every marker of the plan
  ASSERT_EQ(params[2].waypoints.size(), 1u);
  EXPECT_EQ(params[2].waypoints[0].y, -3.6);
  EXPECT_EQ(ex.world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(factory_.count("RetrieveComponent/Goto/c1"), 1);  // fetched again after the return
}
