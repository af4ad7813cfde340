/// @file test_sim_faults.cpp
/// Every fault type changes the world as documented and produces its failure code.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_fixture.h"

using namespace asm_sim;
using asm_sim::test::loadScenario;

namespace
{
Fault fault(FaultType type, FaultTrigger trigger = FaultTrigger::NEXT_BEHAVIOUR,
            BehaviourKind kind = BehaviourKind::GOTO)
{
  Fault f;
  f.type = type;
  f.trigger = trigger;
  f.behaviour = kind;
  return f;
}

/// The west end of an empty corridor, facing east: across the room through the middle of the
/// structure's footprint (nothing is installed yet), 1.5 m from the west wall.
Pose2D corridorStart(const SimWorld& sim)
{
  const auto& m = sim.model();
  double y = 0.0;
  for (int i = 0; i < m.nodeCount(); ++i)
    y += m.component(i).center[1] / m.nodeCount();
  return {m.goal().environment.bounds.min[0] + 1.5, y, 0.0};
}

/// Along the corridor to 0.9 m from the east wall.
GotoRequest eastward(const SimWorld& sim)
{
  GotoRequest r;
  r.waypoints = {{sim.model().goal().environment.bounds.max[0] - 0.9, corridorStart(sim).y, 0.0}};
  return r;
}

/// A world with the robot at the corridor's west end.
struct FaultTest : ::testing::Test
{
  FaultTest() : sim(loadScenario("single_square"), test::idealConfig(), 3)
  {
    sim.resetRobot(corridorStart(sim));
  }
  SimWorld sim;
};
}  // namespace

TEST_F(FaultTest, TransientObstacleBlocksThenGoesAway)
{
  const int bodies = sim.collision().bodyCount();
  sim.injectFault(fault(FaultType::TRANSIENT_OBSTACLE));
  sim.startGoto(eastward(sim));
  EXPECT_TRUE(sim.faults()[0].fired);
  EXPECT_EQ(sim.collision().bodyCount(), bodies + 1);
  EXPECT_EQ(test::run(sim), ResultCode::BLOCKED) << sim.behaviour().message;
  EXPECT_NE(sim.behaviour().message.find("fault obstacle 0"), std::string::npos);
  for (int i = 0; i < 150; ++i)
    sim.step(0.02);
  EXPECT_EQ(sim.collision().bodyCount(), bodies);  // gone after its 3 s
  EXPECT_TRUE(sim.faults()[0].expired);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
}

TEST_F(FaultTest, ObstacleDueWhileTheRobotStandsWaitsForTheNextGoto)
{
  Fault f = fault(FaultType::PERMANENT_OBSTACLE, FaultTrigger::AT_STEP);
  f.at_step = 5;
  sim.injectFault(f);
  const int bodies = sim.collision().bodyCount();
  for (int i = 0; i < 50; ++i)
    sim.step(0.02);
  EXPECT_FALSE(sim.faults()[0].fired);  // no path to put it on
  EXPECT_TRUE(sim.faults()[0].armed);
  EXPECT_EQ(sim.collision().bodyCount(), bodies);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::BLOCKED) << sim.behaviour().message;
  EXPECT_TRUE(sim.faults()[0].fired);
  EXPECT_NE(sim.behaviour().message.find("fault obstacle 0"), std::string::npos);
}

TEST_F(FaultTest, BehaviourStepsCountOnlyStepsWithABehaviour)
{
  // AT_BEHAVIOUR_STEP: idling (the executive thinking, the planner planning) does not count,
  // so the stall meets the drive at the same moment however long the robot stood first.
  Fault f = fault(FaultType::WHEEL_STALL, FaultTrigger::AT_BEHAVIOUR_STEP);
  f.at_step = 20;
  f.duration = 100.0;
  sim.injectFault(f);
  for (int i = 0; i < 200; ++i)
    sim.step(0.02);
  EXPECT_FALSE(sim.faults()[0].fired);
  EXPECT_EQ(sim.behaviourStepCount(), 0);
  sim.startGoto(eastward(sim));
  for (int i = 0; i < 19; ++i)
    sim.step(0.02);
  EXPECT_FALSE(sim.faults()[0].fired);
  EXPECT_EQ(sim.behaviourStepCount(), 19);
  sim.step(0.02);
  EXPECT_TRUE(sim.faults()[0].fired);
  EXPECT_EQ(sim.stepCount(), 220);
  EXPECT_EQ(test::run(sim), ResultCode::STALLED) << sim.behaviour().message;
}

TEST_F(FaultTest, ObstacleWaitsForAPathWithRoomForIt)
{
  // The rest of this Goto is a 0.3 m creep: its goal is under the robot. An obstacle there
  // would overlap the robot (a run stood inside one and no planner could free it).
  sim.injectFault(fault(FaultType::PERMANENT_OBSTACLE));
  const int bodies = sim.collision().bodyCount();
  GotoRequest creep;
  const Pose2D start = corridorStart(sim);
  creep.waypoints = {{start.x + 0.3, start.y, 0.0}};
  sim.startGoto(creep);
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_FALSE(sim.faults()[0].fired);
  EXPECT_TRUE(sim.faults()[0].armed);
  EXPECT_EQ(sim.collision().bodyCount(), bodies);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::BLOCKED) << sim.behaviour().message;
  EXPECT_TRUE(sim.faults()[0].fired);
}

TEST_F(FaultTest, ObstacleBeyondAShortPathStandsOnItsGoal)
{
  Fault f = fault(FaultType::PERMANENT_OBSTACLE);
  f.params["distance"] = 3.0;
  sim.injectFault(f);
  GotoRequest r;
  const Pose2D start = corridorStart(sim);
  r.waypoints = {{start.x + 2.0, start.y, 0.0}};
  sim.startGoto(r);
  ASSERT_TRUE(sim.faults()[0].fired);
  int found = 0;
  for (int b : sim.collision().bodies())
    if (sim.collision().name(b) == "fault obstacle 0")
    {
      ++found;
      EXPECT_NEAR(sim.collision().pose(b).x, start.x + 2.0, 1e-6);
      EXPECT_NEAR(sim.collision().pose(b).y, start.y, 1e-6);
    }
  EXPECT_EQ(found, 1);
  EXPECT_EQ(test::run(sim), ResultCode::BLOCKED) << sim.behaviour().message;
}

TEST_F(FaultTest, PermanentObstacleStays)
{
  Fault f = fault(FaultType::PERMANENT_OBSTACLE);
  f.params["distance"] = 1.5;
  sim.injectFault(f);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::BLOCKED);
  for (int i = 0; i < 500; ++i)
    sim.step(0.02);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::BLOCKED);
  EXPECT_LT(sim.truePose().x, corridorStart(sim).x + 1.5);
}

TEST_F(FaultTest, WheelStallStalls)
{
  Fault f = fault(FaultType::WHEEL_STALL, FaultTrigger::AT_STEP);
  f.at_step = 20;
  sim.injectFault(f);
  sim.startGoto(eastward(sim));
  for (int i = 0; i < 20; ++i)
    sim.step(0.05);
  const double x = sim.truePose().x;
  EXPECT_GT(x, corridorStart(sim).x);
  EXPECT_EQ(test::run(sim), ResultCode::STALLED) << sim.behaviour().message;
  EXPECT_NEAR(sim.truePose().x, x, 1e-9);  // the wheels do not turn
}

TEST_F(FaultTest, MarkersOccludedByPlates)
{
  const int c = sim.model().indexOf("n0_0");
  ASSERT_EQ(test::teleportInstall(sim, c), ResultCode::SUCCESS);
  const auto& ctr = sim.model().component(c).center;
  sim.resetRobot({ctr[0] + 1.8, ctr[1] + 1.8, -3 * M_PI / 4});
  const std::vector<int> ids{4 * c, 4 * c + 1};
  ASSERT_EQ(sim.visibleMarkers(ids).size(), 2u);
  Fault f = fault(FaultType::MARKERS_OCCLUDED, FaultTrigger::NEXT_BEHAVIOUR, BehaviourKind::ALIGN);
  f.target = "n0_0";
  f.duration = 5.0;
  const int bodies = sim.collision().bodyCount();
  sim.injectFault(f);
  sim.startAlign({ids, 2});
  EXPECT_EQ(sim.collision().bodyCount(), bodies + 4);
  EXPECT_EQ(test::run(sim), ResultCode::MARKERS_NOT_VISIBLE);
  EXPECT_TRUE(sim.visibleMarkers(ids).empty());
  for (int i = 0; i < 250; ++i)
    sim.step(0.02);
  EXPECT_EQ(sim.visibleMarkers(ids).size(), 2u);
  sim.startAlign({ids, 2});
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS);
}

TEST_F(FaultTest, GraspFailureNudgesTheComponent)
{
  const int c = sim.model().indexOf("n1_0");
  sim.resetRobot(sim.model().component(c).pick);
  const BodyPose before = sim.component(c).pose;
  sim.injectFault(
      fault(FaultType::GRASP_FAILURE, FaultTrigger::NEXT_BEHAVIOUR, BehaviourKind::MANIPULATE));
  ManipulateRequest g;
  g.component = c;
  sim.startManipulate(g);
  EXPECT_EQ(test::run(sim), ResultCode::GRASP_FAILED);
  EXPECT_EQ(sim.carried(), -1);
  EXPECT_NEAR(std::hypot(sim.component(c).pose.x - before.x, sim.component(c).pose.y - before.y),
              0.03, 1e-9);
  sim.startManipulate(g);  // one-shot: the retry works
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS);
}

TEST_F(FaultTest, DropInTransitPutsItOnTheFloor)
{
  const int c = sim.model().indexOf("n1_0");
  sim.resetRobot(sim.model().component(c).pick);
  ManipulateRequest g;
  g.component = c;
  sim.startManipulate(g);
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS);
  sim.resetRobot(corridorStart(sim));
  Fault f = fault(FaultType::DROP_IN_TRANSIT);
  f.params["delay"] = 1.0;
  sim.injectFault(f);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::DROPPED);
  EXPECT_EQ(sim.carried(), -1);
  EXPECT_EQ(sim.component(c).location, ComponentLocation::DROPPED);
  const BodyPose p = sim.collision().pose(sim.component(c).body);
  EXPECT_NEAR(p.z, sim.model().component(c).size[2] / 2, 0.01);
  // it fell where it was carried, ahead of the base
  EXPECT_GT(p.x, corridorStart(sim).x + sim.model().goal().manipulator.approach_standoff);
  EXPECT_EQ(sim.collision().group(sim.component(c).body), GROUP_COMPONENT);
}

TEST_F(FaultTest, DropWaitsForTheRobotToDrive)
{
  // Due while the robot holds the component but stands still (between the grasp and the next
  // drive): nothing falls until a Goto runs, which then ends DROPPED.
  const int c = sim.model().indexOf("n1_0");
  sim.resetRobot(sim.model().component(c).pick);
  ManipulateRequest g;
  g.component = c;
  sim.startManipulate(g);
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS);
  sim.resetRobot(corridorStart(sim));
  sim.injectFault(fault(FaultType::DROP_IN_TRANSIT, FaultTrigger::NOW));
  for (int i = 0; i < 100; ++i)
    sim.step(0.02);
  EXPECT_EQ(sim.carried(), c);
  EXPECT_EQ(sim.component(c).location, ComponentLocation::CARRIED);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::DROPPED);
  EXPECT_EQ(sim.component(c).location, ComponentLocation::DROPPED);
}

TEST_F(FaultTest, MisalignedPlacementIsOffset)
{
  const int c = sim.model().indexOf("n0_0");
  Fault f = fault(FaultType::MISALIGNED_PLACEMENT, FaultTrigger::NOW);
  f.params["dx"] = 0.0;
  f.params["dy"] = 0.1;
  sim.injectFault(f);
  EXPECT_EQ(test::teleportInstall(sim, c), ResultCode::MISALIGNED);
  EXPECT_EQ(sim.component(c).location, ComponentLocation::MISPLACED);
  EXPECT_NEAR(sim.component(c).pose.y, sim.model().component(c).center[1] + 0.1, 1e-9);
  EXPECT_TRUE(sim.faults()[0].applied);
}

TEST_F(FaultTest, BraceFailureRefuses)
{
  const int c = sim.model().indexOf("n0_0");
  ASSERT_EQ(test::teleportInstall(sim, c), ResultCode::SUCCESS);
  sim.injectFault(fault(FaultType::BRACE_FAILURE, FaultTrigger::NOW));
  sim.step(0.02);
  sim.startBrace({c, false});
  EXPECT_EQ(sim.behaviour().code, ResultCode::BRACE_FAILED);
  EXPECT_NE(sim.behaviour().message.find("refuses"), std::string::npos);
  EXPECT_EQ(sim.braced(), -1);
  sim.startBrace({c, false});
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS);
}

TEST_F(FaultTest, EstopStopsEverything)
{
  Fault f = fault(FaultType::ESTOP, FaultTrigger::AFTER_TIME);
  f.after = 1.0;
  sim.injectFault(f);
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::ESTOP);
  EXPECT_NEAR(sim.time(), 1.0, 0.03);
  EXPECT_DOUBLE_EQ(sim.velocity().first, 0.0);
  const double x = sim.truePose().x;
  sim.startGoto(eastward(sim));
  EXPECT_EQ(sim.behaviour().code, ResultCode::ESTOP);
  sim.step(1.0);
  EXPECT_DOUBLE_EQ(sim.truePose().x, x);
  EXPECT_TRUE(sim.estopActive());
  sim.clearEstop();
  sim.startGoto(eastward(sim));
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS);
}

TEST_F(FaultTest, TimedEstopEndsByItself)
{
  Fault f = fault(FaultType::ESTOP, FaultTrigger::NOW);
  f.duration = 0.5;
  sim.injectFault(f);
  sim.step(0.1);
  EXPECT_TRUE(sim.estopActive());
  sim.step(0.5);
  EXPECT_FALSE(sim.estopActive());
}

TEST(FaultNames, RoundTrip)
{
  for (int i = 0; i <= static_cast<int>(FaultType::ESTOP); ++i)
  {
    FaultType t;
    ASSERT_TRUE(faultTypeFromName(faultTypeName(static_cast<FaultType>(i)), t));
    EXPECT_EQ(static_cast<int>(t), i);
  }
  FaultType t;
  EXPECT_FALSE(faultTypeFromName("NOPE", t));
  EXPECT_STREQ(resultName(ResultCode::MARKERS_NOT_VISIBLE), "MARKERS_NOT_VISIBLE");
}
