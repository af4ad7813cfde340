// The motion-evaluated edge evaluator: crane rules, costs, caching (its collision world:
// test_motion_world.cpp; the drive planner: test_drive_planner.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/lattice.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/search.h"
#include "lattice_goal.h"
#include "motion_test_util.h"

using namespace asm_planner;
using namespace asm_planner::test;

namespace
{
void expectSame(const EdgeCost& a, const EdgeCost& b)
{
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.reason, b.reason);
  ASSERT_EQ(a.retrieve_path.size(), b.retrieve_path.size());
  ASSERT_EQ(a.install_path.size(), b.install_path.size());
  for (std::size_t i = 0; i < a.retrieve_path.size(); ++i)
  {
    EXPECT_EQ(a.retrieve_path[i].x, b.retrieve_path[i].x);
    EXPECT_EQ(a.retrieve_path[i].y, b.retrieve_path[i].y);
    EXPECT_EQ(a.retrieve_path[i].yaw, b.retrieve_path[i].yaw);
  }
  for (std::size_t i = 0; i < a.install_path.size(); ++i)
  {
    EXPECT_EQ(a.install_path[i].x, b.install_path[i].x);
    EXPECT_EQ(a.install_path[i].y, b.install_path[i].y);
    EXPECT_EQ(a.install_path[i].yaw, b.install_path[i].yaw);
  }
}
}  // namespace

TEST(MotionCost, DeterministicAndOrderIndependent)
{
  GoalSpec g = lattice(1, 1);
  g.environment.obstacles.push_back(box("crate", 7.0, 4.0, 0.8, 0.8));
  const AssemblyModel m(g);
  const std::vector<Word> s = state(m, {"n0_0", "bx0_0"});
  std::vector<EdgeQuery> queries;
  for (int c : {m.indexOf("n1_0"), m.indexOf("by0_0")})
    for (int a = 0; a < m.approachCount(); ++a)
      for (int from : {START_POSITION, ANY_POSITION, m.indexOf("n0_0") * m.approachCount() + 1})
        queries.push_back({s.data(), c, a, from});
  MotionEdgeEvaluator first(m);
  MotionEdgeEvaluator second(m);
  std::vector<EdgeCost> forward;
  for (const EdgeQuery& q : queries)
    forward.push_back(first.evaluate(q));
  std::vector<EdgeCost> backward(queries.size());
  for (std::size_t i = queries.size(); i-- > 0;)
    backward[i] = second.evaluate(queries[i]);
  for (std::size_t i = 0; i < queries.size(); ++i)
    expectSame(forward[i], backward[i]);

  // Two threads on a third evaluator agree too.
  MotionEdgeEvaluator shared(m);
  std::vector<EdgeCost> threaded(queries.size());
  auto run = [&](std::size_t parity)
  {
    for (std::size_t i = parity; i < queries.size(); i += 2)
      threaded[i] = shared.evaluate(queries[i]);
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  for (std::size_t i = 0; i < queries.size(); ++i)
    expectSame(forward[i], threaded[i]);
}

TEST(MotionCost, NeverBelowTheProxy)
{
  const GoalSpec g = lattice(2, 2);
  const AssemblyModel m(g);
  const AssemblyGraph graph(m);
  GeometricProxyCost proxy(m);
  MotionEdgeEvaluator motion(m);
  const int k = m.approachCount();
  // Breadth-first over the first three levels of the graph, a few states per level.
  std::vector<std::vector<Word>> level{std::vector<Word>(graph.words(), 0)};
  int compared = 0;
  int infeasible = 0;
  std::vector<int> add;
  for (int depth = 0; depth < 3; ++depth)
  {
    std::vector<std::vector<Word>> next;
    for (const std::vector<Word>& s : level)
    {
      graph.addable(s.data(), add);
      std::vector<int> positions{START_POSITION, ANY_POSITION};
      for (int i = 0; i < m.size(); ++i)
        if (testBit(s.data(), i))
          for (int a = 0; a < k; ++a)
            positions.push_back(i * k + a);
      for (int c : add)
      {
        for (int a = 0; a < k; ++a)
        {
          for (int from : positions)
          {
            const EdgeQuery q{s.data(), c, a, from};
            const EdgeCost e = motion.evaluate(q);
            const EdgeCost p = proxy.evaluate(q);
            if (!e.feasible)
            {
              ++infeasible;
              EXPECT_FALSE(e.failed_subtask.empty());
              EXPECT_EQ(e.reason.rfind(e.failed_subtask + ": ", 0), 0u) << e.reason;
              continue;
            }
            // The bounds add up in another order than the costs: allow for rounding.
            EXPECT_GE(e.cost * (1 + 1e-12), motion.lowerBound(c));
            EXPECT_GE(e.cost * (1 + 1e-12),
                      motion.retrieveLowerBound(from, c) + motion.installLowerBound(c));
            if (!p.feasible)
              continue;
            ++compared;
            EXPECT_GE(e.cost, p.cost) << m.component(c).id << " a" << a << " from " << from;
            EXPECT_GE(e.drive_to_storage, p.drive_to_storage);
            EXPECT_GE(e.drive_to_install, p.drive_to_install);
            EXPECT_EQ(e.install_path.empty(), false);
            EXPECT_EQ(e.retrieve_path.empty(), from == ANY_POSITION);
          }
        }
        if (next.size() < 4)
        {
          std::vector<Word> t = s;
          setBit(t.data(), c);
          next.push_back(t);
        }
      }
    }
    level = next;
  }
  EXPECT_GT(compared, 200);
  EXPECT_LT(infeasible, compared);
  EXPECT_GT(motion.medianEvaluationMs(), 0.0);
}

TEST(MotionCost, ApproachInsideAnObstacleIsImpassable)
{
  GoalSpec g = lattice(1, 1);
  const AssemblyModel plain(g);
  const Component& beam = plain.component(plain.indexOf("bx0_0"));
  const Pose2D a1 = beam.approaches[1];
  g.environment.obstacles.push_back(box("crate", a1.x, a1.y, 0.4, 0.4));
  const AssemblyModel m(g);
  MotionEdgeEvaluator motion(m);
  const std::vector<Word> s = state(m, {"n0_0"});
  const EdgeCost e = motion.evaluate({s.data(), beam.index, 1, START_POSITION});
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.failed_subtask, "InstallComponent");
  EXPECT_EQ(e.reason.rfind("InstallComponent: approach pose 1 of bx0_0 at (", 0), 0u) << e.reason;
  EXPECT_NE(e.reason.find("collides with obstacle crate"), std::string::npos) << e.reason;
  // The other side is fine.
  EXPECT_TRUE(motion.evaluate({s.data(), beam.index, 0, START_POSITION}).feasible);
}

TEST(MotionCost, WalledOffStorageIsImpassable)
{
  GoalSpec g = lattice(1, 1);
  const Rect room = g.environment.bounds;
  // A wall across the room between the south storage row and everything else.
  g.environment.obstacles.push_back(box("fence", 0.5 * (room.min[0] + room.max[0]),
                                        room.min[1] + 2.2, room.max[0] - room.min[0], 0.2));
  const AssemblyModel m(g);
  MotionEdgeEvaluator motion(m);
  const int c = m.indexOf("n0_0");
  ASSERT_LT(m.component(c).storage.y, room.min[1] + 1.0);  // in the south row
  const std::vector<Word> empty(1, 0);
  const EdgeCost e = motion.evaluate({empty.data(), c, 0, START_POSITION});
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.failed_subtask, "RetrieveComponent");
  EXPECT_EQ(e.reason.rfind("RetrieveComponent: no path from (", 0), 0u) << e.reason;
  EXPECT_NE(e.reason.find("to the pick pose of n0_0 at ("), std::string::npos) << e.reason;
}

TEST(MotionCost, BraceAndRepositionRules)
{
  GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  const int bx = m.indexOf("bx0_0");
  const int n1 = m.indexOf("n1_0");
  const Component& beam = m.component(bx);
  const Component& free_node = m.component(n1);

  // A beam hanging from one node: braced at its free end (towards n1_0).
  const std::vector<Word> one = state(m, {"n0_0"});
  CraneStep brace = braceStep(m, one.data(), bx);
  ASSERT_TRUE(brace.needed);
  EXPECT_EQ(brace.component, bx);
  EXPECT_NEAR(std::hypot(brace.hook.x - free_node.center[0], brace.hook.y - free_node.center[1]),
              0.5 * g.structure.node_size[0], 1e-9);
  // A node installed at the free end of the hanging beam: the crane still holds the beam.
  const std::vector<Word> hanging = state(m, {"n0_0", "bx0_0"});
  brace = braceStep(m, hanging.data(), n1);
  ASSERT_TRUE(brace.needed);
  EXPECT_EQ(brace.component, bx);
  // Nothing hangs, nothing closes: a lone node, a beam between two installed nodes.
  const std::vector<Word> empty(1, 0);
  EXPECT_FALSE(braceStep(m, empty.data(), n1).needed);
  EXPECT_FALSE(repositionStep(m, empty.data(), n1, 0.01).needed);
  const std::vector<Word> nodes = state(m, {"n0_0", "n1_0"});
  EXPECT_FALSE(braceStep(m, nodes.data(), bx).needed);

  // The last beam of the cell closes it: reposition along its axis by 1 % of its length.
  const std::vector<Word> open =
      state(m, {"n0_0", "n1_0", "n0_1", "n1_1", "bx0_0", "by0_0", "by1_0"});
  const int last = m.indexOf("bx0_1");
  const CraneStep rep = repositionStep(m, open.data(), last, 0.01);
  ASSERT_TRUE(rep.needed);
  EXPECT_EQ(rep.component, last);
  EXPECT_NEAR(std::hypot(rep.dx, rep.dy), 0.01 * m.component(last).size[0], 1e-12);
  EXPECT_NEAR(rep.dx * std::sin(m.component(last).yaw) - rep.dy * std::cos(m.component(last).yaw),
              0.0, 1e-12);

  MotionEdgeEvaluator motion(m);
  const EdgeCost braced = motion.evaluate({one.data(), bx, 0, START_POSITION});
  ASSERT_TRUE(braced.feasible) << braced.reason;
  EXPECT_TRUE(braced.brace.needed);
  EXPECT_FALSE(braced.reposition.needed);
  const EdgeCost closing = motion.evaluate({open.data(), last, 0, START_POSITION});
  ASSERT_TRUE(closing.feasible) << closing.reason;
  EXPECT_TRUE(closing.reposition.needed);
  EXPECT_FALSE(closing.brace.needed);
  const double base = closing.drive_to_storage + closing.drive_to_install + closing.manipulation;
  EXPECT_GE(closing.cost, base + motion.options().reposition_cost - 1e-9);

  // The hook outside the crane's workspace: BraceStructure fails.
  GoalSpec small = g;
  small.crane.workspace = {{{beam.center[0] - 2.0, beam.center[1] - 2.0}},
                           {{beam.center[0], beam.center[1] + 2.0}}};  // west half only
  const AssemblyModel ms(small);
  MotionEdgeEvaluator small_motion(ms);
  const EdgeCost out = small_motion.evaluate({one.data(), bx, 0, START_POSITION});
  EXPECT_FALSE(out.feasible);
  EXPECT_EQ(out.failed_subtask, "BraceStructure");
  EXPECT_NE(out.reason.find("bx0_0"), std::string::npos) << out.reason;

  // A workspace that is exactly the structure's bounds: the repositioned structure leaves it.
  GoalSpec tight = g;
  const std::vector<Word> full =
      state(m, {"n0_0", "n1_0", "n0_1", "n1_1", "bx0_0", "by0_0", "by1_0", "bx0_1"});
  tight.crane.workspace = structureBounds(m, full.data());
  const AssemblyModel mt(tight);
  MotionEdgeEvaluator tight_motion(mt);
  const EdgeCost moved = tight_motion.evaluate({open.data(), last, 0, START_POSITION});
  EXPECT_FALSE(moved.feasible);
  EXPECT_EQ(moved.failed_subtask, "RepositionStructure");
}

TEST(MotionCost, CacheAndObservedObstacles)
{
  const GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  MotionEdgeEvaluator motion(m);
  EXPECT_EQ(motion.name(), "motion");
  const std::vector<Word> s = state(m, {"n0_0"});
  const EdgeQuery q{s.data(), m.indexOf("bx0_0"), 0, START_POSITION};
  const EdgeCost e = motion.evaluate(q);
  ASSERT_TRUE(e.feasible) << e.reason;
  EXPECT_EQ(motion.evaluations(), 1u);
  EXPECT_EQ(motion.cacheHits(), 0u);
  expectSame(motion.evaluate(q), e);
  EXPECT_EQ(motion.evaluations(), 1u);
  EXPECT_EQ(motion.cacheHits(), 1u);
  EXPECT_EQ(motion.cacheSize(), 1u);
  EXPECT_GE(motion.driveCacheSize(), 2u);
  ASSERT_GE(e.retrieve_path.size(), 2u);
  EXPECT_EQ(e.retrieve_path.front().x, g.manipulator.start.x);
  EXPECT_EQ(e.retrieve_path.back().x, m.component(q.component).pick.x);
  EXPECT_EQ(e.install_path.back().x, m.component(q.component).approaches[0].x);

  // An obstacle far from every path keeps the entry; one on the retrieve path drops it.
  const Rect& room = g.environment.bounds;
  EXPECT_EQ(motion.addObstacle(box("far", room.max[0] - 0.3, room.max[1] - 3.0, 0.2, 0.2)), 0u);
  EXPECT_EQ(motion.evaluate(q).cost, e.cost);
  const Pose2D& mid = e.retrieve_path[e.retrieve_path.size() / 2];
  const Pose2D& prev = e.retrieve_path[e.retrieve_path.size() / 2 - 1];
  const ObstacleSpec seen = box("seen", 0.5 * (mid.x + prev.x), 0.5 * (mid.y + prev.y), 0.3, 0.3);
  EXPECT_GE(motion.addObstacle(seen), 1u);
  EXPECT_EQ(motion.observedObstacles().size(), 2u);
  const EdgeCost repaired = motion.evaluate(q);
  EXPECT_EQ(motion.evaluations(), 2u);

  // The same as an evaluator that knew both obstacles from the start.
  GoalSpec known = g;
  known.environment.obstacles.push_back(box("far", room.max[0] - 0.3, room.max[1] - 3.0, 0.2, 0.2));
  known.environment.obstacles.push_back(seen);
  const AssemblyModel mk(known);
  MotionEdgeEvaluator fresh(mk);
  const EdgeCost f = fresh.evaluate(q);
  EXPECT_EQ(repaired.feasible, f.feasible);
  EXPECT_EQ(repaired.cost, f.cost);
  EXPECT_EQ(repaired.retrieve_path.size(), f.retrieve_path.size());
  if (repaired.feasible)
  {
    EXPECT_GT(repaired.cost, e.cost);
    MotionWorld world(mk);
    world.setScene({s.data(), q.component, {}});
    EXPECT_TRUE(pathFreeDense(world, repaired.retrieve_path));
  }
  EXPECT_GT(motion.clearObstacles(), 0u);
  expectSame(motion.evaluate(q), e);
}

TEST(MotionCost, ImpassableEntriesOutliveAnObstacleAndRepeatsAddNothing)
{
  const GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  MotionEdgeEvaluator motion(m);
  const std::vector<Word> s = state(m, {"n0_0"});
  const Component& beam = m.component(m.indexOf("bx0_0"));
  const EdgeQuery q{s.data(), beam.index, 1, START_POSITION};
  ASSERT_TRUE(motion.evaluate(q).feasible);
  // A crate seen on the approach pose: the entry is dropped, and evaluated again impassable.
  const Pose2D a1 = beam.approaches[1];
  EXPECT_GE(motion.addObstacle(box("crate", a1.x, a1.y, 0.4, 0.4)), 1u);
  ASSERT_FALSE(motion.evaluate(q).feasible);
  const uint64_t evaluated = motion.evaluations();

  // One more obstacle never opens a way: the impassable entry is kept, not evaluated again.
  const Rect& room = g.environment.bounds;
  const ObstacleSpec far = box("far", room.max[0] - 0.3, room.max[1] - 3.0, 0.2, 0.2);
  motion.addObstacle(far);
  EXPECT_FALSE(motion.evaluate(q).feasible);
  EXPECT_EQ(motion.evaluations(), evaluated);
  // The same box again (a repair and then the re-plan report it): nothing added or dropped.
  const std::size_t cached = motion.cacheSize();
  EXPECT_EQ(motion.addObstacle(far), 0u);
  EXPECT_EQ(motion.observedObstacles().size(), 2u);
  EXPECT_EQ(motion.cacheSize(), cached);
  // Without the obstacles the edge is feasible again: everything was forgotten.
  motion.clearObstacles();
  EXPECT_TRUE(motion.evaluate(q).feasible);
  EXPECT_EQ(motion.evaluations(), evaluated + 1);
}

TEST(MotionCost, PlansTheGeneratedLattice)
{
  LatticeOptions o;
  GoalSpec g;
  ASSERT_TRUE(makeLatticeGoal(o, g).ok());
  const AssemblyModel m(g);
  const AssemblyGraph graph(m);
  MotionEdgeEvaluator motion(m);
  AssemblyPlanner planner(graph, motion);
  SearchOptions options;
  options.time_limit = 30.0;
  planner.setup(options);
  const PlanResult r = planner.solve();
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_EQ(static_cast<int>(r.plan.steps.size()), m.size());
  EXPECT_GT(motion.evaluations(), 0u);
  EXPECT_LT(motion.medianEvaluationMs(), 3.0);
}
