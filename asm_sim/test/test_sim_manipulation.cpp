/// @file test_sim_manipulation.cpp
/// The manipulator (grasp, place within tolerance, misplacement, connections, return), the
/// crane (brace, reposition, workspace) and the markers (visibility, occlusion, Align).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "asm_sim/plan_requests.h"
#include "sim_fixture.h"

using namespace asm_sim;
using asm_sim::test::loadScenario;

namespace
{
/// A base pose beside the north-east corner of the structure, out of the way of the crane moving
/// it (0.85 m east and 1.05 m north of the corner node's centre, facing east).
Pose2D clearOfTheStructure(const SimWorld& sim)
{
  const auto& m = sim.model();
  double x = -1e9, y = -1e9;
  for (int i = 0; i < m.nodeCount(); ++i)
  {
    x = std::max(x, m.component(i).center[0]);
    y = std::max(y, m.component(i).center[1]);
  }
  return {x + 0.85, y + 1.05, 0.0};
}
}  // namespace

TEST(SimManipulation, GraspNeedsReachAndThePickPose)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const int c = sim.model().indexOf("n0_0");
  ManipulateRequest g;
  g.component = c;
  sim.resetRobot(sim.model().goal().manipulator.start);  // far away from the storage
  sim.startManipulate(g);
  EXPECT_EQ(sim.behaviour().code, ResultCode::GRASP_FAILED);
  EXPECT_NE(sim.behaviour().message.find("beyond reach"), std::string::npos);
  Pose2D near = sim.model().component(c).pick;
  near.yaw += 0.6;  // within reach but turned away from the pick pose
  sim.resetRobot(near);
  sim.startManipulate(g);
  EXPECT_EQ(sim.behaviour().code, ResultCode::GRASP_FAILED) << sim.behaviour().message;
  sim.resetRobot(sim.model().component(c).pick);
  sim.startManipulate(g);
  EXPECT_TRUE(sim.behaviour().running());
  sim.step(1.0);
  EXPECT_NEAR(sim.behaviour().progress, 0.25, 0.01);
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_EQ(sim.carried(), c);
  EXPECT_EQ(sim.component(c).location, ComponentLocation::CARRIED);
  EXPECT_EQ(sim.collision().group(sim.component(c).body), GROUP_ROBOT);
}

TEST(SimManipulation, PlacesWithinToleranceAndConnects)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const auto& m = sim.model();
  const int n0 = m.indexOf("n0_0"), n1 = m.indexOf("n1_0"), b = m.indexOf("bx0_0");
  ASSERT_EQ(test::teleportInstall(sim, n0), ResultCode::SUCCESS) << sim.behaviour().message;
  ASSERT_EQ(test::teleportInstall(sim, n1), ResultCode::SUCCESS) << sim.behaviour().message;
  ASSERT_EQ(test::teleportInstall(sim, b), ResultCode::SUCCESS) << sim.behaviour().message;
  for (int c : {n0, n1, b})
  {
    EXPECT_EQ(sim.component(c).location, ComponentLocation::INSTALLED);
    EXPECT_NEAR(sim.component(c).pose.x, m.component(c).center[0], 1e-9);
    EXPECT_NEAR(sim.component(c).pose.y, m.component(c).center[1], 1e-9);
    EXPECT_NEAR(sim.collision().pose(sim.component(c).body).z, m.component(c).center[2], 1e-9);
  }
  ASSERT_EQ(sim.connections().size(), 2u);
  EXPECT_EQ(sim.connections()[0], std::make_pair(n0, b));
  EXPECT_EQ(sim.connections()[1], std::make_pair(n1, b));
  EXPECT_EQ(sim.carried(), -1);
}

TEST(SimManipulation, MisplacementIsReportedAndStaysVisible)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const int c = sim.model().indexOf("n0_0");
  sim.resetRobot(sim.model().component(c).pick);
  ManipulateRequest g;
  g.component = c;
  sim.startManipulate(g);
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS);
  Pose2D at = sim.model().component(c).approaches[0];
  sim.resetRobot(at);
  at.x += 0.08;  // the robot believes it stands 8 cm further east
  sim.setOdomPose(at);
  sim.startManipulate(test::placeRequest(sim, c));
  EXPECT_EQ(test::run(sim), ResultCode::MISALIGNED);
  EXPECT_NE(sim.behaviour().message.find("from its install pose"), std::string::npos);
  EXPECT_EQ(sim.component(c).location, ComponentLocation::MISPLACED);
  const BodyPose p = sim.collision().pose(sim.component(c).body);
  EXPECT_NEAR(p.x, sim.model().component(c).center[0] - 0.08, 1e-6);
  EXPECT_NEAR(p.y, sim.model().component(c).center[1], 1e-6);
  EXPECT_TRUE(sim.connections().empty());
  // It can be picked up again from where it lies and put right after an odometry fix.
  sim.startManipulate(g);
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  sim.setOdomPose(sim.truePose());
  sim.startManipulate(test::placeRequest(sim, c));
  EXPECT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
}

TEST(SimManipulation, ALiftedComponentPassesOverTheStructure)
{
  for (const double lift : {0.0, 0.8})
  {
    SCOPED_TRACE("carry_height " + std::to_string(lift));
    asm_planner::GoalSpec g = loadScenario("single_square");
    g.manipulator.carry_height = lift;
    SimWorld sim(g, test::idealConfig(), 1);
    const int node = sim.model().indexOf("n0_0");
    ASSERT_EQ(test::teleportInstall(sim, node), ResultCode::SUCCESS);
    const int c = sim.model().indexOf("bx0_1");  // does not join n0_0
    const auto& comp = sim.model().component(c);
    sim.resetRobot(comp.pick);
    ManipulateRequest grasp;
    grasp.component = c;
    sim.startManipulate(grasp);
    ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
    EXPECT_NEAR(sim.component(c).pose.z, lift > 0.0 ? lift + comp.size[2] / 2 : comp.center[2],
                2e-3);
    // The base west of the node, the beam held over it.
    const auto& n = sim.model().component(node);
    const Pose2D over{n.center[0] - g.manipulator.approach_standoff, n.center[1], 0.0};
    const std::vector<int> hits = sim.robotContacts(over);
    const bool hits_node =
        std::find(hits.begin(), hits.end(), sim.component(node).body) != hits.end();
    EXPECT_EQ(hits_node, lift == 0.0);
  }
}

TEST(SimManipulation, ReturnPutsItBackInItsSlot)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const int c = sim.model().indexOf("bx0_1");
  const auto& comp = sim.model().component(c);
  sim.resetRobot(comp.pick);
  ManipulateRequest g;
  g.component = c;
  sim.startManipulate(g);
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS);
  ManipulateRequest r;
  r.action = ManipulateAction::RETURN;
  r.component = c;
  sim.startManipulate(r);
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_EQ(sim.component(c).location, ComponentLocation::STORED);
  EXPECT_NEAR(sim.component(c).pose.x, comp.storage.x, 1e-9);
  EXPECT_NEAR(sim.component(c).pose.y, comp.storage.y, 1e-9);
  EXPECT_EQ(sim.carried(), -1);
}

TEST(SimCrane, BracesRepositionsAndReleases)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const int n0 = sim.model().indexOf("n0_0"), n1 = sim.model().indexOf("n1_0");
  ASSERT_EQ(test::teleportInstall(sim, n0), ResultCode::SUCCESS);
  ASSERT_EQ(test::teleportInstall(sim, n1), ResultCode::SUCCESS);
  sim.resetRobot(clearOfTheStructure(sim));
  sim.startBrace({n0, false});
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_EQ(sim.braced(), n0);
  const BodyPose before = sim.component(n1).pose;
  sim.startReposition({0.2, -0.1});
  sim.step(1.0);
  EXPECT_NEAR(sim.behaviour().progress, 0.1 / std::hypot(0.2, 0.1), 0.02);
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_NEAR(sim.component(n1).pose.x, before.x + 0.2, 1e-9);
  EXPECT_NEAR(sim.component(n1).pose.y, before.y - 0.1, 1e-9);
  EXPECT_NEAR(sim.structurePlacement().x, sim.model().goal().placement.x + 0.2, 1e-9);
  // Later installs follow the moved structure frame.
  const BodyPose w = sim.structureToWorld({{0, 0, 0.5, 0}});
  EXPECT_NEAR(w.x, sim.model().goal().placement.x + 0.2, 1e-9);
  // Every offset is from the placement: the structure does not walk off with each reposition.
  const Pose2D& home = sim.model().goal().placement;
  sim.startReposition({0.2, -0.1});
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_NEAR(sim.structurePlacement().x, home.x + 0.2, 1e-9);
  EXPECT_NEAR(sim.structurePlacement().y, home.y - 0.1, 1e-9);
  sim.startReposition({-0.1, 0.0});
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_NEAR(sim.structurePlacement().x, home.x - 0.1, 1e-9);
  EXPECT_NEAR(sim.structurePlacement().y, home.y, 1e-9);
  EXPECT_NEAR(sim.component(n1).pose.x, before.x - 0.1, 1e-9);
  sim.startBrace({n0, true});
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS);
  EXPECT_EQ(sim.braced(), -1);
}

TEST(SimCrane, FailsOutsideItsWorkspaceAndLimit)
{
  auto goal = loadScenario("single_square");
  {
    // A workspace round the west node n0_0 only: the south row of nodes (n0_0, n1_0) lies
    // 0.15 m inside its south edge, and n1_0, east of n0_0, is outside.
    const asm_planner::AssemblyModel m(goal);
    const auto& c0 = m.component(m.indexOf("n0_0")).center;
    const auto& c1 = m.component(m.indexOf("n1_0")).center;
    ASSERT_GT(c1[0], c0[0] + 0.5);
    ASSERT_NEAR(c1[1], c0[1], 1e-9);
    goal.crane.workspace.min = {{c0[0] - 1.85, c0[1] - 0.15}};
    goal.crane.workspace.max = {{(c0[0] + c1[0]) / 2 - 0.15, c0[1] + 3.85}};
  }
  SimWorld sim(goal, test::idealConfig(), 1);
  const int n0 = sim.model().indexOf("n0_0"), n1 = sim.model().indexOf("n1_0");
  ASSERT_EQ(test::teleportInstall(sim, n0), ResultCode::SUCCESS);
  ASSERT_EQ(test::teleportInstall(sim, n1), ResultCode::SUCCESS);
  sim.resetRobot(clearOfTheStructure(sim));
  sim.startReposition({0.1, 0.0});
  EXPECT_EQ(sim.behaviour().code, ResultCode::BRACE_FAILED);  // nothing braced
  sim.startBrace({n1, false});
  EXPECT_EQ(sim.behaviour().code, ResultCode::BRACE_FAILED);
  EXPECT_NE(sim.behaviour().message.find("outside the crane workspace"), std::string::npos);
  sim.startBrace({sim.model().indexOf("n0_1"), false});  // still in storage
  EXPECT_EQ(sim.behaviour().code, ResultCode::BRACE_FAILED);
  sim.startBrace({n0, false});
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS);
  sim.startReposition({0.0, -0.3});
  EXPECT_EQ(sim.behaviour().code, ResultCode::BRACE_FAILED);
  EXPECT_NE(sim.behaviour().message.find("leave the crane workspace"), std::string::npos);
  sim.startReposition({0.0, 0.6});
  EXPECT_EQ(sim.behaviour().code, ResultCode::BRACE_FAILED);
  EXPECT_NEAR(sim.component(n0).pose.y, sim.model().component(n0).center[1], 1e-12);
}

TEST(SimMarkers, VisibilityFieldOfViewAndOcclusion)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const int c = sim.model().indexOf("n0_0");
  ASSERT_EQ(test::teleportInstall(sim, c), ResultCode::SUCCESS);
  const auto& ctr = sim.model().component(c).center;
  const std::vector<int> all{4 * c, 4 * c + 1, 4 * c + 2, 4 * c + 3};
  // Marker 4c+0 is on the +x face, 4c+1 on the +y face.
  const Marker m0 = sim.marker(4 * c);
  EXPECT_NEAR(m0.position[0], ctr[0] + 0.15, 1e-9);
  EXPECT_NEAR(m0.normal[0], 1.0, 1e-9);
  // From the north-east diagonal, 2.5 m away, facing it: the +x and +y faces.
  sim.resetRobot({ctr[0] + 1.8, ctr[1] + 1.8, -3 * M_PI / 4});
  EXPECT_EQ(sim.visibleMarkers(all), (std::vector<int>{4 * c, 4 * c + 1}));
  // Turned away: out of the field of view.
  sim.resetRobot({ctr[0] + 1.8, ctr[1] + 1.8, M_PI / 4});
  EXPECT_TRUE(sim.visibleMarkers(all).empty());
  // Out of range.
  SimConfig short_sight = test::idealConfig();
  short_sight.camera_range = 1.0;
  SimWorld far(loadScenario("single_square"), short_sight, 1);
  ASSERT_EQ(test::teleportInstall(far, c), ResultCode::SUCCESS);
  far.resetRobot({ctr[0] + 1.8, ctr[1] + 1.8, -3 * M_PI / 4});
  EXPECT_TRUE(far.visibleMarkers(all).empty());
  // A box between camera and component occludes both.
  sim.resetRobot({ctr[0] + 1.8, ctr[1] + 1.8, -3 * M_PI / 4});
  asm_planner::ObstacleSpec box;
  box.id = "screen";
  box.center = {{ctr[0] + 0.8, ctr[1] + 0.8}};
  box.size = {{0.5, 0.5}};
  sim.addObstacle(box);
  EXPECT_TRUE(sim.visibleMarkers(all).empty());
}

TEST(SimMarkers, AlignCorrectsOdometryWhenEnoughAreSeen)
{
  SimConfig cfg = test::idealConfig();
  cfg.align_residual = 0.004;
  SimWorld sim(loadScenario("single_square"), cfg, 1);
  const int c = sim.model().indexOf("n0_0");
  ASSERT_EQ(test::teleportInstall(sim, c), ResultCode::SUCCESS);
  const auto& ctr = sim.model().component(c).center;
  const Pose2D at{ctr[0] + 1.8, ctr[1] + 1.8, -3 * M_PI / 4};
  sim.resetRobot(at);
  sim.setOdomPose({at.x + 0.3, at.y - 0.2, at.yaw + 0.1});
  sim.startAlign({{4 * c, 4 * c + 1, 4 * c + 2}, 2});
  ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
  EXPECT_LT(std::hypot(sim.odomPose().x - at.x, sim.odomPose().y - at.y), 0.03);
  EXPECT_GT(std::hypot(sim.odomPose().x - at.x, sim.odomPose().y - at.y), 0.0);
  // Only one requested marker in view: not enough.
  sim.setOdomPose({at.x + 0.3, at.y, at.yaw});
  sim.startAlign({{4 * c, 4 * c + 2, 4 * c + 3}, 2});
  EXPECT_EQ(test::run(sim), ResultCode::MARKERS_NOT_VISIBLE);
  EXPECT_NEAR(sim.odomPose().x, at.x + 0.3, 1e-12);  // unchanged
}

TEST(SimManipulation, RequestsFromPlanSteps)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const auto& m = sim.model();
  std::vector<int> installed;
  for (const char* id : {"n0_0", "n1_0", "bx0_0"})
  {
    asm_planner::PlanStep step;
    step.component = m.indexOf(id);
    step.approach = 0;
    step.source = installed;
    asm_planner::fillStepParameters(step, m);
    const auto& comp = m.component(step.component);
    sim.resetRobot(comp.pick);
    sim.startManipulate(stepGrasp(step));
    ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
    sim.resetRobot(comp.approaches[0]);
    sim.startManipulate(stepPlace(step));
    ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
    installed.push_back(step.component);
    std::sort(installed.begin(), installed.end());
    EXPECT_EQ(stepAlign(step).markers.size(), 4u * (1 + step.connections.size()));
  }
  EXPECT_EQ(sim.connections().size(), 2u);
  asm_planner::PlanStep none;
  EXPECT_EQ(stepBrace(none).component, -1);
  EXPECT_EQ(stepReposition(none).dx, 0.0);
}
