/// @file test_in_flight.cpp
/// The write-ahead record of gripper operations (InFlight): written before each operation
/// starts, cleared when it answers, saved with the progress, and reconciled with the gripper
/// by a restarted executive.
#include <gtest/gtest.h>

#include "template_fixture.h"

using namespace asm_executive;
using asm_executive::test::completeFrom;
using asm_executive::test::makePlan;
using asm_executive::test::runToEnd;
using asm_executive::test::Script;
using asm_executive::test::TemplateTest;

namespace
{
Progress progressWith(InFlight::Op op, int component, int carried, std::vector<int> installed)
{
  Progress p;
  p.installed = std::move(installed);
  p.carried = carried;
  p.in_flight = InFlight{op, component};
  return p;
}
}  // namespace

TEST_F(TemplateTest, EveryGripperOperationIsJournalledBeforeItStarts)
{
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  struct Entry
  {
    InFlight::Op op;
    int component;
    std::size_t started;  // behaviours started when the journal was called
  };
  std::vector<Entry> journal;
  ex.setJournal(
      [&]()
      {
        journal.push_back(
            {ex.world().in_flight.op, ex.world().in_flight.component, factory_.started.size()});
      });
  ex.load(makePlan(2));
  runToEnd(ex, clock_);
  ASSERT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  const std::vector<std::pair<InFlight::Op, int>> want = {{InFlight::Op::GRASP, 0},
                                                          {InFlight::Op::INSTALL, 0},
                                                          {InFlight::Op::GRASP, 1},
                                                          {InFlight::Op::INSTALL, 1}};
  ASSERT_EQ(journal.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
  {
    EXPECT_EQ(journal[i].op, want[i].first) << i;
    EXPECT_EQ(journal[i].component, want[i].second) << i;
    // Written ahead: the Manipulate was not started yet when its record was saved.
    ASSERT_LT(journal[i].started, factory_.started.size());
    EXPECT_EQ(factory_.params[journal[i].started].kind, BehaviourKind::MANIPULATE) << i;
    EXPECT_EQ(factory_.params[journal[i].started].component, want[i].second) << i;
  }
  EXPECT_FALSE(ex.world().in_flight.active());  // every operation answered
}

TEST_F(TemplateTest, AFailedOperationClearsItsRecordAHaltedOneKeepsIt)
{
  factory_.add("RetrieveComponent/Manipulate/c0", Script::fail(FailureType::GRASP_FAILED));
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  ex.load(makePlan(1));
  while (factory_.count("RetrieveComponent/Manipulate/c0") < 2)
  {
    ex.tick();
    clock_.advance(0.1);
  }
  // The retry runs: its record is the one in flight; halting leaves it (outcome unknown).
  EXPECT_EQ(ex.world().in_flight.op, InFlight::Op::GRASP);
  ex.halt();
  EXPECT_EQ(ex.world().in_flight.op, InFlight::Op::GRASP);
  EXPECT_EQ(ex.progress().in_flight.component, 0);
}

TEST(InFlight, SavedWithTheProgressAndCheckedWhenRead)
{
  WorldState w;
  w.carried = 2;
  w.in_flight = InFlight{InFlight::Op::INSTALL, 2};
  const Progress p = makeProgress(w, makePlan(3).steps, 2);
  const std::string text = progressToYaml(p);
  Progress q;
  std::string error;
  ASSERT_TRUE(progressFromYaml(text, q, &error)) << error << "\n" << text;
  EXPECT_EQ(q.in_flight.op, InFlight::Op::INSTALL);
  EXPECT_EQ(q.in_flight.component, 2);
  WorldState back;
  applyProgress(q, back);
  EXPECT_EQ(back.in_flight.op, InFlight::Op::INSTALL);

  // Nothing in flight: no field at all (older progress files read the same).
  const std::string none = progressToYaml(makeProgress(WorldState(), makePlan(1).steps, 0));
  EXPECT_EQ(none.find("in_flight"), std::string::npos) << none;
  ASSERT_TRUE(progressFromYaml(none, q, &error)) << error;
  EXPECT_FALSE(q.in_flight.active());

  std::string bad = text;
  bad.replace(bad.find("INSTALL"), 7, "WELD");
  EXPECT_FALSE(progressFromYaml(bad, q, &error));
  EXPECT_NE(error.find("in_flight.op"), std::string::npos) << error;
  bad = text;
  bad.replace(bad.find("component: 2"), 12, "component: -4");
  EXPECT_FALSE(progressFromYaml(bad, q, &error));
  EXPECT_NE(error.find("in_flight.component"), std::string::npos) << error;
}

TEST(InFlight, TheGripperSaysHowTheOperationEnded)
{
  std::string message;
  // An install whose component left the gripper finished while the executive was down.
  Progress p = progressWith(InFlight::Op::INSTALL, 3, 3, {0, 5});
  ASSERT_TRUE(reconcileInFlight(p, -1, message)) << message;
  EXPECT_EQ(p.installed, (std::vector<int>{0, 3, 5}));
  EXPECT_EQ(p.carried, -1);
  EXPECT_FALSE(p.in_flight.active());
  EXPECT_NE(message.find("INSTALL of 3 finished"), std::string::npos) << message;
  // Still in the gripper: it did not happen.
  p = progressWith(InFlight::Op::INSTALL, 3, 3, {0});
  ASSERT_TRUE(reconcileInFlight(p, 3, message)) << message;
  EXPECT_EQ(p.installed, std::vector<int>{0});
  EXPECT_EQ(p.carried, 3);
  // A grasp that finished unheard, and one that did not.
  p = progressWith(InFlight::Op::GRASP, 4, -1, {});
  ASSERT_TRUE(reconcileInFlight(p, 4, message)) << message;
  EXPECT_EQ(p.carried, 4);
  p = progressWith(InFlight::Op::GRASP, 4, -1, {});
  ASSERT_TRUE(reconcileInFlight(p, -1, message)) << message;
  EXPECT_EQ(p.carried, -1);
  // A put-back that finished: back in its slot, not installed.
  p = progressWith(InFlight::Op::PLACE, 1, 1, {0});
  ASSERT_TRUE(reconcileInFlight(p, -1, message)) << message;
  EXPECT_EQ(p.carried, -1);
  EXPECT_EQ(p.installed, std::vector<int>{0});

  // What the record does not explain is refused, and nothing changes.
  p = progressWith(InFlight::Op::INSTALL, 3, 3, {0});
  EXPECT_FALSE(reconcileInFlight(p, 6, message));
  EXPECT_NE(message.find("holds component 6"), std::string::npos) << message;
  EXPECT_EQ(p.carried, 3);
  EXPECT_TRUE(p.in_flight.active());
  p = progressWith(InFlight::Op::NONE, -1, 2, {0});
  EXPECT_FALSE(reconcileInFlight(p, -1, message));
  EXPECT_NE(message.find("no gripper operation was in flight"), std::string::npos) << message;
  EXPECT_EQ(p.carried, 2);
  p = progressWith(InFlight::Op::NONE, -1, 2, {0});
  EXPECT_TRUE(reconcileInFlight(p, 2, message));
  EXPECT_TRUE(message.empty());
}

TEST_F(TemplateTest, AResumeAfterAnUnheardInstallReplansFromTheInstalledStructure)
{
  // Killed between the robot installing c1 and the executive hearing of it: the progress
  // says it carries c1; the gripper is empty. Reconciled, the re-plan starts with c1 in.
  const PlanData plan = makePlan(3);
  Progress saved = progressWith(InFlight::Op::INSTALL, 1, 1, {0});
  saved.steps = plan.steps;
  saved.next_step = 1;
  std::string message;
  ASSERT_TRUE(reconcileInFlight(saved, -1, message)) << message;
  planner_.on_replan = [&](const ReplanQuery& q) { return completeFrom(plan, q); };
  Executive ex(ExecutiveConfig(), factory_, planner_, &operator_, clock_);
  ASSERT_EQ(ex.resume(saved, &message), OutcomeCode::SUCCESS) << message;
  ASSERT_EQ(planner_.replan_calls, 1);
  EXPECT_EQ(planner_.replan_queries[0].installed, (std::vector<int>{0, 1}));
  EXPECT_EQ(planner_.replan_queries[0].carried, -1);
  runToEnd(ex, clock_);
  EXPECT_EQ(ex.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(ex.world().installed, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(factory_.count("ReturnComponent"), 0);  // nothing to put back
}
