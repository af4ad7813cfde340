/// @file test_task_template.cpp
/// The template: instantiation from a plan, nominal execution, world-state bookkeeping,
/// snapshots, progress files and resuming.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "template_fixture.h"

using namespace asm_executive;
using asm_executive::test::completeFrom;
using asm_executive::test::installBehaviours;
using asm_executive::test::makePlan;
using asm_executive::test::runToEnd;
using asm_executive::test::Script;
using asm_executive::test::TemplateTest;

namespace
{
const BehaviourTask& behaviourAt(const Task& step, std::size_t sub, std::size_t b)
{
  return dynamic_cast<const BehaviourTask&>(step.child(sub).child(b));
}

void expectSamePoses(const std::vector<Pose2D>& a, const std::vector<Pose2D>& b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(a[i].x, b[i].x);
    EXPECT_DOUBLE_EQ(a[i].y, b[i].y);
    EXPECT_DOUBLE_EQ(a[i].yaw, b[i].yaw);
  }
}

void expectSameStep(const StepParams& a, const StepParams& b)
{
  EXPECT_EQ(a.component, b.component);
  EXPECT_EQ(a.component_id, b.component_id);
  EXPECT_EQ(a.approach, b.approach);
  EXPECT_EQ(a.source, b.source);
  expectSamePoses({a.storage}, {b.storage});
  expectSamePoses(a.retrieve_path, b.retrieve_path);
  expectSamePoses(a.install_path, b.install_path);
  EXPECT_EQ(a.retrieve_markers, b.retrieve_markers);
  EXPECT_EQ(a.install_markers, b.install_markers);
  EXPECT_EQ(a.install_pose, b.install_pose);
  EXPECT_EQ(a.connections, b.connections);
  EXPECT_EQ(a.brace.needed, b.brace.needed);
  EXPECT_EQ(a.brace.component, b.brace.component);
  EXPECT_EQ(a.brace.component_id, b.brace.component_id);
  expectSamePoses({a.brace.hook}, {b.brace.hook});
  EXPECT_EQ(a.reposition.needed, b.reposition.needed);
  EXPECT_DOUBLE_EQ(a.reposition.dx, b.reposition.dx);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
}

}  // namespace

TEST_F(TemplateTest, OneAssembleComponentPerStepWithThePlansParameters)
{
  const PlanData plan = makePlan(3);
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  ex.load(plan);
  const AssembleStructure& root = *ex.tree();
  ASSERT_EQ(root.childCount(), plan.steps.size());
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
  {
    const StepParams& s = plan.steps[i];
    const auto& step = dynamic_cast<const AssembleComponent&>(root.child(i));
    EXPECT_EQ(step.name(), "AssembleComponent");
    EXPECT_EQ(step.stepIndex(), static_cast<int>(i));
    ASSERT_EQ(step.childCount(), 4u);
    EXPECT_EQ(step.child(0).name(), "RetrieveComponent");
    EXPECT_EQ(step.child(1).name(), "BraceStructure");
    EXPECT_EQ(step.child(2).name(), "RepositionStructure");
    EXPECT_EQ(step.child(3).name(), "InstallComponent");
    ASSERT_EQ(step.handlers().size(), 1u);
    EXPECT_EQ(step.handlers()[0]->name(), "Repair");

    // RetrieveComponent: Goto(retrieve path), Align(component markers), Manipulate(grasp).
    ASSERT_EQ(step.child(0).childCount(), 3u);
    const BehaviourParams& go = behaviourAt(step, 0, 0).params();
    EXPECT_EQ(go.kind, BehaviourKind::GOTO);
    expectSamePoses(go.waypoints, s.retrieve_path);
    EXPECT_FALSE(go.carrying);
    EXPECT_EQ(behaviourAt(step, 0, 1).params().markers, s.retrieve_markers);
    const BehaviourParams& grasp = behaviourAt(step, 0, 2).params();
    EXPECT_EQ(grasp.mode, ManipulateMode::GRASP);
    EXPECT_EQ(grasp.component, s.component);
    expectSamePoses({grasp.slot}, {s.storage});

    // BraceStructure / RepositionStructure only when needed.
    EXPECT_EQ(step.child(1).childCount(), s.brace.needed ? 1u : 0u);
    EXPECT_EQ(step.child(2).childCount(), s.reposition.needed ? 1u : 0u);
    if (s.brace.needed)
    {
      EXPECT_EQ(behaviourAt(step, 1, 0).params().kind, BehaviourKind::BRACE);
      EXPECT_EQ(behaviourAt(step, 1, 0).params().crane.component, s.brace.component);
    }
    if (s.reposition.needed)
    {
      EXPECT_DOUBLE_EQ(behaviourAt(step, 2, 0).params().crane.dx, s.reposition.dx);
    }

    // InstallComponent: Goto(install path, carrying), Align(markers), Manipulate(pose, links).
    ASSERT_EQ(step.child(3).childCount(), 3u);
    const BehaviourParams& drive = behaviourAt(step, 3, 0).params();
    expectSamePoses(drive.waypoints, s.install_path);
    EXPECT_TRUE(drive.carrying);
    EXPECT_EQ(behaviourAt(step, 3, 1).params().markers, s.install_markers);
    const BehaviourParams& put = behaviourAt(step, 3, 2).params();
    EXPECT_EQ(put.mode, ManipulateMode::INSTALL);
    EXPECT_EQ(put.pose, s.install_pose);
    EXPECT_EQ(put.connections, s.connections);
    EXPECT_EQ(put.step, static_cast<int>(i));
    // Every behaviour carries its contingency handlers.
    EXPECT_EQ(behaviourAt(step, 3, 2).handlers().back()->name(), "Retry");
  }
  ASSERT_EQ(root.handlers().size(), 2u);
  EXPECT_EQ(root.handlers()[0]->name(), "Replan");
  EXPECT_EQ(root.handlers()[1]->name(), "Operator");
}

TEST_F(TemplateTest, NominalRunInstallsEveryComponent)
{
  const PlanData plan = makePlan(3);
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(ex.world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ex.world().carried, -1);
  EXPECT_EQ(ex.world().braced, 0);  // step 2 braced c0
  EXPECT_TRUE(ex.world().has_robot_pose);
  const std::vector<std::string> first_step = {
      "RetrieveComponent/Goto/c0", "RetrieveComponent/Align/c0", "RetrieveComponent/Manipulate/c0",
      "InstallComponent/Goto/c0",  "InstallComponent/Align/c0",  "InstallComponent/Manipulate/c0"};
  ASSERT_EQ(factory_.started.size(), 6u * 3u + 2u);  // plus one Brace and one Reposition
  EXPECT_EQ(std::vector<std::string>(factory_.started.begin(), factory_.started.begin() + 6),
            first_step);
  EXPECT_EQ(factory_.started[9], "BraceStructure/Brace/c1");
  EXPECT_EQ(factory_.count("RepositionStructure/Reposition/c2"), 1);
  EXPECT_EQ(planner_.repair_calls + planner_.replan_calls, 0);
  EXPECT_TRUE(operator_.requests.empty());
  const auto nodes = ex.snapshot();
  EXPECT_EQ(countStatus(nodes, NodeStatus::RUNNING), 0);
  EXPECT_EQ(ex.progress().next_step, 3);
}

TEST_F(TemplateTest, WorldStateFollowsTheBehaviours)
{
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  ex.load(makePlan(2));
  while (factory_.count("InstallComponent/Goto/c0") == 0)
    ex.tick();
  EXPECT_EQ(ex.world().carried, 0);  // grasped
  EXPECT_TRUE(ex.world().installed.empty());
  while (factory_.count("RetrieveComponent/Goto/c1") == 0)
    ex.tick();
  EXPECT_EQ(ex.world().carried, -1);
  EXPECT_EQ(ex.world().installed, std::set<int>{0});
  while (factory_.count("InstallComponent/Goto/c1") == 0)
    ex.tick();
  EXPECT_EQ(ex.world().braced, 0);
  EXPECT_EQ(ex.progress().next_step, 1);
}

TEST_F(TemplateTest, BraceAlreadyHeldIsNotRepeated)
{
  PlanData plan = makePlan(3);
  plan.steps[2].brace = plan.steps[1].brace;  // both steps need c0 braced
  Executive ex(ExecutiveConfig(), factory_, planner_, nullptr, clock_);
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count("BraceStructure/Brace"), 1);
  const auto& sub = dynamic_cast<const SubTask&>(ex.tree()->child(2).child(1));
  EXPECT_EQ(sub.skipped(), "already braced c0");
}

TEST_F(TemplateTest, CraneParallelBracesWhileRetrieving)
{
  ExecutiveConfig config;
  config.crane_parallel = true;
  Executive ex(config, factory_, planner_, nullptr, clock_);
  ex.load(makePlan(2));
  factory_.add("RetrieveComponent/Goto/c1", Script::ok(3));
  factory_.add("BraceStructure/Brace/c1", Script::ok(2));
  while (factory_.count("RetrieveComponent/Goto/c1") == 0)
    ex.tick();
  EXPECT_EQ(factory_.count("BraceStructure/Brace/c1"), 1);  // started in the same tick
  EXPECT_EQ(factory_.count("InstallComponent"), 3);         // only step 1's so far
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(ex.world().installed, (std::set<int>{0, 1}));
}

TEST_F(TemplateTest, NoAlignBeforeGraspWhenDisabled)
{
  ExecutiveConfig config;
  config.align_before_grasp = false;
  Executive ex(config, factory_, planner_, nullptr, clock_);
  ex.load(makePlan(2));
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count("RetrieveComponent/Align"), 0);
  EXPECT_EQ(factory_.count("RetrieveComponent/Manipulate"), 2);
  EXPECT_EQ(factory_.count("InstallComponent/Align"), 2);  // the install still aligns
}

TEST_F(TemplateTest, BraceOfTheInstalledBeamFollowsTheInstall)
{
  PlanData plan = makePlan(2);
  plan.steps[1].brace.component = 1;  // step 2 braces the beam it installs
  plan.steps[1].brace.component_id = "c1";
  Executive ex(ExecutiveConfig(), factory_, planner_, nullptr, clock_);
  ex.load(plan);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  const auto& started = factory_.started;
  const auto at = [&](const std::string& prefix)
  {
    return std::find_if(started.begin(), started.end(),
                        [&](const std::string& k)
                        { return k.compare(0, prefix.size(), prefix) == 0; }) -
           started.begin();
  };
  const auto install = at("InstallComponent/Manipulate/c1");
  const auto brace = at("BraceStructure/Brace/c1");
  const auto reposition = at("RepositionStructure/Reposition/c1");
  ASSERT_LT(install, static_cast<long>(started.size()));
  ASSERT_LT(brace, static_cast<long>(started.size()));
  EXPECT_LT(install, brace);
  EXPECT_LT(brace, reposition);
  EXPECT_EQ(ex.world().braced, 1);
}

TEST_F(TemplateTest, SnapshotShowsTheTree)
{
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  ex.load(makePlan(2));
  ex.tick();
  const auto nodes = ex.snapshot();
  // root + 2 x (AssembleComponent + 4 sub-tasks + 6 behaviours + the PickUpAgain fallbacks of
  // the install drive and of the Align before the install (each pickup_attempts = 3 nested
  // sequences of GRASP and the behaviour again: 9 nodes) + the install's Reinstall fallback (a
  // sequence of GRASP and INSTALL)) + 1 Brace + 1 Reposition
  ASSERT_EQ(nodes.size(), 1u + 2u * (11u + 2u * 9u + 3u) + 2u);
  EXPECT_EQ(nodes[0].kind, "AssembleStructure");
  EXPECT_EQ(nodes[1].name, "AssembleComponent");
  EXPECT_EQ(nodes[1].parent, 0);
  EXPECT_NE(nodes[1].params.find("step 1: c0"), std::string::npos) << nodes[1].params;
  EXPECT_EQ(nodes[2].name, "RetrieveComponent");
  EXPECT_EQ(nodes[3].name, "Goto");
  EXPECT_EQ(nodes[3].status, NodeStatus::RUNNING);
  EXPECT_EQ(nodes[3].depth, 3);
  EXPECT_EQ(countStatus(nodes, NodeStatus::RUNNING), 4);  // root, step, retrieve, goto
  const std::string text = snapshotToText(nodes);
  EXPECT_NE(text.find("AssembleStructure [RUNNING] plan 1: 2 steps"), std::string::npos) << text;
  EXPECT_NE(text.find("markers [4,5,6,7,0,1,2,3]"), std::string::npos) << text;
}

TEST_F(TemplateTest, ProgressRoundTrip)
{
  WorldState w;
  w.installed = {0, 2};
  w.carried = 1;
  w.braced = 0;
  w.has_robot_pose = true;
  w.robot_pose = Pose2D{1.25, -2.5, 0.1};
  w.structure_dx = 0.017;
  w.structure_dy = -0.005;
  w.recoveries.contingency = 3;
  w.recoveries.repair = 1;
  w.recoveries.operator_requests = 2;
  const PlanData plan = makePlan(3);
  const Progress p = makeProgress(w, plan.steps, 1);
  const std::string text = progressToYaml(p);
  Progress q;
  std::string error;
  ASSERT_TRUE(progressFromYaml(text, q, &error)) << error << "\n" << text;
  EXPECT_EQ(q.installed, p.installed);
  EXPECT_EQ(q.carried, 1);
  EXPECT_EQ(q.braced, 0);
  EXPECT_TRUE(q.has_robot_pose);
  EXPECT_DOUBLE_EQ(q.robot_pose.x, 1.25);
  EXPECT_DOUBLE_EQ(q.robot_pose.yaw, 0.1);
  EXPECT_DOUBLE_EQ(q.structure_dx, 0.017);
  EXPECT_DOUBLE_EQ(q.structure_dy, -0.005);
  EXPECT_EQ(q.recoveries.contingency, 3);
  EXPECT_EQ(q.recoveries.operator_requests, 2);
  EXPECT_EQ(q.next_step, 1);
  ASSERT_EQ(q.steps.size(), plan.steps.size());
  for (std::size_t i = 0; i < q.steps.size(); ++i)
    expectSameStep(q.steps[i], plan.steps[i]);

  // Through a file, and into a world state.
  const std::string path = ::testing::TempDir() + "asm_executive_progress.yaml";
  ASSERT_TRUE(saveProgress(path, p, &error)) << error;
  Progress r;
  ASSERT_TRUE(loadProgress(path, r, &error)) << error;
  std::remove(path.c_str());
  WorldState back;
  applyProgress(r, back);
  EXPECT_EQ(back.installed, w.installed);
  EXPECT_EQ(back.carried, 1);
  EXPECT_EQ(back.recoveries.repair, 1);
  EXPECT_DOUBLE_EQ(back.structure_dx, 0.017);

  // A file of an executive from before the structure offset: the structure at its placement.
  const std::size_t at = text.find("structure_offset");
  ASSERT_NE(at, std::string::npos);
  const std::string older = text.substr(0, at) + text.substr(text.find('\n', at) + 1);
  Progress o;
  ASSERT_TRUE(progressFromYaml(older, o, &error)) << error << "\n" << older;
  EXPECT_EQ(o.structure_dx, 0.0);
  EXPECT_EQ(o.structure_dy, 0.0);
}

TEST_F(TemplateTest, MalformedProgressNamesTheField)
{
  Progress p = makeProgress(WorldState(), makePlan(1).steps, 0);
  std::string text = progressToYaml(p);
  const std::string bad = text.substr(0, text.find("install_pose")) + "install_pose: [1, 2]\n";
  Progress q;
  std::string error;
  EXPECT_FALSE(progressFromYaml(bad, q, &error));
  EXPECT_NE(error.find("steps[0].install_pose"), std::string::npos) << error;
  const std::size_t at = text.find("structure_offset");
  ASSERT_NE(at, std::string::npos);
  const std::string one_number =
      text.substr(0, at) + "structure_offset: [0.01]\n" + text.substr(text.find('\n', at) + 1);
  EXPECT_FALSE(progressFromYaml(one_number, q, &error));
  EXPECT_NE(error.find("structure_offset"), std::string::npos) << error;
  EXPECT_FALSE(progressFromYaml("[1, 2", q, &error));
  EXPECT_FALSE(progressFromYaml("asm_executive_progress: 2\n", q, &error));
  EXPECT_NE(error.find("unknown version"), std::string::npos) << error;
  EXPECT_FALSE(loadProgress("/nonexistent/progress.yaml", q, &error));
}

TEST_F(TemplateTest, FailedProgressSaveKeepsThePreviousFile)
{
  const std::string path = ::testing::TempDir() + "asm_executive_progress_keep.yaml";
  const std::string tmp = path + ".tmp";
  std::string error;
  WorldState w;
  w.installed = {0};
  ASSERT_TRUE(saveProgress(path, makeProgress(w, makePlan(2).steps, 1), &error)) << error;
  std::ifstream left(tmp);
  EXPECT_FALSE(left.good()) << "the temporary file is renamed over the progress file";

  // The temporary file cannot be written (a directory stands in its place): the save fails,
  // names the file, and the progress saved before is still whole.
  ASSERT_EQ(::mkdir(tmp.c_str(), 0700), 0);
  w.installed = {0, 1};
  EXPECT_FALSE(saveProgress(path, makeProgress(w, makePlan(2).steps, 2), &error));
  EXPECT_NE(error.find(tmp), std::string::npos) << error;
  ::rmdir(tmp.c_str());
  Progress back;
  ASSERT_TRUE(loadProgress(path, back, &error)) << error;
  EXPECT_EQ(back.installed, std::vector<int>({0}));
  EXPECT_EQ(back.next_step, 1);
  std::remove(path.c_str());
}

TEST_F(TemplateTest, RestartedExecutiveResumesByReplanning)
{
  const PlanData plan = makePlan(3);
  Progress saved;
  {
    Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
    ex.load(plan);
    while (ex.progress().next_step < 1)
      ex.tick();
    ex.halt();
    EXPECT_EQ(countStatus(ex.snapshot(), NodeStatus::RUNNING), 0);
    saved = ex.progress();
  }
  ASSERT_TRUE(progressFromYaml(progressToYaml(saved), saved));
  EXPECT_EQ(saved.installed, std::vector<int>{0});

  planner_.on_replan = [&](const ReplanQuery& q) { return completeFrom(plan, q); };
  Executive again(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  std::string message;
  ASSERT_EQ(again.resume(saved, &message), OutcomeCode::SUCCESS);
  ASSERT_EQ(planner_.replan_calls, 1);
  EXPECT_EQ(planner_.replan_queries[0].installed, std::vector<int>{0});
  EXPECT_TRUE(planner_.replan_queries[0].impassable.empty());
  EXPECT_EQ(again.tree()->childCount(), 2u);
  runToEnd(again, clock_);
  EXPECT_EQ(again.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(again.world().installed, (std::set<int>{0, 1, 2}));

  // Without a planner answer, resume reports the code and builds nothing.
  planner_.on_replan = nullptr;
  Executive third(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  EXPECT_EQ(third.resume(saved), OutcomeCode::INFEASIBLE);
  EXPECT_EQ(third.tree(), nullptr);
  EXPECT_EQ(third.tick(), NodeStatus::PENDING);

  // Or run the saved steps as they are.
  Executive fourth(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  fourth.resumeSaved(saved);
  EXPECT_EQ(fourth.tree()->childCount(), 2u);
  runToEnd(fourth, clock_);
  EXPECT_EQ(fourth.world().installed, (std::set<int>{0, 1, 2}));
}
