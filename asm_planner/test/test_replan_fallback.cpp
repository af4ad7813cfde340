// Re-plan fallbacks (RecoveryPlanner::addReplanFallback): a re-plan that finds no plan is made
// again on the next evaluator, and only then, within what is left of the request's time limit.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/recovery.h"
#include "scenario_goal.h"

using namespace asm_planner;

namespace
{
/// The proxy, counting its work; with `feasible` false every edge is impassable (an evaluator
/// whose drive planner finds nothing).
class CountingCost : public GeometricProxyCost
{
 public:
  CountingCost(const AssemblyModel& model, bool feasible, double seconds_each = 0.0)
      : GeometricProxyCost(model), feasible_(feasible), seconds_each_(seconds_each)
  {
  }
  EdgeCost evaluate(const EdgeQuery& query) override
  {
    ++evaluations;
    if (seconds_each_ > 0.0)
      std::this_thread::sleep_for(std::chrono::duration<double>(seconds_each_));
    EdgeCost c = GeometricProxyCost::evaluate(query);
    if (!feasible_)
    {
      c.feasible = false;
      c.failed_subtask = "RetrieveComponent";
      c.reason = "RetrieveComponent: no drive found";
    }
    return c;
  }
  std::size_t addObstacle(const ObstacleSpec& obstacle) override
  {
    obstacles.push_back(obstacle);
    return 0;
  }
  std::string name() const override { return "proxy"; }
  int evaluations = 0;
  std::vector<ObstacleSpec> obstacles;

 private:
  bool feasible_;
  double seconds_each_;
};

struct Fixture
{
  Fixture() : goal(test::scenarioGoal("single_square.yaml")), model(goal), graph(model) {}
  /// From the state after two installs, a box observed in a corner of the room.
  ReplanRequest request() const
  {
    AssemblyPlanner planner(graph, proxy_for_plan, nullptr);
    SearchOptions o;
    planner.setup(o);
    const PlanResult r = planner.solve();
    EXPECT_TRUE(r.outcome.ok()) << r.outcome.message;
    ReplanRequest req;
    req.installed = r.plan.steps.at(2).source;
    const auto& lo = goal.environment.bounds.min;
    req.obstacles = {ObstacleSpec{"box", {{lo[0] + 0.5, lo[1] + 0.5}}, {{0.2, 0.2}}, 0.0, 1.0}};
    return req;
  }
  GoalSpec goal;
  AssemblyModel model;
  AssemblyGraph graph;
  mutable GeometricProxyCost proxy_for_plan{model};
  SearchOptions options;
};
}  // namespace

TEST(ReplanFallback, NoPlanOnTheFirstEvaluatorIsPlannedOnTheFallback)
{
  Fixture f;
  CountingCost blocked(f.model, false), fallback(f.model, true);
  RecoveryPlanner recovery(f.graph, blocked, nullptr, f.options);
  const ReplanRequest req = f.request();

  // Without a fallback: INFEASIBLE, as the evaluator finds no drive.
  const ReplanResult alone = recovery.replan(req);
  ASSERT_EQ(alone.outcome.code, StatusCode::INFEASIBLE) << alone.outcome.message;
  EXPECT_EQ(fallback.evaluations, 0);

  recovery.addReplanFallback(ReplanFallback{&fallback, nullptr, 0.0, 0, "with the test fallback"});
  const int blocked_before = blocked.evaluations;
  const ReplanResult r = recovery.replan(req);
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  EXPECT_GT(blocked.evaluations, blocked_before) << "the first evaluator was not tried first";
  EXPECT_GT(fallback.evaluations, 0);
  EXPECT_NE(r.outcome.message.find("with the test fallback"), std::string::npos)
      << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("without it INFEASIBLE"), std::string::npos)
      << r.outcome.message;
  EXPECT_TRUE(validatePlan(f.graph, r.plan).ok());
  EXPECT_EQ(r.plan.steps.front().source, req.installed);
  // The request's obstacle reached both evaluators.
  ASSERT_EQ(fallback.obstacles.size(), 1u);
  EXPECT_EQ(fallback.obstacles[0].id, "box");
  EXPECT_EQ(blocked.obstacles.size(), 2u);  // once per re-plan
}

TEST(ReplanFallback, APlanFoundFirstOrARefusedRequestNeverReachesTheFallback)
{
  Fixture f;
  CountingCost first(f.model, true), fallback(f.model, true);
  RecoveryPlanner recovery(f.graph, first, nullptr, f.options);
  recovery.addReplanFallback(ReplanFallback{&fallback, nullptr, 0.0, 0, "with the test fallback"});
  ReplanRequest req = f.request();
  const ReplanResult r = recovery.replan(req);
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_EQ(r.outcome.message.find("fallback"), std::string::npos) << r.outcome.message;
  EXPECT_EQ(fallback.evaluations, 0);

  req.installed.push_back(req.installed.front());  // repeated: INVALID_REQUEST
  const ReplanResult bad = recovery.replan(req);
  EXPECT_EQ(bad.outcome.code, StatusCode::INVALID_REQUEST) << bad.outcome.message;
  EXPECT_EQ(bad.outcome.message.find("fallback"), std::string::npos) << bad.outcome.message;
  EXPECT_EQ(fallback.evaluations, 0);
  EXPECT_TRUE(fallback.obstacles.empty());
}

TEST(ReplanFallback, BothWithoutAPlanKeepTheFirstOutcomeAndSayWhatTheFallbackFound)
{
  Fixture f;
  CountingCost first(f.model, false), fallback(f.model, false);
  RecoveryPlanner recovery(f.graph, first, nullptr, f.options);
  recovery.addReplanFallback(ReplanFallback{&fallback, nullptr, 0.0, 0, "with the test fallback"});
  const ReplanResult r = recovery.replan(f.request());
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("; then with the test fallback: INFEASIBLE: "),
            std::string::npos)
      << r.outcome.message;
  EXPECT_GT(fallback.evaluations, 0);
  EXPECT_TRUE(r.plan.steps.empty());
}

TEST(ReplanFallback, FallbacksAreTriedInTurnUntilOneFindsAPlan)
{
  Fixture f;
  CountingCost first(f.model, false), second(f.model, false), third(f.model, true),
      unused(f.model, true);
  RecoveryPlanner recovery(f.graph, first, nullptr, f.options);
  recovery.addReplanFallback(ReplanFallback{&second, nullptr, 0.0, 0, "with the second"});
  recovery.addReplanFallback(ReplanFallback{&third, nullptr, 0.0, 0, "with the third"});
  recovery.addReplanFallback(ReplanFallback{&unused, nullptr, 0.0, 0, "with the unused"});
  const ReplanResult r = recovery.replan(f.request());
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  EXPECT_GT(first.evaluations, 0);
  EXPECT_GT(second.evaluations, 0);
  EXPECT_GT(third.evaluations, 0);
  EXPECT_EQ(unused.evaluations, 0) << "a fallback after the one that found a plan was tried";
  // The plan says which fallback found it and what the tries before it found.
  const std::string& m = r.outcome.message;
  const std::size_t by = m.find("(with the third; without it INFEASIBLE: ");
  ASSERT_NE(by, std::string::npos) << m;
  EXPECT_NE(m.find("; then with the second: INFEASIBLE: ", by), std::string::npos) << m;
  EXPECT_EQ(m.find("with the unused"), std::string::npos) << m;
  EXPECT_TRUE(validatePlan(f.graph, r.plan).ok());
  EXPECT_EQ(second.obstacles.size(), 1u);
  EXPECT_EQ(third.obstacles.size(), 1u);
  EXPECT_TRUE(unused.obstacles.empty());
}

TEST(ReplanFallback, TheRequestsTimeLimitBoundsTheFallbacksToo)
{
  Fixture f;
  // Every evaluation of the first takes longer than the whole time limit: its search stops
  // after one, and nothing is left for the fallback.
  SearchOptions o = f.options;
  o.time_limit = 0.05;
  CountingCost slow(f.model, false, 0.1), fallback(f.model, true);
  RecoveryPlanner recovery(f.graph, slow, nullptr, o);
  recovery.addReplanFallback(ReplanFallback{&fallback, nullptr, 0.0, 0, "with the test fallback"});
  const ReplanResult r = recovery.replan(f.request());
  EXPECT_TRUE(r.outcome.code == StatusCode::TIMEOUT || r.outcome.code == StatusCode::INFEASIBLE)
      << r.outcome.message;
  EXPECT_GE(r.stats.seconds, o.time_limit);
  EXPECT_EQ(fallback.evaluations, 0);
  EXPECT_NE(r.outcome.message.find("; then with the test fallback: not tried, the time limit is "
                                   "spent"),
            std::string::npos)
      << r.outcome.message;
  EXPECT_TRUE(r.plan.steps.empty());
}

TEST(ReplanFallback, AFallbackKeepsToItsOwnEvaluationBudget)
{
  Fixture f;
  CountingCost blocked(f.model, false), budgeted(f.model, true);
  RecoveryPlanner recovery(f.graph, blocked, nullptr, f.options);  // no budget of its own
  recovery.addReplanFallback(ReplanFallback{&budgeted, nullptr, 0.0, 3, "with the budgeted"});
  const ReplanResult r = recovery.replan(f.request());
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  const std::size_t then = r.outcome.message.find("; then with the budgeted: TIMEOUT: ");
  ASSERT_NE(then, std::string::npos) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("budget of 3 edge evaluations", then), std::string::npos)
      << r.outcome.message;

  // The same fallback without a budget of its own finds the plan.
  CountingCost unbudgeted(f.model, true);
  RecoveryPlanner again(f.graph, blocked, nullptr, f.options);
  again.addReplanFallback(ReplanFallback{&unbudgeted, nullptr, 0.0, 0, "with the unbudgeted"});
  const ReplanResult found = again.replan(f.request());
  ASSERT_EQ(found.outcome.code, StatusCode::SUCCESS) << found.outcome.message;
  EXPECT_GT(unbudgeted.evaluations, budgeted.evaluations);
}

TEST(ReplanFallback, TheLatticeAnywhereLeavesOutTheDrivesTightAgainstTheStructure)
{
  // planner_node's and the replan tool's fallback evaluators: the lattice past observed
  // obstacles keeps the main evaluator's drives tight against the structure where no drive
  // keeps the margin; the lattice anywhere, whose own drives keep it, does not.
  Fixture f;
  MotionCostOptions base = motionCostOptions(f.goal);
  base.drive.drive_margin = true;
  const LatticeFallback near(f.model, base, 600000, false);
  const LatticeFallback anywhere(f.model, base, 600000, true);
  EXPECT_TRUE(near.costs->options().drive.lattice_observed_only);
  EXPECT_TRUE(near.costs->options().drive.tight_against_structure);
  EXPECT_FALSE(anywhere.costs->options().drive.lattice_observed_only);
  EXPECT_FALSE(anywhere.costs->options().drive.tight_against_structure);
  EXPECT_EQ(anywhere.costs->options().drive.lattice_states, 600000u);
}
