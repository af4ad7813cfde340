// The pieces that let the search scale: the assignment solver and its warm start, and weighted
// search on lattices past the exact-assignment limit (their guarantees, not their speed: speed
// is benchmark_scale's).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "asm_planner/assignment.h"
#include "asm_planner/lattice.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/search.h"
#include "lattice_goal.h"

using namespace asm_planner;

namespace
{
double bruteForce(const std::vector<double>& cost, int n)
{
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do
  {
    double total = 0.0;
    for (int i = 0; i < n; ++i)
      total += cost[static_cast<std::size_t>(i) * n + perm[i]];
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

std::vector<double> randomMatrix(std::mt19937& gen, int n)
{
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<double> cost(static_cast<std::size_t>(n) * n);
  for (double& c : cost)
    c = u(gen);
  return cost;
}

GoalSpec lattice(int w, int h)
{
  return test::latticeGoal(w, h);
}
}  // namespace

TEST(Assignment, MatchesBruteForce)
{
  std::mt19937 gen(3);
  for (int n = 1; n <= 7; ++n)
    for (int rep = 0; rep < 20; ++rep)
    {
      const std::vector<double> cost = randomMatrix(gen, n);
      EXPECT_NEAR(minCostAssignment(cost, n), bruteForce(cost, n), 1e-9) << n;
    }
}

TEST(Assignment, WarmStartAfterDroppingARowAndAColumnEqualsAFreshSolve)
{
  // The heuristic's step: solve n x n, drop row r and column c, give column 0 new costs, keep the
  // rest of the optimal dual (column 0's potential lowered to stay feasible) and re-match.
  std::mt19937 gen(11);
  for (int rep = 0; rep < 200; ++rep)
  {
    const int n = 2 + rep % 9;
    const std::vector<double> cost = randomMatrix(gen, n);
    AssignmentDuals d;
    d.reset(n);
    const double full = completeAssignment(cost, n, d);
    EXPECT_NEAR(full, d.value(), 1e-9) << "optimal dual value equals the optimum";
    const int r = static_cast<int>(gen() % n), c = 1 + static_cast<int>(gen() % (n - 1));
    const int m = n - 1;
    std::vector<double> sub(static_cast<std::size_t>(m) * m);
    AssignmentDuals w;
    w.reset(m);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    for (int i = 0, si = 0; i < n; ++i)
    {
      if (i == r)
        continue;
      w.u[si + 1] = d.u[i + 1];
      for (int j = 0, sj = 0; j < n; ++j)
      {
        if (j == c)
          continue;
        sub[static_cast<std::size_t>(si) * m + sj] = sj == 0 ? u(gen) : cost[i * n + j];
        ++sj;
      }
      ++si;
    }
    auto new_row = [&](int i) { return i - 1 > r ? i - 1 : i; };
    for (int j = 2, sj = 2; j <= n; ++j)
    {
      if (j == c + 1)
        continue;
      w.v[sj] = d.v[j];
      if (d.p[j] != r + 1)
        w.p[sj] = new_row(d.p[j]);
      ++sj;
    }
    double v0 = 1e300;
    for (int i = 1; i <= m; ++i)
      v0 = std::min(v0, sub[static_cast<std::size_t>(i - 1) * m] - w.u[i]);
    w.v[1] = v0;
    const double bound = w.value();
    const double fresh = minCostAssignment(sub, m);
    EXPECT_LE(bound, fresh + 1e-9) << "the kept dual bounds the smaller problem";
    EXPECT_NEAR(completeAssignment(sub, m, w), fresh, 1e-9) << "rep " << rep;
  }
}

TEST(Scale, WeightedSearchPastTheExactAssignmentLimitKeepsItsGuarantees)
{
  // 4 x 4 (65 components) and 6 x 6 (133): the heuristic comes from the parent's dual there.
  for (int size : {4, 6})
  {
    AssemblyModel model(lattice(size, size));
    AssemblyGraph graph(model);
    GeometricProxyCost costs(model);
    for (double weight : {1.1, 1.5, 3.0})
    {
      AssemblyPlanner planner(graph, costs);
      SearchOptions o;
      o.weight = weight;
      o.time_limit = 120;
      planner.setup(o);
      const PlanResult r = planner.solve();
      ASSERT_TRUE(r.outcome.ok()) << size << " w " << weight << ": " << r.outcome.message;
      EXPECT_EQ(static_cast<int>(r.plan.steps.size()), model.size());
      const Outcome valid = validatePlan(graph, r.plan);
      EXPECT_TRUE(valid.ok()) << valid.message;
      std::vector<Word> empty(graph.words(), 0);
      const double root_h = planner.heuristic(empty.data(), START_POSITION);
      EXPECT_LE(r.stats.cost_bound, r.plan.cost + 1e-6);
      EXPECT_GE(r.stats.cost_bound, root_h - 1e-6) << "nothing open is below the root's bound";
      EXPECT_LE(r.plan.cost, weight * r.stats.cost_bound + 1e-6)
          << "weighted A*: the goal's g is at most w times every open g + h";
    }
  }
}

/// 4 x 4 with proxy costs: the optimal search (weight 1) does not finish in a minute (ties
/// between equally good orders), so with a 2 s limit it times out; `o` is that search.
class OptimalSearchOutOfTime : public ::testing::Test
{
 protected:
  OptimalSearchOutOfTime() : model(lattice(4, 4)), graph(model), costs(model)
  {
    o.weight = 1.0;
    o.time_limit = 2.0;
  }
  /// A new planner's answer with `options`.
  PlanResult solveWith(const SearchOptions& options)
  {
    AssemblyPlanner planner(graph, costs);
    planner.setup(options);
    return planner.solve();
  }

  AssemblyModel model;
  AssemblyGraph graph;
  GeometricProxyCost costs;
  SearchOptions o;
};

TEST_F(OptimalSearchOutOfTime, EscalationAnswers)
{
  // Escalation stops it after half the time limit and answers with weight 2, within 2x its
  // proven bound.
  EXPECT_EQ(solveWith(o).outcome.code, StatusCode::TIMEOUT);
  o.escalate_after = 0.5;
  const PlanResult r = solveWith(o);
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_EQ(r.stats.runs, 2);
  EXPECT_EQ(r.stats.weight, 2.0);
  EXPECT_NE(r.outcome.message.find("escalated"), std::string::npos) << r.outcome.message;
  EXPECT_TRUE(validatePlan(graph, r.plan).ok());
  EXPECT_GT(r.stats.cost_bound, 0.0);
  EXPECT_LE(r.plan.cost, 2.0 * r.stats.cost_bound + 1e-6);

  // Bad values are refused, as is escalation together with anytime.
  for (double bad : {-0.1, 1.0, 2.0})
  {
    SearchOptions b = o;
    b.escalate_after = bad;
    EXPECT_EQ(solveWith(b).outcome.code, StatusCode::INVALID_REQUEST) << bad;
  }
  SearchOptions both = o;
  both.anytime = true;
  EXPECT_EQ(solveWith(both).outcome.code, StatusCode::INVALID_REQUEST);
}

TEST_F(OptimalSearchOutOfTime, BaseFallbackAnswers)
{
  // With the fallback the extended search stops after half the time limit and the base-graph
  // method answers with a valid plan whose ratio to the extended search's proven bound is
  // reported as its weight.
  o.base_fallback_after = 0.5;
  const PlanResult r = solveWith(o);
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("base-graph fallback"), std::string::npos) << r.outcome.message;
  EXPECT_EQ(r.plan.graph, "base");
  EXPECT_EQ(static_cast<int>(r.plan.steps.size()), model.size());
  EXPECT_TRUE(validatePlan(graph, r.plan).ok());
  EXPECT_GE(r.stats.iterations, 1);
  ASSERT_GT(r.stats.cost_bound, 0.0);
  EXPECT_LE(r.stats.cost_bound, r.plan.cost + 1e-6);
  EXPECT_NEAR(r.stats.weight * r.stats.cost_bound, r.plan.cost, 1e-6 * r.plan.cost);
  EXPECT_LE(r.stats.seconds, o.time_limit + 1.0);

  // A search that answers in time never falls back; bad fractions are refused.
  SearchOptions quick = o;
  quick.weight = 1.5;
  const PlanResult q = solveWith(quick);
  ASSERT_TRUE(q.outcome.ok()) << q.outcome.message;
  EXPECT_EQ(q.plan.graph, "extended");
  for (double bad : {-0.1, 1.0})
  {
    SearchOptions b = o;
    b.base_fallback_after = bad;
    EXPECT_EQ(solveWith(b).outcome.code, StatusCode::INVALID_REQUEST) << bad;
  }
}

/// More than ten times the edge evaluations the weight-2 search of the 4 x 4 lattice needs
/// (1,166), a fifth of what the optimal one makes in 2 s without an answer.
constexpr uint64_t BUDGET = 20000;

TEST_F(OptimalSearchOutOfTime, AnEvaluationBudgetGivesTheSameAnswerEverywhere)
{
  // The time limit is out of reach: the budget alone stops the search, after the same work each
  // time (a wall-clock limit stops it wherever the machine has got to).
  o.time_limit = 600.0;
  o.max_evaluations = BUDGET;
  PlanResult first;
  for (int rep = 0; rep < 2; ++rep)
  {
    const PlanResult r = solveWith(o);
    ASSERT_EQ(r.outcome.code, StatusCode::TIMEOUT) << r.outcome.message;
    EXPECT_NE(r.outcome.message.find("budget of " + std::to_string(BUDGET) + " edge evaluations"),
              std::string::npos)
        << r.outcome.message;
    // Checked before every pop: at most one expansion's edges past the budget.
    EXPECT_GE(r.stats.edges_evaluated, BUDGET);
    EXPECT_LT(r.stats.edges_evaluated, BUDGET + model.size() * model.approachCount());
    EXPECT_LT(r.stats.seconds, 60.0);
    if (rep == 0)
      first = r;
    else
    {
      EXPECT_EQ(r.stats.expansions, first.stats.expansions);
      EXPECT_EQ(r.stats.edges_evaluated, first.stats.edges_evaluated);
      EXPECT_EQ(r.stats.cost_bound, first.stats.cost_bound);
    }
  }

  // Escalation takes its fraction of the budget: the first run stops after half of it, and the
  // weight-2 run answers within the rest, the same plan each time.
  o.escalate_after = 0.5;
  Plan plan;
  for (int rep = 0; rep < 2; ++rep)
  {
    const PlanResult r = solveWith(o);
    ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
    EXPECT_EQ(r.stats.runs, 2);
    EXPECT_EQ(r.stats.weight, 2.0);
    EXPECT_LE(r.stats.edges_evaluated, BUDGET);
    EXPECT_TRUE(validatePlan(graph, r.plan).ok());
    if (rep == 0)
      plan = r.plan;
    else
    {
      ASSERT_EQ(r.plan.steps.size(), plan.steps.size());
      for (std::size_t i = 0; i < plan.steps.size(); ++i)
        EXPECT_EQ(r.plan.steps[i].component, plan.steps[i].component) << i;
    }
  }
  // A budget too small for the weight-2 run's half: TIMEOUT, even with all the time there is.
  o.max_evaluations = BUDGET / 100;
  EXPECT_EQ(solveWith(o).outcome.code, StatusCode::TIMEOUT);
}
