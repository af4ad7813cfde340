// ReturnComponent drives on the four squares, planned from where campaign runs left the robot
// wedged: the lattice when no seed finds one, and the structure where a reposition left it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/drive_planner.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/motion_world.h"
#include "motion_test_util.h"
#include "scenario_goal.h"

using namespace asm_planner;

TEST(Replan, AReturnNoSeedFindsIsLookedForOnTheLattice)
{
  // Campaign run 11 (seed 1, with session 18's experimental simulator change): the robot holding
  // by1_1 stopped between the structure's east side and the east wall, 17 components installed, a
  // box in the east storage lane; its ReturnComponent found no path and by1_1 was left in the
  // gripper. Here RRTConnect is given too few iterations to find any drive there, so only the
  // lattice can.
  const GoalSpec goal = test::scenarioGoal("four_square_lattice.yaml");
  const AssemblyModel model(goal);
  const std::vector<Word> state = test::state(
      model, {"n0_0", "bx0_0", "n1_0", "by1_0", "n1_1", "bx0_1", "n0_1", "bx1_1", "n2_1", "by0_1",
              "n0_2", "bx0_2", "n1_2", "bx1_2", "bx1_0", "by2_0", "by0_0"});
  const int carried = model.indexOf("by1_1");
  const Pose2D from{7.5254, 15.9956, 3.1374};
  const Pose2D to = model.component(carried).pick;
  const ObstacleSpec box = test::box("fault_obstacle_0", 6.105, 5.209, 0.3, 0.3);
  EdgeCost drive[2];
  for (const int lattice : {0, 1})
  {
    MotionCostOptions o = motionCostOptions(goal);
    o.drive.drive_margin = true;
    o.drive.max_iterations = 20;
    o.drive.return_lattice_states = lattice ? 2000000 : 0;
    MotionEdgeEvaluator motion(model, o);
    motion.addObstacle(box);
    drive[lattice] = motion.evaluateDrive(state.data(), from, to, carried, {});
  }
  ASSERT_FALSE(drive[0].feasible);
  EXPECT_NE(drive[0].reason.find("RRTConnect"), std::string::npos) << drive[0].reason;
  ASSERT_TRUE(drive[1].feasible) << drive[1].reason;
  const std::vector<Pose2D>& path = drive[1].retrieve_path;
  ASSERT_GE(path.size(), 3u);
  EXPECT_NEAR(path.front().x, from.x, 1e-9);
  EXPECT_NEAR(path.back().x, to.x, 1e-9);
  EXPECT_NEAR(path.back().y, to.y, 1e-9);
  // Every motion of it is free for the robot holding by1_1, checked by a planner of its own.
  MotionWorld world(model);
  world.addObstacle(box);
  world.setScene({state.data(), carried, {carried, MotionWorld::carriedYaw(model, carried, 0)}});
  DrivePlanner check(world);
  for (std::size_t i = 1; i < path.size(); ++i)
    EXPECT_TRUE(check.motionFree(path[i - 1], path[i])) << "motion " << i;
}

TEST(Replan, TheReturnDriveIsPlannedRoundTheStructureWhereARepositionLeftIt)
{
  // Campaign run 11 (seed 1, session 24): n2_1's step repositioned the structure 1.7 cm east,
  // and its carrying drive stopped in the final turn with n2_1 against n2_2. Planned with the
  // structure at its placement and the motions checked at their samples only (as then), the
  // ReturnComponent turned the same way again, into n2_2 where it stands; planned where it
  // stands, it turns the other way. That turn also clipped n2_2 between two samples at the
  // placement: with the sweep check (DriveOptions::sweep_tolerance) the drives planned at the
  // placement and where the structure stands are both free where it stands.
  const GoalSpec goal = test::scenarioGoal("four_square_lattice.yaml");
  const AssemblyModel model(goal);
  const std::vector<Word> state = test::state(
      model, {"bx0_0", "bx0_1", "bx0_2", "bx1_0", "bx1_1", "bx1_2", "by0_0", "by0_1", "by1_0",
              "by1_1", "by2_0", "n0_0", "n0_1", "n0_2", "n1_0", "n1_1", "n1_2", "n2_0", "n2_2"});
  const int carried = model.indexOf("n2_1");
  const Pose2D from{7.2633, 16.1455, 2.3342};
  const Pose2D to = model.component(carried).pick;
  const StructureOffset moved{0.017, 0.0};
  MotionWorld world(model);
  WorldScene scene{state.data(), carried, {carried, MotionWorld::carriedYaw(model, carried, 0)}};
  scene.structure = moved;
  world.setScene(scene);
  DrivePlanner check(world);
  DriveOptions samples_only_options;
  samples_only_options.sweep_tolerance = 0.0;
  DrivePlanner samples_only(world, samples_only_options);
  ASSERT_TRUE(check.poseFree(from));
  for (const double tolerance : {0.0, DriveOptions().sweep_tolerance})
  {
    SCOPED_TRACE(tolerance > 0.0 ? "sweep check" : "samples only");
    MotionCostOptions o = motionCostOptions(goal);
    o.drive.drive_margin = true;
    o.drive.sweep_tolerance = tolerance;
    MotionEdgeEvaluator motion(model, o);
    const EdgeCost at_placement = motion.evaluateDrive(state.data(), from, to, carried, {});
    const EdgeCost where_it_stands = motion.evaluateDrive(state.data(), from, to, carried, moved);
    ASSERT_TRUE(at_placement.feasible) << at_placement.reason;
    ASSERT_TRUE(where_it_stands.feasible) << where_it_stands.reason;
    if (tolerance > 0.0)
    {
      EXPECT_EQ(check.firstCollision(at_placement.retrieve_path), 0u);
    }
    else
    {
      EXPECT_EQ(samples_only.firstCollision(at_placement.retrieve_path), 1u)
          << "the first motion of the drive planned at the placement hits the moved structure";
      EXPECT_EQ(samples_only.firstCollision(where_it_stands.retrieve_path), 0u);
      world.setScene({state.data(), carried, scene.carried});
      EXPECT_EQ(check.firstCollision(at_placement.retrieve_path), 1u)
          << "between two samples it clips n2_2 at the placement too";
      world.setScene(scene);
    }
    EXPECT_EQ(check.firstCollision(where_it_stands.retrieve_path), 0u);
    EXPECT_TRUE(test::pathFreeDense(world, where_it_stands.retrieve_path))
        << "free at every 5 mm of footprint motion too";
    const std::vector<Pose2D>& path = where_it_stands.retrieve_path;
    EXPECT_NEAR(path.front().x, from.x, 1e-9);
    EXPECT_NEAR(distance(path.back(), to), 0.0, 1e-6);

    // Moved back, the evaluator's (reused) worlds stand exactly as before: the same drive.
    const EdgeCost again = motion.evaluateDrive(state.data(), from, to, carried, {});
    ASSERT_EQ(again.retrieve_path.size(), at_placement.retrieve_path.size());
    for (std::size_t i = 0; i < again.retrieve_path.size(); ++i)
      EXPECT_EQ(again.retrieve_path[i].x, at_placement.retrieve_path[i].x);
  }
}
