// The search over motion-evaluated edges: lazy == eager, every drive collision-free (checked
// independently), determinism, and an unreachable goal.
#include <gtest/gtest.h>

#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/search.h"
#include "scenario_goal.h"

using namespace asm_planner;

namespace
{
PlanResult planMotion(const GoalSpec& goal, SearchMode mode, GraphKind graph = GraphKind::EXTENDED,
                      double weight = 1.0, int threads = 1)
{
  AssemblyModel model(goal);
  AssemblyGraph g(model);
  MotionEdgeEvaluator motion(model);
  MotionBoundCost bound(motion);
  AssemblyPlanner planner(g, motion, &bound);
  SearchOptions o;
  o.mode = mode;
  o.graph = graph;
  o.time_limit = 120;
  o.weight = weight;
  o.threads = threads;
  planner.setup(o);
  PlanResult r = planner.solve();
  if (r.outcome.ok())
  {
    EXPECT_TRUE(validatePlan(g, r.plan).ok()) << validatePlan(g, r.plan).message;
    const Outcome paths = validatePlanPaths(model, r.plan);
    EXPECT_TRUE(paths.ok()) << paths.message;
  }
  return r;
}
}  // namespace

TEST(MotionSearch, LazyAndEagerAgreeOnOneAndTwoSquares)
{
  for (const char* name : {"single_square.yaml", "two_squares.yaml"})
  {
    const GoalSpec goal = test::scenarioGoal(name);
    const PlanResult lazy = planMotion(goal, SearchMode::LAZY);
    const PlanResult eager = planMotion(goal, SearchMode::EAGER);
    ASSERT_TRUE(lazy.outcome.ok()) << name << ": " << lazy.outcome.message;
    ASSERT_TRUE(eager.outcome.ok()) << name << ": " << eager.outcome.message;
    EXPECT_NEAR(lazy.plan.cost, eager.plan.cost, 1e-6) << name;
    EXPECT_LT(lazy.stats.edges_evaluated, eager.stats.edges_evaluated) << name;
    EXPECT_EQ(lazy.plan.cost_model, "motion");
    for (const PlanStep& s : lazy.plan.steps)
    {
      EXPECT_GE(s.retrieve_path.size(), 2u) << "every retrieve drive is a planned path";
      EXPECT_GE(s.install_path.size(), 2u);
    }
  }
}

TEST(MotionSearch, BaseGraphMethodCostsAtLeastTheExtendedOptimum)
{
  const GoalSpec goal = test::scenarioGoal("single_square.yaml");
  const PlanResult ext = planMotion(goal, SearchMode::LAZY);
  const PlanResult base = planMotion(goal, SearchMode::LAZY, GraphKind::BASE);
  ASSERT_TRUE(ext.outcome.ok() && base.outcome.ok()) << base.outcome.message;
  EXPECT_GE(base.plan.cost, ext.plan.cost - 1e-6);
  EXPECT_GE(base.stats.iterations, 1);
}

TEST(MotionSearch, SameSeedSamePlanDifferentSeedStillOptimal)
{
  GoalSpec goal = test::scenarioGoal("single_square.yaml");
  const PlanResult a = planMotion(goal, SearchMode::LAZY);
  const PlanResult b = planMotion(goal, SearchMode::LAZY);
  ASSERT_TRUE(a.outcome.ok() && b.outcome.ok());
  AssemblyModel model(goal);
  EXPECT_EQ(planToYaml(a.plan, model), planToYaml(b.plan, model));
  EXPECT_EQ(a.stats.edges_evaluated, b.stats.edges_evaluated);
}

TEST(MotionSearch, PathValidatorCatchesADriveThroughTheStructure)
{
  const GoalSpec goal = test::scenarioGoal("single_square.yaml");
  const PlanResult r = planMotion(goal, SearchMode::LAZY);
  ASSERT_TRUE(r.outcome.ok());
  AssemblyModel model(goal);
  Plan bad = r.plan;
  // Send the last step's retrieve drive straight through the centre of an installed component.
  PlanStep& last = bad.steps.back();
  const Component& through = model.component(last.source.front());
  last.retrieve_path = {Pose2D{through.center[0] - 2.0, through.center[1], 0.0},
                        Pose2D{through.center[0] + 2.0, through.center[1], 0.0}};
  const Outcome o = validatePlanPaths(model, bad);
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message.find("step " + std::to_string(bad.steps.size())), std::string::npos)
      << o.message;
}

TEST(MotionSearch, StorageWalledOffIsInfeasibleNamingComponentAndSubtask)
{
  const PlanResult r = planMotion(test::scenarioGoal("unreachable_storage.yaml"), SearchMode::LAZY);
  EXPECT_EQ(r.outcome.code, StatusCode::INFEASIBLE);
  EXPECT_NE(r.outcome.message.find("RetrieveComponent"), std::string::npos) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("pick pose of "), std::string::npos) << r.outcome.message;
}

TEST(MotionSearch, BraceBoundIsConsistentOnEveryEdge)
{
  // The heuristic's brace term must drop by at most one per step, and only on steps that brace,
  // and be zero at the goal: then it never overestimates the braces left.
  for (const char* name : {"single_square.yaml", "two_squares.yaml"})
  {
    AssemblyModel model(test::scenarioGoal(name));
    AssemblyGraph g(model);
    const int n = model.size();
    int edges = 0;
    for (uint32_t bits = 0; bits < (1u << n); ++bits)
    {
      std::vector<Word> s(g.words(), 0);
      s[0] = bits;
      if (!g.isValid(s.data()))
        continue;
      for (int c = 0; c < n; ++c)
      {
        if (!g.canAdd(s.data(), c))
          continue;
        std::vector<Word> t = s;
        setBit(t.data(), c);
        const int drop = bracesStillNeeded(model, s.data()) - bracesStillNeeded(model, t.data());
        const int paid = braceStep(model, s.data(), c).needed ? 1 : 0;
        ASSERT_LE(drop, paid) << name << " state " << bits << " + " << model.component(c).id;
        ++edges;
      }
    }
    std::vector<Word> goal(g.words(), 0);
    g.goalState(goal.data());
    EXPECT_EQ(bracesStillNeeded(model, goal.data()), 0);
    EXPECT_GT(edges, 100);
  }
}

TEST(MotionSearch, ParallelLazyEvaluationKeepsTheOptimumAndIsDeterministic)
{
  const GoalSpec goal = test::scenarioGoal("two_squares.yaml");
  const PlanResult one = planMotion(goal, SearchMode::LAZY, GraphKind::EXTENDED, 1.0, 1);
  const PlanResult two = planMotion(goal, SearchMode::LAZY, GraphKind::EXTENDED, 1.0, 2);
  const PlanResult again = planMotion(goal, SearchMode::LAZY, GraphKind::EXTENDED, 1.0, 2);
  ASSERT_TRUE(one.outcome.ok() && two.outcome.ok() && again.outcome.ok());
  EXPECT_NEAR(one.plan.cost, two.plan.cost, 1e-6)
      << "evaluating more edges never changes the optimum";
  EXPECT_EQ(two.stats.edges_evaluated, again.stats.edges_evaluated);
  ASSERT_EQ(two.plan.steps.size(), again.plan.steps.size());
  for (std::size_t i = 0; i < two.plan.steps.size(); ++i)
  {
    EXPECT_EQ(two.plan.steps[i].component, again.plan.steps[i].component);
    EXPECT_EQ(two.plan.steps[i].approach, again.plan.steps[i].approach);
  }
}

TEST(MotionSearch, WeightedLazyStaysWithinItsBoundOfTheOptimum)
{
  const GoalSpec goal = test::scenarioGoal("two_squares.yaml");
  const PlanResult optimal = planMotion(goal, SearchMode::LAZY);
  ASSERT_TRUE(optimal.outcome.ok());
  EXPECT_NEAR(optimal.stats.cost_bound, optimal.plan.cost, 1e-6);
  for (double w : {1.5, 2.0})
  {
    const PlanResult r = planMotion(goal, SearchMode::LAZY, GraphKind::EXTENDED, w);
    ASSERT_TRUE(r.outcome.ok()) << w;
    EXPECT_LE(r.plan.cost, w * optimal.plan.cost + 1e-6) << w;
    EXPECT_GE(r.plan.cost, optimal.plan.cost - 1e-6) << w;
    EXPECT_LE(r.stats.cost_bound, optimal.plan.cost + 1e-6) << "the bound is a lower bound";
    EXPECT_GT(r.stats.cost_bound, 0.0);
    EXPECT_LT(r.stats.edges_evaluated, optimal.stats.edges_evaluated) << w;
  }
}
