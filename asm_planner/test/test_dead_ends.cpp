// Dead ends: the sets DeadEnds keeps, and a search that drops the states they rule out.
#include <gtest/gtest.h>

#include <string>

#include "asm_planner/dead_ends.h"
#include "asm_planner/search.h"
#include "lattice_goal.h"

using namespace asm_planner;

namespace
{
std::vector<Word> stateOf(std::initializer_list<int> installed)
{
  std::vector<Word> s(1, 0);
  for (int c : installed)
    setBit(s.data(), c);
  return s;
}

/// The proxy, but installing `blocked` is impassable into any structure holding one of
/// `blockers` and not `unless` (lasting as `lasting` says); counts the evaluations.
class BlockedAfter : public EdgeCostModel
{
 public:
  BlockedAfter(const AssemblyModel& m, int blocked, std::vector<int> blockers, bool lasting,
               int unless = -1)
      : proxy_(m),
        blocked_(blocked),
        blockers_(std::move(blockers)),
        lasting_(lasting),
        unless_(unless)
  {
  }
  EdgeCost evaluate(const EdgeQuery& q) override
  {
    ++evaluations;
    bool hit = false;
    for (int b : blockers_)
      hit = hit || testBit(q.source, b);
    if (q.component == blocked_ && hit && !(unless_ >= 0 && testBit(q.source, unless_)))
    {
      EdgeCost e;
      e.feasible = false;
      e.failed_subtask = "InstallComponent";
      e.reason = "InstallComponent: blocked";
      e.lasting = lasting_;
      return e;
    }
    return proxy_.evaluate(q);
  }
  double lowerBound(int c) const override { return proxy_.lowerBound(c); }
  double retrieveLowerBound(int p, int c) const override { return proxy_.retrieveLowerBound(p, c); }
  double installLowerBound(int c) const override { return proxy_.installLowerBound(c); }
  std::string name() const override { return "blocked-after"; }
  int evaluations = 0;

 private:
  GeometricProxyCost proxy_;
  int blocked_;
  std::vector<int> blockers_;
  bool lasting_;
  int unless_;
};

PlanResult solve(const AssemblyGraph& g, EdgeCostModel& costs, const Word* initial = nullptr)
{
  AssemblyPlanner p(g, costs);
  SearchOptions o;
  o.graph = GraphKind::EXTENDED;
  o.mode = SearchMode::EAGER;
  o.weight = 2.0;
  o.dead_ends = true;
  p.setup(o);
  return p.solve(initial);
}

/// Weight 2 with dead ends and, after `base_fallback_after` of the budget, the base-graph method.
SearchOptions withFallback(SearchMode mode, double base_fallback_after, uint64_t max_evaluations,
                           double time_limit)
{
  SearchOptions o;
  o.mode = mode;
  o.weight = 2.0;
  o.dead_ends = true;
  o.base_fallback_after = base_fallback_after;
  o.max_evaluations = max_evaluations;
  o.time_limit = time_limit;
  return o;
}

int stepOf(const Plan& plan, int component)
{
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
    if (plan.steps[i].component == component)
      return static_cast<int>(i);
  return -1;
}
}  // namespace

TEST(DeadEnds, KeepsMinimalSetsAndNamesTheComponentCutOff)
{
  DeadEnds d(4, 2, 1);
  EXPECT_EQ(d.deadComponent(stateOf({}).data()), -1);
  d.add(stateOf({0, 1}).data(), 3, 0);
  EXPECT_EQ(d.deadComponent(stateOf({0, 1, 2}).data()), -1) << "approach 1 of 3 is still open";
  d.add(stateOf({0, 1, 2}).data(), 3, 1);
  EXPECT_EQ(d.deadComponent(stateOf({0, 1, 2}).data()), 3);
  EXPECT_EQ(d.deadComponent(stateOf({0, 2}).data()), -1) << "{0, 1} is not held";
  EXPECT_EQ(d.deadComponent(stateOf({0, 1, 2, 3}).data()), -1) << "3 is installed";
  d.add(stateOf({0, 1, 2}).data(), 3, 0);  // holds {0, 1}: nothing new
  EXPECT_EQ(d.size(), 2u);
  d.add(stateOf({2}).data(), 3, 1);  // held by {0, 1, 2}, which goes
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(d.deadComponent(stateOf({0, 1, 2}).data()), 3);
  d.add(stateOf({5}).data(), 7, 0);  // out of range: ignored
  EXPECT_EQ(d.size(), 2u);
}

TEST(DeadEnds, TheSearchInstallsAComponentBeforeWhatCutsItOff)
{
  AssemblyModel m(test::latticeGoal(2, 1));
  AssemblyGraph g(m);
  // The middle beam across the two squares, impassable once the far corner node stands.
  const int blocked = m.indexOf("by1_0"), blocker = m.indexOf("n0_0");
  ASSERT_GE(blocked, 0);
  ASSERT_GE(blocker, 0);
  for (bool lasting : {true, false})
  {
    BlockedAfter costs(m, blocked, {blocker}, lasting);
    const PlanResult r = solve(g, costs);
    ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
    EXPECT_LT(stepOf(r.plan, blocked), stepOf(r.plan, blocker));
    if (lasting)
      EXPECT_GT(r.stats.dead_ends, 0u) << "states holding n0_0 without by1_0 are dead ends";
    else
      EXPECT_EQ(r.stats.dead_ends, 0u) << "an impassable edge that is not lasting proves nothing";
  }
}

TEST(DeadEnds, AComponentCutOffByItsOnlyNeighboursIsInfeasibleAfterFewerEvaluations)
{
  AssemblyModel m(test::latticeGoal(2, 1));
  AssemblyGraph g(m);
  // From the far corner node on, a corner beam can only be installed after one of its two
  // nodes (it must touch the structure): impassable after either, it never can be.
  const int blocked = m.indexOf("bx0_0");
  const std::vector<int> blockers{m.indexOf("n0_0"), m.indexOf("n1_0")};
  ASSERT_GE(blocked, 0);
  ASSERT_GE(blockers[0], 0);
  ASSERT_GE(blockers[1], 0);
  BlockedAfter lasting(m, blocked, blockers, true), not_lasting(m, blocked, blockers, false);
  const int corner = m.indexOf("n2_1");
  ASSERT_GE(corner, 0);
  const std::vector<Word> start = stateOf({corner});
  const PlanResult r = solve(g, lasting, start.data());
  const PlanResult exhaustive = solve(g, not_lasting, start.data());
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  ASSERT_EQ(exhaustive.outcome.code, StatusCode::INFEASIBLE) << exhaustive.outcome.message;
  EXPECT_NE(r.outcome.message.find("dropped as dead ends"), std::string::npos) << r.outcome.message;
  EXPECT_LT(lasting.evaluations * 2, not_lasting.evaluations) << "dead ends: " << r.stats.dead_ends;
}

TEST(DeadEnds, AnInfeasibleThatDroppedDeadEndsStillHandsOverToTheBaseGraphMethod)
{
  AssemblyModel m(test::latticeGoal(2, 1));
  AssemblyGraph g(m);
  // A premise that fails: the corner beam is "impassable for good" after its nodes, but not
  // once the far corner node stands (as a drive RRTConnect misses in one structure and finds
  // in a larger one). From its node on, the eager search's first expansion rules out every
  // order; the base-graph method, which evaluates its candidates' edges one by one, finds one.
  const int blocked = m.indexOf("bx0_0"), far = m.indexOf("n2_1");
  BlockedAfter costs(m, blocked, {m.indexOf("n0_0"), m.indexOf("n1_0")}, true, far);
  GeometricProxyCost optimistic(m);
  AssemblyPlanner p(g, costs, &optimistic);
  p.setup(withFallback(SearchMode::EAGER, 0.5, 0, 30.0));
  const std::vector<Word> start = stateOf({m.indexOf("n0_0")});
  const PlanResult r = p.solve(start.data());
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("base-graph fallback"), std::string::npos) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("dropped as dead ends"), std::string::npos) << r.outcome.message;
  EXPECT_LT(stepOf(r.plan, far), stepOf(r.plan, blocked));
}

TEST(DeadEnds, AfterAnEarlyInfeasibleTheBaseGraphMethodGetsOnlyItsShareOfTheBudget)
{
  AssemblyModel m(test::latticeGoal(2, 1));
  AssemblyGraph g(m);
  // The corner beam cut off for good from the far corner node on: the lazy extended search
  // drops every order in about 600 evaluations, and the base-graph method, without a plan
  // either, would spend about 900 more. With a budget of 1,600 it gets 800 (its share after a
  // TIMEOUT), not the 1,000 left: the rest is the caller's (planner_node's lattice re-plans).
  const int blocked = m.indexOf("bx0_0");
  const std::vector<int> blockers{m.indexOf("n0_0"), m.indexOf("n1_0")};
  const std::vector<Word> start = stateOf({m.indexOf("n2_1")});
  auto run = [&](double base_fallback_after, uint64_t max_evaluations)
  {
    BlockedAfter costs(m, blocked, blockers, true);
    GeometricProxyCost optimistic(m);
    AssemblyPlanner p(g, costs, &optimistic);
    p.setup(withFallback(SearchMode::LAZY, base_fallback_after, max_evaluations, 60.0));
    return p.solve(start.data());
  };
  const uint64_t budget = 1600;
  const PlanResult extended = run(0.0, 0);
  ASSERT_EQ(extended.outcome.code, StatusCode::INFEASIBLE) << extended.outcome.message;
  ASSERT_GT(extended.stats.dead_ends, 0u);
  ASSERT_LT(extended.stats.edges_evaluated, budget / 2) << "the extended half must end INFEASIBLE";
  const PlanResult r = run(0.5, budget);
  ASSERT_FALSE(r.outcome.ok()) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("the base-graph method then: the budget of 800 edge"),
            std::string::npos)
      << r.outcome.message;
  // It stops between candidates, so a few evaluations past its 800, and before the end it
  // reaches with the whole budget left.
  EXPECT_LT(r.stats.edges_evaluated, extended.stats.edges_evaluated + budget / 2 + 50);
  EXPECT_EQ(run(0.5, 0).outcome.message.find("the budget of"), std::string::npos)
      << "without a budget it ends by itself";
}
