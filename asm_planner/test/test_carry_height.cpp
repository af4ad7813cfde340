// ManipulatorSpec::carry_height: a component carried lifted passes over what is no higher than
// its underside, in the planner's world, the independent plan validator, the goal files and the
// lattice generator.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/goal_parser.h"
#include "asm_planner/lattice.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/search.h"
#include "lattice_goal.h"
#include "motion_test_util.h"

using namespace asm_planner;
using namespace asm_planner::test;

namespace
{
ObstacleSpec tallBox(const std::string& id, double x, double y, double height)
{
  ObstacleSpec o = box(id, x, y, 0.6, 0.6);
  o.height = height;
  return o;
}

/// The name of what the robot (carrying `carried` from approach 0) hits at `p`, "" for nothing.
std::string hitAt(MotionWorld& world, const AssemblyModel& m, const std::vector<Word>* installed,
                  int carried, const Pose2D& p, bool* by_carried = nullptr)
{
  world.setScene({installed ? installed->data() : nullptr,
                  carried,
                  {carried, MotionWorld::carriedYaw(m, carried, 0)}});
  const int hit = world.robotCollision(p, by_carried);
  return hit < 0 ? "" : world.objects()[hit].name;
}

/// `lattice W H --carry-height 0.8` options.
LatticeOptions liftedLattice(int w, int h)
{
  LatticeOptions o;
  o.width = w;
  o.height = h;
  o.carry_height = 0.8;
  return o;
}
}  // namespace

TEST(CarryHeight, TheLiftedComponentPassesOverWhatIsNoHigher)
{
  for (const double lift : {0.0, 0.8})
  {
    SCOPED_TRACE("carry_height " + std::to_string(lift));
    GoalSpec g = lattice(1, 1);
    g.manipulator.carry_height = lift;
    g.environment.obstacles.push_back(tallBox("pallet", 3.0, 7.5, 0.3));
    g.environment.obstacles.push_back(tallBox("cabinet", 5.5, 7.5, 1.8));
    const AssemblyModel m(g);
    MotionWorld world(m);
    const int beam = m.indexOf("bx0_0");
    const double d = g.manipulator.approach_standoff;
    // The beam held over each obstacle, the base clear of both.
    bool by_carried = false;
    const std::string low = hitAt(world, m, nullptr, beam, {3.0 - d, 7.5, 0.0}, &by_carried);
    EXPECT_EQ(low, lift > 0.0 ? "" : "obstacle pallet");
    EXPECT_EQ(hitAt(world, m, nullptr, beam, {5.5 - d, 7.5, 0.0}, &by_carried), "obstacle cabinet");
    EXPECT_TRUE(by_carried);
    // The base does not pass over anything.
    EXPECT_EQ(hitAt(world, m, nullptr, beam, {3.0, 7.5, 0.0}), "obstacle pallet");
    // Over an installed node it does not join (nodes stand 0.65 m high).
    const Component& n = m.component(m.indexOf("n1_1"));
    const std::vector<Word> s = state(m, {"n1_1"});
    EXPECT_EQ(hitAt(world, m, &s, beam, {n.center[0] - d, n.center[1], 0.0}),
              lift > 0.0 ? "" : "structure component n1_1");
    // The wall still counts (it is higher than any carry height a goal may set).
    const Rect& room = g.environment.bounds;
    EXPECT_EQ(hitAt(world, m, nullptr, beam, {room.max[0] - d + 0.2, 7.5, 0.0}), "wall east");
  }
}

TEST(CarryHeight, GoalFilesKeepItAndRefuseItAtTheWalls)
{
  GoalSpec g = latticeGoal(1, 1);
  const std::string low = goalToYaml(g);
  EXPECT_EQ(low.find("carry_height"), std::string::npos);  // 0: the files before it existed
  g.manipulator.carry_height = 0.8;
  const std::string lifted = goalToYaml(g);
  const GoalParseResult r = parseGoalString(lifted, "lifted.yaml");
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  EXPECT_EQ(r.goal.manipulator.carry_height, 0.8);

  auto with = [&](const std::string& value)
  {
    std::string text = lifted;
    const std::size_t at = text.find("carry_height: 0.8");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, std::string("carry_height: 0.8").size(), "carry_height: " + value);
    return parseGoalString(text, "bad.yaml");
  };
  for (const char* value : {"2", "2.5", "-0.1", "high"})
  {
    SCOPED_TRACE(value);
    const GoalParseResult bad = with(value);
    EXPECT_EQ(bad.outcome.code, StatusCode::INVALID_GOAL);
    ASSERT_FALSE(bad.errors.empty());
    EXPECT_EQ(bad.errors.front().field, "robots.manipulator.carry_height") << bad.outcome.message;
    EXPECT_EQ(bad.errors.front().file, "bad.yaml");
  }
  EXPECT_NE(with("2").errors.front().problem.find("wall_height"), std::string::npos);
}

TEST(CarryHeight, TheLatticeGeneratorSetsItAndRefusesBadValues)
{
  LatticeOptions o = liftedLattice(2, 2);
  GoalSpec g;
  ASSERT_TRUE(makeLatticeGoal(o, g).ok());
  EXPECT_EQ(g.manipulator.carry_height, 0.8);
  for (const double bad : {-0.5, 1.6})
  {
    o.carry_height = bad;
    const Outcome r = makeLatticeGoal(o, g);
    EXPECT_EQ(r.code, StatusCode::INVALID_REQUEST);
    EXPECT_NE(r.message.find("carry_height"), std::string::npos) << r.message;
  }
}

// A 3 x 3 lattice (40 components) carried lifted: its plan holds beams over the structure,
// which the validator accepts only with the lift (the same plan is refused for the same goal
// carried low).
TEST(CarryHeight, ALiftedPlanPassesOverTheStructureAndIsValidatedSo)
{
  GoalSpec g;
  ASSERT_TRUE(makeLatticeGoal(liftedLattice(3, 3), g).ok());
  const AssemblyModel m(g);
  const AssemblyGraph graph(m);
  MotionEdgeEvaluator motion(m);
  AssemblyPlanner planner(graph, motion);
  SearchOptions options;
  options.weight = 2.0;
  options.time_limit = 60.0;
  planner.setup(options);
  const PlanResult r = planner.solve();
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  ASSERT_EQ(static_cast<int>(r.plan.steps.size()), m.size());
  const Outcome lifted = validatePlanPaths(m, r.plan);
  EXPECT_TRUE(lifted.ok()) << lifted.message;

  GoalSpec low = g;
  low.manipulator.carry_height = 0.0;
  const AssemblyModel lm(low);
  const Outcome refused = validatePlanPaths(lm, r.plan);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.message.find("the carried"), std::string::npos) << refused.message;
}
