/// @file test_reachability.cpp
/// checkInstallable(): the holonomic grid proof and the skid-steer lattice search.

#include <gtest/gtest.h>

#include <cmath>

#include "asm_planner/motion_world.h"
#include "asm_planner/reachability.h"
#include "scenario_goal.h"

namespace asm_planner
{
namespace
{
/// An observed obstacle across the room at y = 7.6 (between the storage and the structure of
/// the single square) with a gap of `gap` m centred at x = 3.15.
std::vector<ObstacleSpec> partition(double gap)
{
  const double width = 6.3;
  const double side = 0.5 * (width - gap);
  ObstacleSpec west, east;
  west.id = "west";
  west.center = {{0.5 * side, 7.6}};
  west.size = {{side, 0.2}};
  east.id = "east";
  east.center = {{width - 0.5 * side, 7.6}};
  east.size = {{side, 0.2}};
  return {west, east};
}

int impossibleCount(const ReachabilityResult& r)
{
  int n = 0;
  for (const ComponentReachability& c : r.components)
    n += !c.possible;
  return n;
}

/// A coarser proof grid: fast, still fine enough for the partitions below.
ReachabilityOptions coarse()
{
  ReachabilityOptions o;
  o.resolution = 0.1;
  o.yaw_steps = 72;
  return o;
}

ReachabilityOptions skidSteer()
{
  ReachabilityOptions o;
  o.model = ReachabilityModel::SKID_STEER;
  return o;
}
}  // namespace

TEST(Reachability, EveryComponentOfAFreeRoomIsPossibleInBothModels)
{
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  for (const ReachabilityOptions& o : {ReachabilityOptions(), skidSteer()})
  {
    const ReachabilityResult r = checkInstallable(model, {}, o);
    EXPECT_TRUE(r.outcome.ok()) << r.outcome.message;
    EXPECT_EQ(r.components.size(), static_cast<std::size_t>(model.size()));
    EXPECT_EQ(impossibleCount(r), 0);
    EXPECT_GT(r.states, 0u);
  }
}

TEST(Reachability, AWalledOffStorageIsProvedImpossibleForEveryComponent)
{
  const AssemblyModel model(test::scenarioGoal("unreachable_storage.yaml"));
  const ReachabilityResult r = checkInstallable(model, {}, coarse());
  EXPECT_EQ(r.outcome.code, StatusCode::INFEASIBLE);
  EXPECT_EQ(impossibleCount(r), model.size());
  EXPECT_NE(r.outcome.message.find("no plan can install n0_0"), std::string::npos)
      << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("pick pose"), std::string::npos) << r.outcome.message;
}

TEST(Reachability, AGapNarrowerThanTheBaseIsAProofAWideOneIsNot)
{
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  ReachabilityQuery narrow;
  // The base is 0.8 m wide: it would overlap each side of a 0.5 m gap by 0.15 m, more than
  // the coarse grid's cells blur (0.1 m).
  narrow.obstacles = partition(0.5);
  const ReachabilityResult shut = checkInstallable(model, narrow, coarse());
  EXPECT_EQ(shut.outcome.code, StatusCode::INFEASIBLE);
  EXPECT_EQ(impossibleCount(shut), model.size());
  ReachabilityQuery wide;
  wide.obstacles = partition(2.6);
  const ReachabilityResult open = checkInstallable(model, wide);
  EXPECT_TRUE(open.outcome.ok()) << open.outcome.message;
  const ReachabilityResult lattice = checkInstallable(model, wide, skidSteer());
  EXPECT_TRUE(lattice.outcome.ok()) << lattice.outcome.message;
}

TEST(Reachability, OnlyAHolonomicBaseSlidesABeamThroughAGapAsWideAsTheBaseIsLong)
{
  // A 1.0 m gap: the base (1.0 x 0.8 m) passes it heading across (and so carries a node, 0.3 m,
  // 1 m ahead), and a beam (1.7 m) only sideways, held along the gap's axis: the skid-steer
  // base cannot do that, and with its 8 cm margin from the obstacle a node still fits.
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  ReachabilityQuery q;
  q.obstacles = partition(1.0);
  EXPECT_TRUE(checkInstallable(model, q, coarse()).outcome.ok());
  ReachabilityOptions o = skidSteer();
  o.resolution = 0.1;
  const ReachabilityResult r = checkInstallable(model, q, o);
  for (const ComponentReachability& c : r.components)
    EXPECT_EQ(c.possible, model.component(c.component).kind == ComponentKind::NODE)
        << model.component(c.component).id << ": " << c.reason;
}

TEST(Reachability, AnObstacleWhereAComponentGoesRulesOutThatComponentOnly)
{
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  const int beam = model.indexOf("bx0_0");
  ASSERT_GE(beam, 0);
  const Component& c = model.component(beam);
  ReachabilityQuery q;
  ObstacleSpec box;
  box.id = "on_bx0_0";
  box.center = {{c.center[0], c.center[1]}};
  box.size = {{0.3, 0.3}};
  q.obstacles = {box};
  const ReachabilityResult r = checkInstallable(model, q);
  EXPECT_EQ(r.outcome.code, StatusCode::INFEASIBLE);
  for (const ComponentReachability& v : r.components)
    EXPECT_EQ(v.possible, v.component != beam) << model.component(v.component).id;
  EXPECT_NE(r.outcome.message.find("bx0_0"), std::string::npos) << r.outcome.message;
}

TEST(Reachability, AnObstacleOnAPickPoseRulesOutThatComponentWithoutASearch)
{
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  const int node = model.indexOf("n1_0");
  const Pose2D& pick = model.component(node).pick;
  ReachabilityQuery q;
  ObstacleSpec box;
  box.id = "crate";
  box.center = {{pick.x, pick.y}};
  box.size = {{0.2, 0.2}};
  q.obstacles = {box};
  const ReachabilityResult r = checkInstallable(model, q);
  EXPECT_EQ(r.outcome.code, StatusCode::INFEASIBLE);
  for (const ComponentReachability& v : r.components)
  {
    EXPECT_EQ(v.possible, v.component != node) << model.component(v.component).id;
    if (v.component == node)
    {
      EXPECT_EQ(v.states, 0u);
      EXPECT_NE(v.reason.find("pick pose"), std::string::npos) << v.reason;
      EXPECT_NE(v.reason.find("observed obstacle crate"), std::string::npos) << v.reason;
    }
  }
}

TEST(Reachability, InstalledComponentsAreNotAskedAboutAndAwayOnesCountAsPossible)
{
  const AssemblyModel model(test::scenarioGoal("unreachable_storage.yaml"));
  ReachabilityQuery q;
  q.installed = {model.indexOf("n0_0")};
  q.away = {model.indexOf("n1_0")};
  const ReachabilityResult r = checkInstallable(model, q, coarse());
  EXPECT_EQ(r.components.size(), static_cast<std::size_t>(model.size() - 1));
  for (const ComponentReachability& v : r.components)
  {
    EXPECT_NE(v.component, model.indexOf("n0_0"));
    EXPECT_EQ(v.possible, v.component == model.indexOf("n1_0")) << model.component(v.component).id;
  }
  ReachabilityOptions tight = coarse();
  tight.max_states = 1000;  // far fewer than the walled-off storage needs
  const ReachabilityResult spent = checkInstallable(model, {}, tight);
  EXPECT_EQ(spent.outcome.code, StatusCode::TIMEOUT) << spent.outcome.message;
  EXPECT_TRUE(spent.components.empty());
  ReachabilityQuery bad;
  bad.installed = {model.size()};
  EXPECT_EQ(checkInstallable(model, bad).outcome.code, StatusCode::INVALID_REQUEST);
  ReachabilityOptions no_grid;
  no_grid.resolution = 0.0;
  EXPECT_EQ(checkInstallable(model, {}, no_grid).outcome.code, StatusCode::INVALID_REQUEST);
}

TEST(Reachability, LatticePathsAreSkidSteerMotionsFreeInThePlannersWorld)
{
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  ReachabilityQuery q;
  q.obstacles = partition(2.6);
  const ReachabilityResult r = checkInstallable(model, q, skidSteer());
  ASSERT_TRUE(r.outcome.ok()) << r.outcome.message;
  MotionWorld world(model);
  for (const ObstacleSpec& o : q.obstacles)
    world.addObstacle(o);
  for (const ComponentReachability& v : r.components)
  {
    const Component& comp = model.component(v.component);
    ASSERT_GE(v.path.size(), 2u) << comp.id;
    EXPECT_LT(distance(v.path.front(), comp.pick), 1e-9) << comp.id;
    bool at_approach = false;
    for (std::size_t k = 0; k < comp.approaches.size(); ++k)
    {
      if (distance(v.path.back(), comp.approaches[k]) > 1e-9)
        continue;
      at_approach = true;
      // All are possible at the first pass, in index order: the slots of the components
      // before this one are empty, every other stored component is an obstacle.
      std::vector<char> left(model.size(), 0);
      for (int d = 0; d < v.component; ++d)
        left[d] = 1;
      WorldScene scene{
          nullptr,
          v.component,
          {v.component, MotionWorld::carriedYaw(model, v.component, static_cast<int>(k))}};
      scene.left_slot = &left;
      world.setScene(scene);
      EXPECT_TRUE(world.robotFree(v.path.front())) << comp.id;
      for (std::size_t p = 0; p + 1 < v.path.size(); ++p)
      {
        const Pose2D& a = v.path[p];
        const Pose2D& b = v.path[p + 1];
        const bool turn = std::hypot(a.x - b.x, a.y - b.y) < 1e-9;
        // A straight step moves along the heading (forwards or backwards), a turn stays put.
        if (p + 2 == v.path.size())
          EXPECT_LE(std::hypot(a.x - b.x, a.y - b.y), 0.05 * M_SQRT1_2 + 1e-9) << comp.id;
        else if (!turn)
        {
          EXPECT_NEAR(std::remainder(a.yaw - b.yaw, 2.0 * M_PI), 0.0, 1e-9) << comp.id;
          const double along =
              std::fabs(std::cos(a.yaw) * (b.y - a.y) - std::sin(a.yaw) * (b.x - a.x));
          EXPECT_LT(along, 1e-9) << comp.id << ": a sideways step";
        }
        EXPECT_TRUE(world.robotFree(b)) << comp.id << " at (" << b.x << ", " << b.y << ")";
      }
    }
    EXPECT_TRUE(at_approach) << comp.id;
  }
}

TEST(Reachability, SameQuerySameAnswer)
{
  const AssemblyModel model(test::scenarioGoal("single_square.yaml"));
  ReachabilityQuery q;
  q.obstacles = partition(2.6);
  const ReachabilityResult a = checkInstallable(model, q, skidSteer());
  const ReachabilityResult b = checkInstallable(model, q, skidSteer());
  EXPECT_EQ(a.states, b.states);
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t k = 0; k < a.components.size(); ++k)
    EXPECT_EQ(a.components[k].path.size(), b.components[k].path.size());
}

}  // namespace asm_planner
