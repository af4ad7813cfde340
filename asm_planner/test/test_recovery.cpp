// Repair and re-plan: typed outcomes, end states kept, impassable edges avoided, setup tasks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "asm_planner/drive_planner.h"
#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/motion_world.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/recovery.h"
#include "asm_planner/state_table.h"
#include "motion_test_util.h"
#include "scenario_goal.h"

using namespace asm_planner;

namespace
{
/// A planner session over one goal with the motion evaluator (proxy as optimistic model).
struct Fixture
{
  explicit Fixture(const std::string& name)
      : goal(test::scenarioGoal(name)), model(goal), graph(model), proxy(model), motion(model)
  {
    options.mode = SearchMode::LAZY;
    AssemblyPlanner planner(graph, motion, &proxy);
    planner.setup(options);
    result = planner.solve();
  }
  GoalSpec goal;
  AssemblyModel model;
  AssemblyGraph graph;
  GeometricProxyCost proxy;
  MotionEdgeEvaluator motion;
  SearchOptions options;
  PlanResult result;
};

bool pathTouches(const std::vector<Pose2D>& path, const ObstacleSpec& o, double margin)
{
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    for (int t = 0; t <= 50; ++t)
    {
      const double x = path[i].x + (path[i + 1].x - path[i].x) * t / 50.0;
      const double y = path[i].y + (path[i + 1].y - path[i].y) * t / 50.0;
      if (std::abs(x - o.center[0]) < o.size[0] / 2 + margin &&
          std::abs(y - o.center[1]) < o.size[1] / 2 + margin)
        return true;
    }
  return false;
}

/// Re-plan of `f`'s plan from the state before its step 3, the robot at its start pose, with
/// one observed obstacle (a box `size` at `center`).
ReplanResult replanWithObstacle(Fixture& f, const std::string& id, std::array<double, 2> center,
                                std::array<double, 2> size)
{
  ReplanRequest req;
  req.installed = f.result.plan.steps[2].source;
  ObstacleSpec o;
  o.id = id;
  o.center = center;
  o.size = size;
  req.obstacles = {o};
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  return recovery.replan(req);
}
}  // namespace

TEST(Repair, ObstacleOnTheRetrievePathGivesAPathAroundIt)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok()) << f.result.outcome.message;
  const Plan& plan = f.result.plan;
  // A point on some step's retrieve drive far from every pose a robot must stand at (so that
  // the box blocks only that drive): the repair must find a way around it.
  int k = -1;
  ObstacleSpec o;
  o.id = "observed";
  o.size = {{0.4, 0.4}};
  for (std::size_t i = 0; i < plan.steps.size() && k < 0; ++i)
  {
    const std::vector<Pose2D>& path = plan.steps[i].retrieve_path;
    for (std::size_t j = 0; j + 1 < path.size() && k < 0; ++j)
      for (int t = 1; t < 10 && k < 0; ++t)
      {
        const double x = path[j].x + (path[j + 1].x - path[j].x) * t / 10.0;
        const double y = path[j].y + (path[j + 1].y - path[j].y) * t / 10.0;
        bool clear = true;
        for (const Component& c : f.model.components())
        {
          clear = clear && std::hypot(c.pick.x - x, c.pick.y - y) > 1.0 &&
                  std::hypot(c.center[0] - x, c.center[1] - y) > 1.0;
          for (const Pose2D& a : c.approaches)
            clear = clear && std::hypot(a.x - x, a.y - y) > 1.0;
        }
        clear = clear && std::hypot(path.front().x - x, path.front().y - y) > 1.0;
        if (clear)
        {
          k = static_cast<int>(i);
          o.center = {{x, y}};
        }
      }
  }
  ASSERT_GE(k, 0) << "no drive passes through open floor";
  const PlanStep& step = plan.steps[k];
  ASSERT_TRUE(pathTouches(step.retrieve_path, o, 0.0));
  FailureReport failure;
  failure.step = k;
  failure.subtask = "RetrieveComponent";
  failure.behaviour = "Goto";
  failure.failure = "BLOCKED";
  failure.has_robot_pose = true;
  failure.robot_pose = step.robot_from;
  failure.obstacles = {o};
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  const RepairResult r = recovery.repair(plan, failure);
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  const PlanStep& fixed = r.plan.steps[k];
  EXPECT_EQ(fixed.component, step.component);
  EXPECT_EQ(fixed.target, step.target) << "same end state";
  EXPECT_FALSE(pathTouches(fixed.retrieve_path, o, 0.3))
      << "the new path keeps the robot off the box";
  EXPECT_TRUE(validatePlan(f.graph, r.plan).ok());
  EXPECT_GT(r.stats.edges_reused + r.stats.edges_evaluated, 0u);
}

TEST(Repair, TypedRefusals)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok());
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  FailureReport failure;
  failure.step = 99;
  EXPECT_EQ(recovery.repair(f.result.plan, failure).outcome.code, StatusCode::INVALID_REQUEST);
  failure.step = 2;
  failure.subtask = "Dance";
  EXPECT_EQ(recovery.repair(f.result.plan, failure).outcome.code, StatusCode::INVALID_REQUEST);
  failure.subtask = "InstallComponent";
  failure.behaviour = "Manipulate";
  failure.progress = 0.8;
  const RepairResult late = recovery.repair(f.result.plan, failure);
  EXPECT_EQ(late.outcome.code, StatusCode::NO_REPAIR);
  EXPECT_NE(late.outcome.message.find("progressed too far"), std::string::npos);
  failure.subtask = "BraceStructure";
  failure.progress = 0.0;
  EXPECT_EQ(recovery.repair(f.result.plan, failure).outcome.code, StatusCode::NO_REPAIR);
  failure.subtask = "RetrieveComponent";
  failure.progress = 1.5;
  EXPECT_EQ(recovery.repair(f.result.plan, failure).outcome.code, StatusCode::INVALID_REQUEST);
}

TEST(Replan, AvoidsTheImpassableEdgeAndStartsWithSetupTasks)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok());
  const Plan& plan = f.result.plan;
  const int k = 3;
  const PlanStep& failed = plan.steps[k];
  ReplanRequest req;
  req.installed = failed.source;
  req.has_robot_pose = true;
  req.robot_pose = f.model.component(failed.component).pick;
  req.carried = failed.component;
  req.braced = failed.brace.needed ? failed.brace.component : plan.steps[k - 1].component;
  req.impassable.push_back(ImpassableEdge{failed.source, failed.component, -1});
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  const ReplanResult r = recovery.replan(req);
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  ASSERT_EQ(r.plan.setup.size(), 2u);
  EXPECT_EQ(r.plan.setup[0].type, "ReturnComponent");
  EXPECT_EQ(r.plan.setup[0].component, failed.component);
  EXPECT_EQ(r.plan.setup[1].type, "ReleaseBrace");
  EXPECT_EQ(r.plan.initial, failed.source);
  ASSERT_FALSE(r.plan.steps.empty());
  EXPECT_NE(r.plan.steps[0].component, failed.component) << "the failed edge is impassable";
  EXPECT_TRUE(validatePlan(f.graph, r.plan).ok());
  EXPECT_EQ(r.plan.steps.size(), plan.steps.size() - k);
  EXPECT_GT(r.stats.edges_reused, 0u) << "the re-plan reuses the planning's evaluations";
}

TEST(Replan, RejectsBadStates)
{
  Fixture f("single_square.yaml");
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  ReplanRequest req;
  req.installed = {f.model.indexOf("n0_0"), f.model.indexOf("n1_1")};
  EXPECT_EQ(recovery.replan(req).outcome.code, StatusCode::INVALID_REQUEST) << "disconnected";
  req.installed = {f.model.indexOf("n0_0")};
  req.carried = f.model.indexOf("n0_0");
  const ReplanResult r = recovery.replan(req);
  EXPECT_EQ(r.outcome.code, StatusCode::INVALID_REQUEST);
  EXPECT_NE(r.outcome.message.find("already installed"), std::string::npos);
  req.carried = 1000;
  EXPECT_EQ(recovery.replan(req).outcome.code, StatusCode::INVALID_REQUEST);
}

TEST(Replan, ASlotWalledOffByAnObservedObstacleIsInfeasibleAtOnce)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok()) << f.result.outcome.message;
  // Across the storage strip from wall to wall, 3 m from the south wall: the slots south of it
  // (n0_0 first) are cut off from the robot standing north of it. No search could install
  // them; the re-plan says so without evaluating an edge.
  const ReplanResult r = replanWithObstacle(f, "fallen_shelf", {{3.15, 3.0}}, {{6.3, 0.2}});
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("no plan can install"), std::string::npos) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("cannot be reached"), std::string::npos) << r.outcome.message;
  EXPECT_EQ(r.search.expansions, 0u);
}

TEST(Replan, AnObservedObstacleWhereAComponentGoesIsInfeasibleAtOnce)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok()) << f.result.outcome.message;
  const int beam = f.model.indexOf("bx0_1");
  const std::vector<int>& before = f.result.plan.steps[2].source;
  ASSERT_FALSE(std::binary_search(before.begin(), before.end(), beam));
  const auto& at = f.model.component(beam).center;
  const ReplanResult r = replanWithObstacle(f, "crate", {{at[0], at[1]}}, {{0.3, 0.3}});
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("no plan can install bx0_1: where it is installed it collides "
                                   "with observed obstacle crate"),
            std::string::npos)
      << r.outcome.message;
  EXPECT_EQ(r.search.expansions, 0u);
}

TEST(Replan, AnObservedObstacleOnAPickPoseIsInfeasibleAtOnce)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok()) << f.result.outcome.message;
  // A box 0.45 m behind n0_0's pick pose, in the base's footprint (0.5 m from its centre to its
  // back) but out of its inscribed disc: the corridor check passes, the exact pick pose check
  // of the proof does not (a campaign run stopped on such a box after a 120 s search).
  const int node = f.model.indexOf("n0_0");
  const Pose2D& pick = f.model.component(node).pick;
  ASSERT_NEAR(pick.yaw, 0.0, 1e-6);
  const ReplanResult r = replanWithObstacle(f, "crate", {{pick.x - 0.6, pick.y}}, {{0.3, 0.3}});
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("no plan can install n0_0: the robot at its pick pose"),
            std::string::npos)
      << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("observed obstacle crate"), std::string::npos)
      << r.outcome.message;
  EXPECT_EQ(r.search.expansions, 0u);
}

TEST(Replan, NoPlanStillGivesTheSetupToASafeState)
{
  // The crate where bx0_1 goes: no plan. The robot holds another component at its approach pose
  // and the crane braces a node: the answer still says how to put the component back in its
  // slot and release the brace (what the executive does before it asks the operator).
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok()) << f.result.outcome.message;
  const int beam = f.model.indexOf("bx0_1");
  const PlanStep& step = f.result.plan.steps[2];
  const int held = step.component != beam ? step.component : f.result.plan.steps[3].component;
  ReplanRequest req;
  req.installed = step.source;
  req.carried = held;
  req.braced = req.installed.front();
  req.has_robot_pose = true;
  req.robot_pose = f.model.component(held).approaches[0];
  const auto& at = f.model.component(beam).center;
  req.obstacles = {ObstacleSpec{"crate", {{at[0], at[1]}}, {{0.3, 0.3}}, 0.0, 1.0}};
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  const ReplanResult r = recovery.replan(req);
  ASSERT_EQ(r.outcome.code, StatusCode::INFEASIBLE) << r.outcome.message;
  EXPECT_TRUE(r.plan.steps.empty());
  ASSERT_EQ(r.safe_setup.size(), 2u);
  EXPECT_EQ(r.safe_setup[0].type, "ReturnComponent");
  EXPECT_EQ(r.safe_setup[0].component, held);
  ASSERT_GE(r.safe_setup[0].path.size(), 2u);
  EXPECT_NEAR(r.safe_setup[0].path.front().x, req.robot_pose.x, 1e-9);
  EXPECT_NEAR(distance(r.safe_setup[0].path.back(), f.model.component(held).pick), 0.0, 1e-6);
  EXPECT_EQ(r.safe_setup[1].type, "ReleaseBrace");
  EXPECT_EQ(r.safe_setup[1].component, req.braced);

  // Setup only (no re-plan left): the same two tasks, SUCCESS, no search, no steps, although
  // no plan exists.
  ReplanRequest setup_only = req;
  setup_only.setup_only = true;
  const ReplanResult s = recovery.replan(setup_only);
  ASSERT_EQ(s.outcome.code, StatusCode::SUCCESS) << s.outcome.message;
  EXPECT_TRUE(s.plan.steps.empty());
  EXPECT_EQ(s.search.expansions, 0u);
  ASSERT_EQ(s.safe_setup.size(), 2u);
  EXPECT_EQ(s.safe_setup[0].type, "ReturnComponent");
  EXPECT_EQ(s.safe_setup[0].path.size(), r.safe_setup[0].path.size());
  EXPECT_EQ(s.safe_setup[1].type, "ReleaseBrace");
  ASSERT_EQ(s.plan.setup.size(), 2u);
  EXPECT_NEAR(s.plan.cost, s.safe_setup[0].cost + s.safe_setup[1].cost, 1e-9);

  // Nothing held, nothing braced: nothing to make safe.
  req.carried = req.braced = -1;
  req.has_robot_pose = false;
  const ReplanResult bare = recovery.replan(req);
  ASSERT_EQ(bare.outcome.code, StatusCode::INFEASIBLE) << bare.outcome.message;
  EXPECT_TRUE(bare.safe_setup.empty());
}

TEST(Replan, AnObservedObstacleThatLeavesEverySlotReachableIsPlannedRound)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok()) << f.result.outcome.message;
  // The same shelf, but only across the empty floor west of the western column.
  const ReplanResult r = replanWithObstacle(f, "fallen_shelf", {{0.9, 3.0}}, {{1.6, 0.2}});
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  EXPECT_TRUE(validatePlan(f.graph, r.plan).ok());
}

TEST(Replan, ARepositionBeforeTheFirstBraceBracesFirst)
{
  // Everything of the single square but a beam of the cell: the re-plan's one step closes the
  // cell (a reposition), and no beam hangs (no brace by the rule). The setup released the
  // brace, so the crane holds nothing to move: the step braces an end node of the beam first.
  Fixture f("single_square.yaml");
  const int beam = f.model.indexOf("bx0_1");
  ReplanRequest req;
  for (int c = 0; c < f.model.size(); ++c)
    if (c != beam)
      req.installed.push_back(c);
  req.braced = f.model.indexOf("by0_0");
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  const ReplanResult r = recovery.replan(req);
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  ASSERT_EQ(r.plan.setup.size(), 1u);
  EXPECT_EQ(r.plan.setup[0].type, "ReleaseBrace");
  ASSERT_EQ(r.plan.steps.size(), 1u);
  const PlanStep& step = r.plan.steps[0];
  ASSERT_TRUE(step.reposition.needed);
  ASSERT_TRUE(step.brace.needed);
  const std::vector<int>& ends = f.model.neighbours(beam);
  EXPECT_NE(std::find(ends.begin(), ends.end(), step.brace.component), ends.end());
  EXPECT_TRUE(std::binary_search(step.source.begin(), step.source.end(), step.brace.component));
  EXPECT_TRUE(validatePlan(f.graph, r.plan).ok());
}

TEST(Replan, SameRequestSamePlan)
{
  Fixture a("single_square.yaml");
  Fixture b("single_square.yaml");
  ReplanRequest req;
  req.installed = a.result.plan.steps[2].source;
  RecoveryPlanner ra(a.graph, a.motion, &a.proxy, a.options);
  RecoveryPlanner rb(b.graph, b.motion, &b.proxy, b.options);
  const ReplanResult x = ra.replan(req), y = rb.replan(req);
  ASSERT_TRUE(x.outcome.ok() && y.outcome.ok());
  EXPECT_EQ(planToYaml(x.plan, a.model), planToYaml(y.plan, b.model));
}

namespace
{
/// The proxy, except that no drive between two poses is found (a ReturnComponent from a robot
/// wedged where the sampling planner finds nothing).
class NoOneOffDrives : public GeometricProxyCost
{
 public:
  using GeometricProxyCost::GeometricProxyCost;
  EdgeCost evaluateDrive(const Word*, const Pose2D&, const Pose2D&, int,
                         const StructureOffset&) override
  {
    EdgeCost e;
    e.feasible = false;
    e.reason = "no path (test)";
    return e;
  }
};

std::vector<Word> stateWords(const AssemblyGraph& graph, const std::vector<int>& installed)
{
  std::vector<Word> s(static_cast<std::size_t>(graph.words()), 0);
  for (int c : installed)
    setBit(s.data(), c);
  return s;
}
}  // namespace

TEST(Retrace, BacksAlongTheDriveWithTheHeadingsItWasDrivenWith)
{
  // Backed out of the slot (driven backwards), turned left, 3 m north, turned right, 2 m east.
  const std::vector<Pose2D> drive{
      {0.0, 0.0, 0.0}, {-0.6, 0.0, 0.0}, {-0.6, 3.0, M_PI / 2}, {1.4, 3.0, 0.0}};
  const Pose2D from{-0.58, 1.5, M_PI / 2 + 0.02};  // halfway north, drifted 2 cm
  const std::vector<Pose2D> back = retracePath(from, drive, 1.5, 1.0);
  ASSERT_EQ(back.size(), 5u);
  EXPECT_DOUBLE_EQ(back[0].x, from.x);
  // North part backwards, in two pieces of 0.75 m.
  for (int i : {1, 2})
  {
    EXPECT_NEAR(back[i].x, -0.6, 1e-9);
    EXPECT_NEAR(back[i].yaw, M_PI / 2, 1e-9);
    EXPECT_TRUE(segmentMotion(back[i - 1], back[i], 1.5).reverse) << i;
  }
  EXPECT_NEAR(back[2].y, 0.0, 1e-9);
  // The left turn undone in place, then forwards into the slot (it was backed out of).
  EXPECT_NEAR(back[3].yaw, 0.0, 1e-9);
  EXPECT_NEAR(segmentMotion(back[2], back[3], 1.5).length, 0.0, 1e-9);
  EXPECT_FALSE(segmentMotion(back[3], back[4], 1.5).reverse);
  EXPECT_NEAR(back[4].x, 0.0, 1e-9);
  EXPECT_NEAR(back[4].y, 0.0, 1e-9);
  EXPECT_NEAR(back[4].yaw, drive[0].yaw, 1e-9);
  // From the end of the drive: the east part backwards first, the right turn undone.
  const std::vector<Pose2D> whole = retracePath(drive.back(), drive, 1.5, 1.0);
  ASSERT_GE(whole.size(), 4u);
  EXPECT_TRUE(segmentMotion(whole[0], whole[1], 1.5).reverse);
  EXPECT_NEAR(whole.back().x, 0.0, 1e-9);
  EXPECT_TRUE(retracePath(from, {drive[0]}, 1.5).empty());
}

TEST(Retrace, MotionEvaluatorChecksTheWayBack)
{
  Fixture f("single_square.yaml");
  ASSERT_TRUE(f.result.outcome.ok());
  const PlanStep* step = nullptr;
  for (const PlanStep& s : f.result.plan.steps)
    if (s.install_path.size() >= 3 && !s.source.empty())
      step = &s;
  ASSERT_NE(step, nullptr);
  const std::vector<Word> state = stateWords(f.graph, step->source);
  const Pose2D from = step->install_path.back();
  const EdgeCost back = f.motion.evaluateRetrace(state.data(), from, step->install_path,
                                                 step->component, step->approach, {});
  ASSERT_TRUE(back.feasible) << back.reason;
  EXPECT_NEAR(back.retrieve_path.back().x, step->install_path.front().x, 1e-9);
  EXPECT_NEAR(back.retrieve_path.back().y, step->install_path.front().y, 1e-9);
  EXPECT_GT(back.drive_to_storage, 0.0);

  // An obstacle observed on the way back: refused, naming the motion.
  const Pose2D mid = back.retrieve_path[back.retrieve_path.size() / 2];
  f.motion.addObstacle(ObstacleSpec{"box", {{mid.x, mid.y}}, {{0.3, 0.3}}, 0.0, 1.0});
  const EdgeCost blocked = f.motion.evaluateRetrace(state.data(), from, step->install_path,
                                                    step->component, step->approach, {});
  EXPECT_FALSE(blocked.feasible);
  EXPECT_NE(blocked.reason.find("collides"), std::string::npos) << blocked.reason;
}

TEST(Replan, ReturnComponentBacksOutAlongTheCarryingDriveWhenItFindsNoPath)
{
  const GoalSpec goal = test::scenarioGoal("single_square.yaml");
  const AssemblyModel model(goal);
  const AssemblyGraph graph(model);
  NoOneOffDrives costs(model);
  SearchOptions options;
  AssemblyPlanner planner(graph, costs, nullptr);
  planner.setup(options);
  const PlanResult planned = planner.solve();
  ASSERT_TRUE(planned.outcome.ok()) << planned.outcome.message;
  const PlanStep& failed = planned.plan.steps[2];
  const Component& c = model.component(failed.component);
  const std::vector<Pose2D> drive{c.pick, c.approaches[failed.approach]};

  ReplanRequest req;
  req.installed = failed.source;
  req.has_robot_pose = true;
  req.robot_pose = drive.back();
  req.carried = failed.component;
  RecoveryPlanner recovery(graph, costs, nullptr, options);
  const ReplanResult refused = recovery.replan(req);
  EXPECT_EQ(refused.outcome.code, StatusCode::INFEASIBLE);
  EXPECT_NE(refused.outcome.message.find("ReturnComponent"), std::string::npos);

  req.retrace = drive;
  req.retrace_approach = failed.approach;
  const ReplanResult r = recovery.replan(req);
  ASSERT_EQ(r.outcome.code, StatusCode::SUCCESS) << r.outcome.message;
  ASSERT_FALSE(r.plan.setup.empty());
  EXPECT_EQ(r.plan.setup[0].type, "ReturnComponent");
  const std::vector<Pose2D> expected = retracePath(req.robot_pose, drive, 1.5);
  ASSERT_EQ(r.plan.setup[0].path.size(), expected.size());
  EXPECT_NEAR(r.plan.setup[0].path.back().x, c.pick.x, 1e-9);
  EXPECT_NEAR(r.plan.setup[0].path.back().y, c.pick.y, 1e-9);

  // A drive that did not start at the slot, and no way on from its start: refused, saying so.
  req.retrace = {c.approaches[failed.approach], c.approaches[failed.approach]};
  req.retrace[0].x += 1.0;
  const ReplanResult elsewhere = recovery.replan(req);
  EXPECT_EQ(elsewhere.outcome.code, StatusCode::INFEASIBLE);
  EXPECT_NE(elsewhere.outcome.message.find("then from"), std::string::npos)
      << elsewhere.outcome.message;

  // Malformed: a retrace without a carried component, an approach that does not exist.
  req.retrace = drive;
  req.retrace_approach = 99;
  EXPECT_EQ(recovery.replan(req).outcome.code, StatusCode::INVALID_REQUEST);
  req.retrace_approach = 0;
  req.carried = -1;
  EXPECT_EQ(recovery.replan(req).outcome.code, StatusCode::INVALID_REQUEST);
}

TEST(Replan, AStructureOffsetBeyondTheCranesReachIsRefused)
{
  Fixture f("single_square.yaml");
  RecoveryPlanner recovery(f.graph, f.motion, &f.proxy, f.options);
  ReplanRequest req;
  req.installed = f.result.plan.steps[2].source;
  req.setup_only = true;
  req.structure_offset = StructureOffset{f.goal.crane.max_reposition + 0.01, 0.0};
  const ReplanResult far = recovery.replan(req);
  EXPECT_EQ(far.outcome.code, StatusCode::INVALID_REQUEST);
  EXPECT_NE(far.outcome.message.find("structure_offset"), std::string::npos) << far.outcome.message;
  req.structure_offset = StructureOffset{std::nan(""), 0.0};
  EXPECT_EQ(recovery.replan(req).outcome.code, StatusCode::INVALID_REQUEST);
  req.structure_offset = StructureOffset{0.0, f.goal.crane.max_reposition};
  EXPECT_EQ(recovery.replan(req).outcome.code, StatusCode::SUCCESS);
}
