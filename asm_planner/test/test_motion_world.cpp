// The motion evaluator's collision world (MotionWorld): its broad phase against FCL pair by
// pair, the walls, obstacles, storage and structure it counts, the structure offset, and the
// drive margin kept from walls and obstacles only (the costs: test_motion.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "asm_planner/assembly_model.h"
#include "asm_planner/motion_world.h"
#include "motion_test_util.h"

using namespace asm_planner;
using namespace asm_planner::test;

namespace
{
/// A world box as an FCL object, its sides grown by `grow` (negative: shrunk), as MotionWorld
/// builds its boxes.
fcl::CollisionObjectd fclBox(const WorldBox& b, double grow)
{
  auto shape =
      std::make_shared<fcl::Boxd>(std::max(0.01, b.length + 2.0 * grow),
                                  std::max(0.01, b.width + 2.0 * grow), std::max(0.01, b.height));
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = fcl::Vector3d(b.x, b.y, 0.5 * b.height);
  return fcl::CollisionObjectd(shape, t);
}

bool fclCollide(const WorldBox& a, double grow, const WorldBox& b)
{
  fcl::CollisionObjectd oa = fclBox(a, grow);
  fcl::CollisionObjectd ob = fclBox(b, 0.0);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&ob, &oa, request, result) != 0;
}
}  // namespace

TEST(MotionWorld, BroadPhaseAnswersAsEveryPairAskedOfFcl)
{
  // MotionWorld's own broad phase (a grid of planar AABBs) against asking FCL about every
  // counted object, at random poses in the room and beyond its walls (where the grid clamps).
  GoalSpec g = lattice(2, 2);
  g.environment.obstacles.push_back(box("crate", 3.0, 6.3, 0.6, 0.6));
  const AssemblyModel m(g);
  MotionWorld world(m);
  const std::vector<Word> s = state(m, {"n0_0", "n1_0", "n0_1", "bx0_0", "by0_0"});
  const int beam = m.indexOf("bx1_1");
  const CarriedComponent carried{beam, MotionWorld::carriedYaw(m, beam, 0)};
  world.setScene({s.data(), beam, carried});
  const std::vector<int>& touching = m.neighbours(beam);
  const Rect& room = g.environment.bounds;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(room.min[0] - 1.0, room.max[0] + 1.0);
  std::uniform_real_distribution<double> uy(room.min[1] - 1.0, room.max[1] + 1.0);
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI);
  int hits = 0, frees = 0, carried_only = 0;
  for (const bool wide : {false, true})
  {
    world.setWide(wide);
    const double grow = wide ? DRIVE_MARGIN : 0.0;
    for (int n = 0; n < 3000; ++n)
    {
      const Pose2D p{ux(rng), uy(rng), uyaw(rng)};
      int base = -1, load = -1;
      double nearest = 1.0;
      for (std::size_t i = 0; i < world.objects().size(); ++i)
      {
        if (!world.counts(static_cast<int>(i)))
          continue;
        const WorldObject& o = world.objects()[i];
        if (base < 0 && fclCollide(world.robotBox(p), grow, o.box))
          base = static_cast<int>(i);
        const bool joins =
            o.kind == WorldObjectKind::INSTALLED &&
            std::find(touching.begin(), touching.end(), o.component) != touching.end();
        if (load < 0 && !joins &&
            fclCollide(world.carriedBox(p, carried), wide ? grow : -CARRY_MARGIN, o.box))
          load = static_cast<int>(i);
        if (!wide)
        {
          fcl::CollisionObjectd robot = fclBox(world.robotBox(p), 0.0);
          fcl::CollisionObjectd other = fclBox(o.box, 0.0);
          fcl::DistanceRequestd request;
          fcl::DistanceResultd result;
          nearest =
              std::min(nearest, std::max(0.0, fcl::distance(&other, &robot, request, result)));
        }
      }
      const int expected = base < 0 ? load : load < 0 ? base : std::min(base, load);
      bool by_carried = false;
      ASSERT_EQ(world.robotCollision(p, &by_carried), expected)
          << "wide " << wide << " at (" << p.x << ", " << p.y << ", " << p.yaw << ")";
      EXPECT_EQ(by_carried, base < 0 && load >= 0);
      EXPECT_EQ(world.robotFree(p), expected < 0);
      if (!wide)
      {
        EXPECT_NEAR(world.clearance(p, 1.0), nearest, 1e-9);
      }
      (expected < 0 ? frees : hits)++;
      carried_only += base < 0 && load >= 0;
    }
  }
  // The poses met both answers, and the carried beam on its own.
  EXPECT_GT(hits, 500);
  EXPECT_GT(frees, 500);
  EXPECT_GT(carried_only, 50);
}

TEST(MotionWorld, WallsObstaclesStorageAndStructure)
{
  GoalSpec g = lattice(1, 1);
  g.environment.obstacles.push_back(box("crate", 3.0, 6.3, 0.6, 0.6));  // storage / structure
  const AssemblyModel m(g);
  MotionWorld world(m);
  const Rect& room = g.environment.bounds;

  world.setScene({nullptr, -1, {}});
  EXPECT_TRUE(world.robotFree(g.manipulator.start));
  bool by_carried = true;
  const int wall = world.robotCollision({room.min[0] + 0.2, 8.0, 0.0}, &by_carried);
  ASSERT_GE(wall, 0);
  EXPECT_EQ(world.objects()[wall].name, "wall west");
  EXPECT_FALSE(by_carried);
  const int crate = world.robotCollision({3.0, 6.3, 0.3});
  ASSERT_GE(crate, 0);
  EXPECT_EQ(world.objects()[crate].name, "obstacle crate");
  // Clearance to the west wall: the box's west face is 0.3 m from it.
  EXPECT_NEAR(world.clearance({room.min[0] + 0.8, 8.0, 0.0}, 1.0), 0.3, 1e-6);
  EXPECT_EQ(world.clearance({room.min[0] + 0.8, 8.0, 0.0}, 0.2), 0.2);

  // A structure component counts only once installed.
  const Component& n = m.component(m.indexOf("n0_0"));
  const Pose2D on_node{n.center[0], n.center[1], 0.0};
  EXPECT_TRUE(world.robotFree(on_node));
  const std::vector<Word> s = state(m, {"n0_0"});
  world.setScene({s.data(), -1, {}});
  const int hit = world.robotCollision(on_node);
  ASSERT_GE(hit, 0);
  EXPECT_EQ(world.objects()[hit].name, "structure component n0_0");

  // A stored component counts while it lies in storage and is not the one being handled.
  const Component& beam = m.component(m.indexOf("bx0_0"));
  const Pose2D on_slot{beam.storage.x, beam.storage.y + 0.45, 0.0};  // clear of the south wall
  world.setScene({nullptr, -1, {}});
  const int stored = world.robotCollision(on_slot);
  ASSERT_GE(stored, 0);
  EXPECT_EQ(world.objects()[stored].name, "stored component bx0_0");
  world.setScene({nullptr, beam.index, {}});
  EXPECT_TRUE(world.robotFree(on_slot));
  const std::vector<Word> installed = state(m, {"bx0_0"});
  world.setScene({installed.data(), -1, {}});
  EXPECT_TRUE(world.robotFree(on_slot));

  // The carried component sits approach_standoff ahead and collides on its own.
  const CarriedComponent carried{beam.index, MotionWorld::carriedYaw(m, beam.index, 0)};
  world.setScene({nullptr, beam.index, carried});
  const Pose2D facing_crate{3.0 - g.manipulator.approach_standoff, 6.3, 0.0};
  const int carried_hit = world.robotCollision(facing_crate, &by_carried);
  ASSERT_GE(carried_hit, 0);
  EXPECT_EQ(world.objects()[carried_hit].name, "obstacle crate");
  EXPECT_TRUE(by_carried);

  // Observed obstacles count from the moment they are added.
  const Pose2D p{5.0, 9.0, 0.0};
  world.setScene({nullptr, -1, {}});
  EXPECT_TRUE(world.robotFree(p));
  world.addObstacle(box("seen", 5.0, 9.0, 0.2, 0.2));
  world.setScene({nullptr, -1, {}});
  const int seen = world.robotCollision(p);
  ASSERT_GE(seen, 0);
  EXPECT_EQ(world.objects()[seen].name, "observed obstacle seen");
}

TEST(MotionWorld, TheStructureOffsetMovesTheInstalledComponentsOnly)
{
  GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  MotionWorld world(m);
  const Component& n = m.component(m.indexOf("n0_0"));
  const std::vector<Word> s = state(m, {"n0_0"});
  // The robot's base just east of the node, 1 cm clear of it.
  const double gap = 0.01;
  const Pose2D beside{n.center[0] + 0.5 * n.size[0] + 0.5 * g.manipulator.footprint[0] + gap,
                      n.center[1], 0.0};
  WorldScene scene{s.data(), -1, {}};
  world.setScene(scene);
  ASSERT_TRUE(world.robotFree(beside));

  // Where a reposition left the structure 2 cm east, the node stands in the way.
  scene.structure = StructureOffset{0.02, 0.0};
  world.setScene(scene);
  const int hit = world.robotCollision(beside);
  ASSERT_GE(hit, 0);
  EXPECT_EQ(world.objects()[hit].name, "structure component n0_0");
  EXPECT_NEAR(world.objects()[hit].box.x, n.center[0] + 0.02, 1e-12);
  // 2 cm west, it is further off; walls, obstacles and storage never move.
  scene.structure = StructureOffset{-0.02, 0.0};
  world.setScene(scene);
  EXPECT_TRUE(world.robotFree(beside));
  EXPECT_NEAR(world.clearance(beside, 1.0), gap + 0.02, 1e-6);
  for (const WorldObject& o : world.objects())
  {
    if (o.kind != WorldObjectKind::STORED)
      continue;
    EXPECT_EQ(o.box.x, m.component(o.component).storage.x) << o.name;
  }

  // Back at the placement (the default scene), as before.
  world.setScene({s.data(), -1, {}});
  EXPECT_TRUE(world.robotFree(beside));
  EXPECT_NEAR(world.clearance(beside, 1.0), gap, 1e-6);
}

TEST(MotionWorld, WideFixedOnlyKeepsTheMarginFromWallsAndObstaclesOnly)
{
  GoalSpec g = lattice(1, 1);
  const AssemblyModel probe(g);
  const Component& node = probe.component(probe.indexOf("n0_0"));
  const double half_width = 0.5 * g.manipulator.footprint[1];
  // A crate 2 m east of n0_0, and the robot (facing east) 4 cm north of each.
  g.environment.obstacles.push_back(
      box("crate", node.center[0] + 2.0, node.center[1] - 2.0, 0.3, 0.3));
  const AssemblyModel m(g);
  MotionWorld world(m);
  const std::vector<Word> s = state(m, {"n0_0"});
  world.setScene({s.data(), -1, {}});
  const double gap = 0.04;  // below DRIVE_MARGIN
  const Pose2D by_node{node.center[0], node.center[1] + 0.15 + half_width + gap, 0.0};
  const Pose2D by_crate{node.center[0] + 2.0, node.center[1] - 2.0 + 0.15 + half_width + gap, 0.0};
  for (const Pose2D& p : {by_node, by_crate})
    EXPECT_TRUE(world.robotFree(p));
  world.setWide(true);
  EXPECT_FALSE(world.robotFree(by_node));
  EXPECT_FALSE(world.robotFree(by_crate));
  world.setWideFixedOnly(true);
  EXPECT_TRUE(world.robotFree(by_node));  // the structure at true size
  const int hit = world.robotCollision(by_crate);
  ASSERT_GE(hit, 0);
  EXPECT_EQ(world.objects()[hit].name, "obstacle crate");
  // True size still holds against everything.
  const Pose2D on_node{node.center[0], node.center[1], 0.0};
  const int on = world.robotCollision(on_node);
  ASSERT_GE(on, 0);
  EXPECT_EQ(world.objects()[on].name, "structure component n0_0");
  world.setWide(false);
  world.setWideFixedOnly(false);
  EXPECT_TRUE(world.robotFree(by_crate));
}
