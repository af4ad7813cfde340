/// @file test_task_tree.cpp
/// The generic task-tree machinery: ticking, sequences and serial constraints, failure
/// propagation to the nearest handler, retry limits, fallbacks, escalation, halting, snapshots.
#include <gtest/gtest.h>

#include "asm_executive/handlers.h"
#include "asm_executive/snapshot.h"
#include "fakes.h"

using namespace asm_executive;
using asm_executive::test::FakeFactory;
using asm_executive::test::Script;

namespace
{
/// A fixture with one fake factory, world and clock; leaves are Goto tasks keyed "T/Goto/<id>".
class TreeTest : public ::testing::Test
{
 protected:
  std::unique_ptr<BehaviourTask> leaf(const std::string& id, double timeout = 0.0)
  {
    BehaviourParams p;
    p.kind = BehaviourKind::GOTO;
    p.subtask = "T";
    p.component_id = id;
    return std::make_unique<BehaviourTask>(p, factory_, world_, clock_, timeout);
  }
  std::string key(const std::string& id) const { return "T/Goto/" + id; }
  /// Ticks until `t` is terminal (at most `max` ticks); returns the ticks used.
  int run(Task& t, int max = 100)
  {
    int n = 0;
    while (!isTerminal(t.tick()) && ++n < max)
      clock_.advance(0.1);
    return n;
  }

  FakeFactory factory_;
  WorldState world_;
  ManualClock clock_;
};

/// Records which handler saw a failure, passes it on.
class SpyHandler : public FailureHandler
{
 public:
  SpyHandler(std::string name, std::vector<std::string>& log)
      : FailureHandler(std::move(name)), log_(log)
  {
  }
  Reaction handle(Task& owner, const Failure& f) override
  {
    log_.push_back(name() + "@" + owner.name() + ":" + failureTypeName(f.type));
    return Reaction::pass(f);
  }

 private:
  std::vector<std::string>& log_;
};
}  // namespace

TEST_F(TreeTest, SequenceRunsChildrenInOrder)
{
  SequenceTask seq("seq");
  seq.addChild(leaf("a"));
  seq.addChild(leaf("b"));
  factory_.add(key("a"), Script::ok(3));
  EXPECT_EQ(seq.status(), NodeStatus::PENDING);
  EXPECT_EQ(seq.tick(), NodeStatus::RUNNING);
  EXPECT_EQ(factory_.started, std::vector<std::string>{key("a")});
  EXPECT_EQ(seq.child(1).status(), NodeStatus::PENDING);
  run(seq);
  EXPECT_EQ(seq.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.started, (std::vector<std::string>{key("a"), key("b")}));
  EXPECT_EQ(factory_.running, 0);
}

TEST_F(TreeTest, EmptyGroupSucceedsAtOnce)
{
  SequenceTask seq("empty");
  EXPECT_EQ(seq.tick(), NodeStatus::SUCCEEDED);
}

TEST_F(TreeTest, SerialConstraintsOrderParallelChildren)
{
  ParallelTask par("par");
  par.addChild(leaf("a"));
  par.addChild(leaf("b"));
  par.addChild(leaf("c"));
  par.addSerialConstraint(0, 2);  // c after a; b free
  factory_.add(key("a"), Script::ok(3));
  factory_.add(key("b"), Script::ok(5));
  par.tick();
  EXPECT_EQ(factory_.running, 2);
  EXPECT_EQ(par.child(0).status(), NodeStatus::RUNNING);
  EXPECT_EQ(par.child(1).status(), NodeStatus::RUNNING);
  EXPECT_EQ(par.child(2).status(), NodeStatus::PENDING);
  par.tick();
  par.tick();  // a succeeds on its third poll; c starts in the same tick
  EXPECT_EQ(par.child(0).status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count(key("c")), 1);
  run(par);
  EXPECT_EQ(par.status(), NodeStatus::SUCCEEDED);
}

TEST_F(TreeTest, FailureReachesTheNearestHandlerThatTakesIt)
{
  std::vector<std::string> log;
  SequenceTask outer("outer");
  auto inner = std::make_unique<SequenceTask>("inner");
  auto a = leaf("a");
  a->addHandler(std::make_unique<SpyHandler>("spyLeaf", log));
  a->addHandler(std::make_unique<RetryHandler>(RetryLimits{{FailureType::STALLED, 1}}));
  inner->addChild(std::move(a));
  inner->addHandler(std::make_unique<SpyHandler>("spyInner", log));
  auto& inner_ref = outer.addChild(std::move(inner));
  auto& outer_retry = static_cast<RetryHandler&>(
      outer.addHandler(std::make_unique<RetryHandler>(RetryLimits{{FailureType::BLOCKED, 1}})));

  // STALLED: taken by the leaf's own retry; nobody above sees it.
  factory_.add(key("a"), Script::fail(FailureType::STALLED));
  // BLOCKED: passes the leaf and the inner sequence, taken by the outer retry.
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED));
  run(outer);
  EXPECT_EQ(outer.status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count(key("a")), 3);
  EXPECT_EQ(log, (std::vector<std::string>{"spyLeaf@Goto:STALLED", "spyLeaf@Goto:BLOCKED",
                                           "spyInner@inner:BLOCKED"}));
  EXPECT_EQ(outer_retry.attempts(FailureType::BLOCKED), 1);
  EXPECT_EQ(inner_ref.lastFailure()->type, FailureType::BLOCKED);
}

TEST_F(TreeTest, UnhandledFailureFailsEveryAncestor)
{
  SequenceTask outer("outer");
  auto inner = std::make_unique<SequenceTask>("inner");
  inner->addChild(leaf("a"));
  inner->addChild(leaf("b"));
  outer.addChild(std::move(inner));
  factory_.add(key("a"), Script::fail(FailureType::GRASP_FAILED));
  run(outer);
  EXPECT_EQ(outer.status(), NodeStatus::FAILED);
  ASSERT_TRUE(outer.failure().has_value());
  EXPECT_EQ(outer.failure()->type, FailureType::GRASP_FAILED);
  EXPECT_EQ(outer.failure()->behaviour, "Goto");
  EXPECT_EQ(outer.child(0).status(), NodeStatus::FAILED);
  EXPECT_EQ(outer.child(0).child(1).status(), NodeStatus::PENDING);  // never started
  EXPECT_EQ(factory_.count(key("b")), 0);
}

TEST_F(TreeTest, RetryLimitsArePerFailureType)
{
  auto t = leaf("a");
  auto& retry = static_cast<RetryHandler&>(t->addHandler(std::make_unique<RetryHandler>(
      RetryLimits{{FailureType::BLOCKED, 2}, {FailureType::STALLED, 1}})));
  // Two BLOCKED and one STALLED are retried; the second STALLED is not.
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED));
  factory_.add(key("a"), Script::fail(FailureType::STALLED));
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED));
  factory_.add(key("a"), Script::fail(FailureType::STALLED));
  run(*t);
  EXPECT_EQ(t->status(), NodeStatus::FAILED);
  EXPECT_EQ(t->starts(), 4);
  EXPECT_EQ(retry.attempts(FailureType::BLOCKED), 2);
  EXPECT_EQ(retry.attempts(FailureType::STALLED), 1);
  ASSERT_FALSE(t->failure()->history.empty());
  EXPECT_NE(t->failure()->history.back().find("STALLED exhausted (1)"), std::string::npos);

  // A third BLOCKED after a reset from above: counters start again.
  t->reset();
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED), 2);
  run(*t);
  EXPECT_EQ(t->status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(retry.attempts(FailureType::BLOCKED), 2);
}

TEST_F(TreeTest, UnlistedTypeIsNotRetried)
{
  auto t = leaf("a");
  t->addHandler(std::make_unique<RetryHandler>(RetryLimits{{FailureType::BLOCKED, 5}}));
  factory_.add(key("a"), Script::fail(FailureType::DROPPED));
  run(*t);
  EXPECT_EQ(t->status(), NodeStatus::FAILED);
  EXPECT_EQ(t->starts(), 1);
}

TEST_F(TreeTest, RetryDelayUsesTheInjectedClock)
{
  auto t = leaf("a");
  t->addHandler(
      std::make_unique<RetryHandler>(RetryLimits{{FailureType::BLOCKED, 1}}, 2.0, &clock_));
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED));
  EXPECT_EQ(t->tick(), NodeStatus::RUNNING);  // failed, waiting 2 s
  EXPECT_TRUE(t->handlerWaiting());
  clock_.advance(1.0);
  t->tick();
  t->tick();
  EXPECT_EQ(t->starts(), 1);
  clock_.advance(1.5);
  t->tick();  // delay over: retry
  t->tick();  // started again
  EXPECT_EQ(t->starts(), 2);
  run(*t);
  EXPECT_EQ(t->status(), NodeStatus::SUCCEEDED);
}

TEST_F(TreeTest, BehaviourTimeoutFailsAndHaltsTheBehaviour)
{
  auto t = leaf("a", 1.0);
  factory_.add(key("a"), Script::hang());
  run(*t);
  EXPECT_EQ(t->status(), NodeStatus::FAILED);
  EXPECT_EQ(t->failure()->type, FailureType::TIMEOUT);
  EXPECT_EQ(factory_.running, 0);
  EXPECT_EQ(factory_.halts, 1);
}

TEST_F(TreeTest, HaltStopsEveryRunningDescendant)
{
  SequenceTask root("root");
  auto par = std::make_unique<ParallelTask>("par");
  par->addChild(leaf("a"));
  par->addChild(leaf("b"));
  auto nested = std::make_unique<SequenceTask>("nested");
  nested->addChild(leaf("c"));
  nested->addChild(leaf("d"));
  par->addChild(std::move(nested));
  root.addChild(std::move(par));
  root.addChild(leaf("e"));
  for (const char* k : {"a", "b", "c"})
    factory_.add(key(k), Script::hang());
  root.tick();
  root.tick();
  EXPECT_EQ(factory_.running, 3);
  EXPECT_EQ(countStatus(snapshotTree(root), NodeStatus::RUNNING), 6);

  root.halt();
  const auto nodes = snapshotTree(root);
  EXPECT_EQ(countStatus(nodes, NodeStatus::RUNNING), 0);
  EXPECT_EQ(factory_.running, 0);
  EXPECT_EQ(factory_.halts, 3);
  EXPECT_EQ(root.status(), NodeStatus::HALTED);
  EXPECT_EQ(root.child(0).child(0).status(), NodeStatus::HALTED);
  EXPECT_EQ(root.child(0).child(2).child(0).status(), NodeStatus::HALTED);
  EXPECT_EQ(root.child(0).child(2).child(1).status(), NodeStatus::PENDING);  // never started
  EXPECT_EQ(root.child(1).status(), NodeStatus::PENDING);
  EXPECT_EQ(root.tick(), NodeStatus::HALTED);  // stays halted

  // Reset and run again to the end.
  root.reset();
  run(root);
  EXPECT_EQ(root.status(), NodeStatus::SUCCEEDED);
}

TEST_F(TreeTest, FailureInParallelHaltsTheSiblings)
{
  ParallelTask par("par");
  par.addChild(leaf("a"));
  par.addChild(leaf("b"));
  factory_.add(key("a"), Script::fail(FailureType::COLLISION_STOP, 2));
  factory_.add(key("b"), Script::hang());
  run(par);
  EXPECT_EQ(par.status(), NodeStatus::FAILED);
  EXPECT_EQ(par.child(1).status(), NodeStatus::HALTED);
  EXPECT_EQ(factory_.running, 0);
}

TEST_F(TreeTest, FallbackRunsAnotherSubtree)
{
  auto t = leaf("a");
  auto fb = leaf("alt");
  t->addHandler(std::make_unique<FallbackHandler>("Fallback", std::move(fb),
                                                  std::set<FailureType>{FailureType::BLOCKED}));
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED));
  factory_.add(key("alt"), Script::ok(2));
  run(*t);
  EXPECT_EQ(t->status(), NodeStatus::SUCCEEDED);
  EXPECT_EQ(factory_.count(key("alt")), 1);
  const auto nodes = snapshotTree(*t);
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[1].recovery_of, "Fallback");
  EXPECT_EQ(nodes[1].parent, 0);

  // A failing fallback passes its failure on, with the history.
  auto u = leaf("b");
  u->addHandler(std::make_unique<FallbackHandler>("Fallback", leaf("alt2")));
  factory_.add(key("b"), Script::fail(FailureType::STALLED));
  factory_.add(key("alt2"), Script::fail(FailureType::MISALIGNED));
  run(*u);
  EXPECT_EQ(u->status(), NodeStatus::FAILED);
  EXPECT_EQ(u->failure()->type, FailureType::MISALIGNED);
  EXPECT_FALSE(u->failure()->history.empty());
}

TEST_F(TreeTest, EscalateHandlerRemapsAndMarks)
{
  SequenceTask seq("seq");
  auto a = leaf("a");
  a->addHandler(std::make_unique<EscalateHandler>(
      std::map<FailureType, FailureType>{{FailureType::TIMEOUT, FailureType::STALLED}},
      std::set<FailureType>{FailureType::ESTOP}, "escalated by test"));
  seq.addChild(std::move(a));
  auto& retry = static_cast<RetryHandler&>(
      seq.addHandler(std::make_unique<RetryHandler>(RetryLimits{{FailureType::STALLED, 1}})));
  factory_.add(key("a"), Script::fail(FailureType::TIMEOUT));  // becomes STALLED: retried
  factory_.add(key("a"), Script::fail(FailureType::ESTOP));
  run(seq);
  EXPECT_EQ(retry.attempts(FailureType::STALLED), 1);
  EXPECT_EQ(seq.status(), NodeStatus::FAILED);
  EXPECT_EQ(seq.failure()->type, FailureType::ESTOP);
  EXPECT_TRUE(seq.failure()->operator_only);
  EXPECT_EQ(seq.failure()->history.back(), "escalated by test");
}

TEST_F(TreeTest, FailureCarriesPoseProgressAndBehaviour)
{
  auto t = leaf("a");
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED, 3, 0.4));
  run(*t);
  const Failure& f = *t->failure();
  EXPECT_EQ(f.behaviour, "Goto");
  EXPECT_EQ(f.component_id, "a");
  EXPECT_TRUE(f.has_robot_pose);
  EXPECT_DOUBLE_EQ(f.robot_pose.x, 3.0);  // the fake reports x = polls
  EXPECT_DOUBLE_EQ(f.progress, 0.4);
  EXPECT_TRUE(world_.has_robot_pose);
  EXPECT_NE(f.describe().find("BLOCKED in Goto"), std::string::npos);
}

TEST_F(TreeTest, SnapshotListsNodesWithParentsAndFailures)
{
  SequenceTask root("root");
  auto inner = std::make_unique<SequenceTask>("inner");
  auto a = leaf("a");
  a->addHandler(std::make_unique<RetryHandler>(RetryLimits{{FailureType::BLOCKED, 1}}));
  inner->addChild(std::move(a));
  root.addChild(std::move(inner));
  root.addChild(leaf("b"));
  factory_.add(key("a"), Script::fail(FailureType::BLOCKED));
  run(root);
  const auto nodes = snapshotTree(root);
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(nodes[0].name, "root");
  EXPECT_EQ(nodes[0].parent, -1);
  EXPECT_EQ(nodes[1].name, "inner");
  EXPECT_EQ(nodes[1].depth, 1);
  EXPECT_EQ(nodes[2].parent, 1);
  EXPECT_EQ(nodes[2].depth, 2);
  EXPECT_EQ(nodes[2].kind, "Behaviour");
  EXPECT_EQ(nodes[3].parent, 0);
  ASSERT_TRUE(nodes[2].last_failure.has_value());
  EXPECT_EQ(nodes[2].last_failure->type, FailureType::BLOCKED);
  EXPECT_EQ(nodes[2].handlers, std::vector<std::string>{"Retry{BLOCKED 1/1}"});
  EXPECT_EQ(countStatus(nodes, NodeStatus::SUCCEEDED), 4);
  const std::string text = snapshotToText(nodes);
  EXPECT_NE(text.find("    Goto [SUCCEEDED]"), std::string::npos) << text;
}

TEST(FailureNames, RoundTrip)
{
  for (FailureType t : allFailureTypes())
  {
    FailureType back = FailureType::INTERNAL;
    ASSERT_TRUE(parseFailureType(failureTypeName(t), back)) << failureTypeName(t);
    EXPECT_EQ(back, t);
  }
  FailureType x;
  EXPECT_FALSE(parseFailureType("NOPE", x));
  EXPECT_EQ(static_cast<int>(OutcomeCode::NO_REPAIR), 3);
  EXPECT_EQ(static_cast<int>(OutcomeCode::TIMEOUT), 7);
  EXPECT_STREQ(outcomeName(OutcomeCode::INVALID_REQUEST), "INVALID_REQUEST");
}
