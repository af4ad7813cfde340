// A* against Dijkstra over the fully enumerated graphs, the validator, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <queue>
#include <regex>
#include <sstream>

#include "asm_planner/goal_parser.h"
#include "asm_planner/lattice.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/search.h"
#include "lattice_goal.h"
#include "scenario_goal.h"

using namespace asm_planner;

namespace
{
GoalSpec lattice(int w, int h)
{
  return test::latticeGoal(w, h);
}

/// Textbook Dijkstra over the explicitly enumerated graph (no heuristic, no shared code with
/// the planner but the graph's successor rule and the cost model).
double dijkstra(const AssemblyGraph& g, EdgeCostModel& costs, bool extended)
{
  const int k = g.model().approachCount();
  StateTable states(g.components());
  std::vector<Word> s(g.words(), 0), t(g.words());
  using Key = std::pair<uint32_t, int>;
  std::map<Key, double> dist;
  using Item = std::pair<double, Key>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int start = extended ? START_POSITION : ANY_POSITION;
  const Key root{states.intern(s.data()), start};
  dist[root] = 0;
  open.push({0.0, root});
  std::vector<int> add;
  while (!open.empty())
  {
    const auto [d, key] = open.top();
    open.pop();
    if (d > dist[key])
      continue;
    std::copy(states.state(key.first), states.state(key.first) + g.words(), s.begin());
    if (g.isGoal(s.data()))
      return d;
    g.addable(s.data(), add);
    for (int c : add)
    {
      t = s;
      setBit(t.data(), c);
      const uint32_t child = states.intern(t.data());
      double best_base = INFINITY;
      for (int a = 0; a < k; ++a)
      {
        const EdgeCost e = costs.evaluate(EdgeQuery{s.data(), c, a, key.second});
        if (!e.feasible)
          continue;
        if (!extended)
        {
          best_base = std::min(best_base, e.cost);
          continue;
        }
        const Key ck{child, c * k + a};
        auto it = dist.find(ck);
        if (it == dist.end() || d + e.cost < it->second)
        {
          dist[ck] = d + e.cost;
          open.push({d + e.cost, ck});
        }
      }
      if (!extended && std::isfinite(best_base))
      {
        const Key ck{child, ANY_POSITION};
        auto it = dist.find(ck);
        if (it == dist.end() || d + best_base < it->second)
        {
          dist[ck] = d + best_base;
          open.push({d + best_base, ck});
        }
      }
    }
  }
  return INFINITY;
}

PlanResult plan(const AssemblyGraph& g, EdgeCostModel& costs, GraphKind kind, unsigned seed = 0,
                bool heuristic = true, double weight = 1.0, bool anytime = false)
{
  AssemblyPlanner p(g, costs);
  SearchOptions o;
  o.graph = kind;
  o.seed = seed;
  o.use_heuristic = heuristic;
  o.weight = weight;
  o.anytime = anytime;
  p.setup(o);
  return p.solve();
}
}  // namespace

TEST(Search, AStarIsOptimalAgainstDijkstraWithRandomCosts)
{
  for (auto [w, h] : {std::pair<int, int>{1, 1}, {2, 1}})
  {
    AssemblyModel m(lattice(w, h));
    AssemblyGraph g(m);
    for (unsigned seed = 1; seed <= 4; ++seed)
    {
      RandomCost costs(g.words(), seed);
      for (GraphKind kind : {GraphKind::EXTENDED, GraphKind::BASE})
      {
        const double best = dijkstra(g, costs, kind == GraphKind::EXTENDED);
        const PlanResult r = plan(g, costs, kind, seed);
        ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
        if (kind == GraphKind::EXTENDED)
        {
          EXPECT_NEAR(r.plan.cost, best, 1e-9) << w << "x" << h << " seed " << seed;
        }
        // Base plans are instantiated after the search, so only the search cost is comparable.
        EXPECT_TRUE(validatePlan(g, r.plan).ok());
        const PlanResult d = plan(g, costs, kind, seed, false);
        if (kind == GraphKind::EXTENDED)
        {
          EXPECT_NEAR(d.plan.cost, best, 1e-9);
        }
        EXPECT_LE(r.stats.expansions, d.stats.expansions) << "the heuristic should not hurt";
      }
    }
  }
}

TEST(Search, ProxyPlansAreValidOnEveryScenario)
{
  for (const std::string name :
       {"single_square.yaml", "two_squares.yaml", "four_square_lattice.yaml"})
  {
    AssemblyModel m(test::scenarioGoal(name));
    AssemblyGraph g(m);
    GeometricProxyCost costs(m);
    for (GraphKind kind : {GraphKind::EXTENDED, GraphKind::BASE})
    {
      const PlanResult r = plan(g, costs, kind);
      ASSERT_TRUE(r.outcome.ok()) << name << ": " << r.outcome.message;
      EXPECT_EQ(static_cast<int>(r.plan.steps.size()), m.size());
      EXPECT_TRUE(validatePlan(g, r.plan).ok()) << validatePlan(g, r.plan).message;
      double sum = 0;
      for (const PlanStep& s : r.plan.steps)
      {
        sum += s.cost;
        EXPECT_NEAR(s.cost, s.drive_to_storage + s.drive_to_install + s.manipulation, 1e-9);
      }
      EXPECT_NEAR(sum, r.plan.cost, 1e-6);
    }
  }
}

TEST(Search, ExtendedNeverCostsMoreThanInstantiatedBase)
{
  AssemblyModel m(test::scenarioGoal("two_squares.yaml"));
  AssemblyGraph g(m);
  GeometricProxyCost costs(m);
  const PlanResult ext = plan(g, costs, GraphKind::EXTENDED);
  const PlanResult base = plan(g, costs, GraphKind::BASE);
  ASSERT_TRUE(ext.outcome.ok() && base.outcome.ok());
  EXPECT_LE(ext.plan.cost, base.plan.cost + 1e-9);
}

TEST(Search, SameSeedSamePlan)
{
  AssemblyModel m(test::scenarioGoal("four_square_lattice.yaml"));
  AssemblyGraph g(m);
  GeometricProxyCost costs(m);
  const PlanResult a = plan(g, costs, GraphKind::EXTENDED, 7);
  const PlanResult b = plan(g, costs, GraphKind::EXTENDED, 7);
  ASSERT_TRUE(a.outcome.ok() && b.outcome.ok());
  EXPECT_EQ(planToYaml(a.plan, m), planToYaml(b.plan, m));
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  const PlanResult c = plan(g, costs, GraphKind::EXTENDED, 8);
  EXPECT_NEAR(a.plan.cost, c.plan.cost, 1e-9) << "another seed breaks ties differently, same cost";
}

TEST(Search, RejectsBadRequests)
{
  AssemblyModel m(lattice(1, 1));
  AssemblyGraph g(m);
  GeometricProxyCost costs(m);
  AssemblyPlanner p(g, costs);
  SearchOptions o;
  o.time_limit = 0;
  p.setup(o);
  EXPECT_EQ(p.solve().outcome.code, StatusCode::INVALID_REQUEST);
  o.time_limit = 10;
  p.setup(o);
  std::vector<Word> bad(g.words(), 0);
  setBit(bad.data(), m.indexOf("n0_0"));
  setBit(bad.data(), m.indexOf("n1_1"));
  EXPECT_EQ(p.solve(bad.data()).outcome.code, StatusCode::INVALID_REQUEST);
  EXPECT_EQ(p.solve(nullptr, 1000).outcome.code, StatusCode::INVALID_REQUEST);
}

TEST(Search, PlansFromAPartialStructure)
{
  AssemblyModel m(lattice(2, 1));
  AssemblyGraph g(m);
  GeometricProxyCost costs(m);
  AssemblyPlanner p(g, costs);
  p.setup(SearchOptions());
  std::vector<Word> s(g.words(), 0);
  for (const char* id : {"n0_0", "bx0_0", "n1_0"})
    setBit(s.data(), m.indexOf(id));
  const PlanResult r = p.solve(s.data(), m.indexOf("n1_0") * m.approachCount());
  ASSERT_TRUE(r.outcome.ok());
  EXPECT_EQ(r.plan.initial.size(), 3u);
  EXPECT_EQ(r.plan.steps.size(), 10u);
  EXPECT_TRUE(validatePlan(g, r.plan).ok());
}

TEST(Search, InfeasibleWhenEveryApproachIsBlocked)
{
  GoalSpec goal = lattice(1, 1);
  // A standoff longer than the room: every approach pose lies outside the walls.
  goal.manipulator.approach_standoff = 100.0;
  AssemblyModel m(goal);
  AssemblyGraph g(m);
  GeometricProxyCost costs(m);
  for (const GraphKind kind : {GraphKind::EXTENDED, GraphKind::BASE})
  {
    const PlanResult r = plan(g, costs, kind);
    ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE);
    EXPECT_NE(r.outcome.message.find("InstallComponent"), std::string::npos) << r.outcome.message;
    EXPECT_NE(r.outcome.message.find("outside the room"), std::string::npos) << r.outcome.message;
    // "... N of M evaluated edges impassable (id k, id k, ...)" (the base-graph method: after
    // "no candidate sequence left after K"): the tally names components of the goal and adds
    // up to N, every impassable edge the method evaluated.
    const std::string& msg = r.outcome.message;
    std::smatch found;
    ASSERT_TRUE(std::regex_search(
        msg, found, std::regex("([0-9]+) of [0-9]+ evaluated edges impassable \\(([^)]*)\\)")))
        << msg;
    const uint64_t n = std::stoull(found[1].str());
    EXPECT_EQ(n, r.stats.edges_impassable) << msg;
    ASSERT_GT(n, 0u) << msg;
    std::istringstream tally(found[2].str());
    uint64_t sum = 0;
    std::string id, count;
    while (tally >> id >> count)
    {
      EXPECT_GE(m.indexOf(id), 0) << id << " in " << msg;
      sum += std::stoull(count);  // "3," parses as 3
    }
    EXPECT_EQ(sum, n) << msg;
  }
}

class ValidatorTest : public ::testing::Test
{
 protected:
  ValidatorTest() : model_(lattice(2, 1)), graph_(model_), costs_(model_)
  {
    good_ = plan(graph_, costs_, GraphKind::EXTENDED).plan;
  }
  Outcome check(const Plan& p) { return validatePlan(graph_, p); }
  AssemblyModel model_;
  AssemblyGraph graph_;
  GeometricProxyCost costs_;
  Plan good_;
};

TEST_F(ValidatorTest, AcceptsThePlannersPlan)
{
  EXPECT_TRUE(check(good_).ok());
}

TEST_F(ValidatorTest, RejectsAMissingStep)
{
  Plan p = good_;
  p.steps.pop_back();
  const Outcome o = check(p);
  EXPECT_EQ(o.code, StatusCode::INVALID_REQUEST);
  EXPECT_NE(o.message.find("not the goal"), std::string::npos) << o.message;
}

TEST_F(ValidatorTest, RejectsAStepThatAddsTwoComponents)
{
  Plan p = good_;
  p.steps[1].target.push_back(p.steps[2].component);
  EXPECT_FALSE(check(p).ok());
}

TEST_F(ValidatorTest, RejectsABrokenChain)
{
  Plan p = good_;
  std::swap(p.steps[3], p.steps[4]);
  EXPECT_FALSE(check(p).ok());
}

TEST_F(ValidatorTest, RejectsARepeatedComponent)
{
  Plan p = good_;
  p.steps[5].component = p.steps[2].component;
  p.steps[5].component_id = p.steps[2].component_id;
  EXPECT_FALSE(check(p).ok());
}

TEST_F(ValidatorTest, RejectsADisconnectedStepEvenWithConsistentStates)
{
  // Re-order so that the second component does not touch the first, with states rewritten
  // to stay consistent: only the structural rule can catch it.
  Plan p;
  std::vector<int> order;
  for (const char* id : {"n0_0", "n1_1", "bx0_0"})
    order.push_back(model_.indexOf(id));
  std::vector<int> state;
  for (int c : order)
  {
    PlanStep s;
    s.component = c;
    s.component_id = model_.component(c).id;
    s.source = state;
    state.push_back(c);
    std::sort(state.begin(), state.end());
    s.target = state;
    p.steps.push_back(s);
  }
  const Outcome o = check(p);
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message.find("step 2"), std::string::npos) << o.message;
}

TEST_F(ValidatorTest, RejectsClosingBothCellsBeforeTheMiddleBeam)
{
  Plan p;
  std::vector<int> state;
  for (const char* id : {"n0_0", "bx0_0", "n1_0", "bx1_0", "n2_0", "by2_0", "n2_1", "bx1_1", "n1_1",
                         "bx0_1", "n0_1", "by0_0", "by1_0"})
  {
    const int c = model_.indexOf(id);
    PlanStep s;
    s.component = c;
    s.component_id = id;
    s.source = state;
    state.push_back(c);
    std::sort(state.begin(), state.end());
    s.target = state;
    p.steps.push_back(s);
  }
  const Outcome o = check(p);
  EXPECT_FALSE(o.ok());
  // Step 12 closes the second cell round the missing middle beam: a dead end.
  EXPECT_NE(o.message.find("step 12"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("leaves by1_0 enclosed"), std::string::npos) << o.message;
}

TEST(Search, WeightedNeverExceedsWTimesTheOptimumAndBoundsIt)
{
  for (auto [w, h] : {std::pair<int, int>{1, 1}, {2, 1}})
  {
    AssemblyModel m(lattice(w, h));
    AssemblyGraph g(m);
    GeometricProxyCost proxy(m);
    for (unsigned seed = 1; seed <= 3; ++seed)
    {
      RandomCost random(g.words(), seed);
      for (EdgeCostModel* costs :
           {static_cast<EdgeCostModel*>(&random), static_cast<EdgeCostModel*>(&proxy)})
      {
        const double best = dijkstra(g, *costs, true);
        for (double weight : {1.0, 1.3, 2.0, 5.0})
        {
          const PlanResult r = plan(g, *costs, GraphKind::EXTENDED, seed, true, weight);
          ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
          EXPECT_TRUE(validatePlan(g, r.plan).ok());
          EXPECT_LE(r.plan.cost, weight * best + 1e-9) << costs->name() << " w " << weight;
          EXPECT_LE(r.stats.cost_bound, best + 1e-9) << costs->name() << " w " << weight;
          EXPECT_GE(r.stats.cost_bound * weight, r.plan.cost - 1e-9)
              << "the bound proves the weight's guarantee";
          EXPECT_DOUBLE_EQ(r.stats.weight, weight);
          if (weight == 1.0)
          {
            EXPECT_NEAR(r.plan.cost, best, 1e-9);
            EXPECT_NEAR(r.stats.cost_bound, best, 1e-9);
          }
        }
      }
    }
  }
}

TEST(Search, AnytimeEndsOptimalWithTheBoundClosed)
{
  AssemblyModel m(lattice(2, 1));
  AssemblyGraph g(m);
  RandomCost costs(g.words(), 7);
  const double best = dijkstra(g, costs, true);
  const PlanResult r = plan(g, costs, GraphKind::EXTENDED, 7, true, 4.0, true);
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_GT(r.stats.runs, 2);
  EXPECT_DOUBLE_EQ(r.stats.weight, 1.0) << "the last run (weight 1) is optimal";
  EXPECT_NEAR(r.plan.cost, best, 1e-9);
  EXPECT_NEAR(r.stats.cost_bound, best, 1e-9);
}

TEST(Search, RejectsABadWeightOrThreadCount)
{
  AssemblyModel m(lattice(1, 1));
  AssemblyGraph g(m);
  GeometricProxyCost costs(m);
  for (double weight : {0.5, 0.999, 101.0, double(NAN), double(INFINITY)})
  {
    AssemblyPlanner p(g, costs);
    SearchOptions o;
    o.weight = weight;
    p.setup(o);
    const PlanResult r = p.solve();
    EXPECT_EQ(r.outcome.code, StatusCode::INVALID_REQUEST) << weight;
    EXPECT_NE(r.outcome.message.find("weight"), std::string::npos);
  }
  for (int threads : {0, -1, 65})
  {
    AssemblyPlanner p(g, costs);
    SearchOptions o;
    o.threads = threads;
    p.setup(o);
    EXPECT_EQ(p.solve().outcome.code, StatusCode::INVALID_REQUEST) << threads;
  }
}
