// The drive planner's sweep check (DriveOptions::sweep_tolerance): MotionWorld's inflated query
// shapes, a turn whose corner clips a box between two samples (and the path validator on it),
// and, over many random motions
// past random boxes, that what motionFree() accepts overlaps nothing by more than the tolerance
// and that it accepts every motion that is free all along.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "asm_planner/drive_planner.h"
#include "asm_planner/motion_world.h"
#include "asm_planner/plan_validator.h"
#include "motion_test_util.h"

using namespace asm_planner;
using namespace asm_planner::test;

namespace
{
/// Calls f at every pose of the motion a -> b (the planner's own interpolation) with at most
/// `step` of footprint travel between two, both ends included; false when f returns false.
template <typename F>
bool everyPose(const DrivePlanner& planner, const Pose2D& a, const Pose2D& b, double step, F f)
{
  const PreparedMotion m = planner.prepare(a, b);
  const int n = planner.steps(m, step);
  for (int i = 0; i <= n; ++i)
    if (!f(planner.interpolate(m, static_cast<double>(i) / n)))
      return false;
  return true;
}

/// True when the robot grown by `inflation` (negative: shrunk) is free at `p`; the world is
/// left at true size.
bool freeGrown(MotionWorld& world, const Pose2D& p, double inflation)
{
  world.setInflation(inflation);
  const bool free = world.robotFree(p);
  world.setInflation(0.0);
  return free;
}

/// True when the robot grown by `inflation` (negative: shrunk) is free at every pose of a -> b
/// every 0.2 mm of footprint travel.
bool denseFree(MotionWorld& world, const DrivePlanner& planner, const Pose2D& a, const Pose2D& b,
               double inflation)
{
  return everyPose(planner, a, b, 2e-4,
                   [&](const Pose2D& p) { return freeGrown(world, p, inflation); });
}
}  // namespace

TEST(SweepCheck, InflationGrowsTheBaseAndTheCarriedComponent)
{
  GoalSpec g = lattice(1, 1);
  const Rect room = g.environment.bounds;
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  // The base facing east, its front 2 cm from the east wall.
  const double half = 0.5 * g.manipulator.footprint[0];
  const Pose2D p{room.max[0] - half - 0.02, 0.5 * (room.min[1] + room.max[1]), 0.0};
  EXPECT_TRUE(freeGrown(world, p, 0.0));
  EXPECT_TRUE(freeGrown(world, p, 0.019));
  EXPECT_FALSE(freeGrown(world, p, 0.021));
  EXPECT_TRUE(world.robotFree(p)) << "back at true size";
  // 5 mm into the wall: free only shrunk by more than that.
  const Pose2D in{p.x + 0.025, p.y, 0.0};
  EXPECT_FALSE(freeGrown(world, in, 0.0));
  EXPECT_FALSE(freeGrown(world, in, -0.004));
  EXPECT_TRUE(freeGrown(world, in, -0.006));

  // Carrying a component: its box grows too. Facing south, the base far from the walls, the
  // component's far side 2 cm from the south wall (3 cm for its query box, shrunk by
  // CARRY_MARGIN so that it may touch what it is installed against).
  const int c = 0;
  const WorldBox box = world.carriedBox({0.0, 0.0, 0.0}, {c, 0.0});
  world.setScene({nullptr, c, {c, 0.0}, false});  // storage rows line the walls
  const double reach = box.x + 0.5 * box.length;  // ahead of the base centre, at yaw 0
  const Pose2D south{0.5 * (room.min[0] + room.max[0]), room.min[1] + reach + 0.02, -M_PI_2};
  ASSERT_TRUE(freeGrown(world, south, 0.0));
  EXPECT_TRUE(freeGrown(world, south, 0.025));
  EXPECT_FALSE(freeGrown(world, south, 0.035));
}

namespace
{
/// A turn in place of the base (a -> b, 90 degrees) past a 2 cm post that the turn's samples
/// miss and some pose between two of them overlaps by more than `depth_beyond`.
struct ClippedTurn
{
  GoalSpec goal;
  Pose2D a, b;
  double phi = 0.0, depth = 0.0;
};

/// Looks along the arc of the base's front-left corner for such a post: a box whose inner
/// corner points at the base centre, `depth` inside the corner's arc. false when none is found.
bool findClippedTurn(double depth_beyond, ClippedTurn& out)
{
  const GoalSpec g = lattice(1, 1);
  const Rect room = g.environment.bounds;
  const Pose2D a{0.5 * (room.min[0] + room.max[0]), room.min[1] + 2.0, 0.0};
  const Pose2D b{a.x, a.y, M_PI_2};
  const double radius = 0.5 * std::hypot(g.manipulator.footprint[0], g.manipulator.footprint[1]);
  const double corner = std::atan2(g.manipulator.footprint[1], g.manipulator.footprint[0]);
  for (int k = 0; k < 400; ++k)
  {
    const double phi = corner + 0.2 + 0.001 * k;  // the corner's direction part way round
    for (double depth : {0.003, 0.004, 0.006})
    {
      const double r = radius - depth + 0.01 * M_SQRT2;
      GoalSpec gg = g;
      ObstacleSpec o = box("post", a.x + r * std::cos(phi), a.y + r * std::sin(phi), 0.02, 0.02);
      o.yaw = phi + M_PI_4;
      gg.environment.obstacles = {o};
      const AssemblyModel m(gg);
      MotionWorld world(m);
      world.setScene({nullptr, -1, {}});
      DriveOptions samples_only;
      samples_only.sweep_tolerance = 0.0;
      const DrivePlanner old_check(world, samples_only);
      if (!world.robotFree(a) || !world.robotFree(b) || !old_check.motionFree(a, b))
        continue;
      if (denseFree(world, old_check, a, b, -depth_beyond))
        continue;
      out = {gg, a, b, phi, depth};
      return true;
    }
  }
  return false;
}
}  // namespace

TEST(SweepCheck, ATurnClippingABoxBetweenSamplesIsNotFree)
{
  // Clear of every 4 cm sample but more than 1.2 mm into a pose between two of them: the
  // samples alone accept the turn (the check the planner had), the sweep check refuses it.
  ClippedTurn turn;
  ASSERT_TRUE(findClippedTurn(0.0012, turn)) << "no box placement clipped between samples";
  RecordProperty("phi", std::to_string(turn.phi));
  RecordProperty("depth", std::to_string(turn.depth));
  const AssemblyModel m(turn.goal);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  const DrivePlanner planner(world);
  EXPECT_FALSE(planner.motionFree(turn.a, turn.b)) << "phi " << turn.phi << " depth " << turn.depth;
}

TEST(SweepCheck, ThePathValidatorRefusesATurnClippingABoxBetweenItsSamples)
{
  // The independent path check (validatePlanPaths, planar boxes) applies the same principle
  // with its own geometry: the clipped turn as a setup drive is refused naming the post; the
  // same turn with the post 5 mm further out passes.
  ClippedTurn turn;
  ASSERT_TRUE(findClippedTurn(0.002, turn));
  Plan plan;
  SetupTask drive;
  drive.type = "ReturnComponent";
  drive.path = {turn.a, turn.b};
  plan.setup = {drive};
  const Outcome refused = validatePlanPaths(AssemblyModel(turn.goal), plan);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.message.find("hits obstacle post"), std::string::npos) << refused.message;
  // The overlap it allows is the planner's (plan --sweep-tolerance): the post's corner is
  // turn.depth inside the arc, so allowing 1 mm more than that lets the turn through.
  const Outcome allowed =
      validatePlanPaths(AssemblyModel(turn.goal), plan, 0.05, true, 1.5, turn.depth + 0.001);
  EXPECT_TRUE(allowed.ok()) << allowed.message;
  GoalSpec clear = turn.goal;
  ObstacleSpec& post = clear.environment.obstacles.front();
  post.center[0] += (turn.depth + 0.005) * std::cos(turn.phi);
  post.center[1] += (turn.depth + 0.005) * std::sin(turn.phi);
  const Outcome passed = validatePlanPaths(AssemblyModel(clear), plan);
  EXPECT_TRUE(passed.ok()) << passed.message;
}

TEST(SweepCheck, AcceptedMotionsOverlapNothingBeyondTheTolerance)
{
  // Random motions (turns and short drives, holonomic and skid-steer, with and without a
  // carried component) among random boxes. Whatever motionFree() accepts overlaps nothing by
  // more than sweep_tolerance at any pose (the robot shrunk by it is free every 0.2 mm); and
  // every motion free all along with 0.1 mm to spare is accepted.
  GoalSpec g = lattice(1, 1);
  const Rect room = g.environment.bounds;
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double cx = 0.5 * (room.min[0] + room.max[0]), cy = room.min[1] + 2.5;
  for (int k = 0; k < 30; ++k)
  {
    // Posts mostly: a beam's corner turning past one is where samples miss the most.
    const double size = k % 3 == 0 ? 0.3 : 0.03;
    ObstacleSpec o = box("b" + std::to_string(k), cx - 2.5 + 5.0 * u(rng), cy - 1.5 + 3.0 * u(rng),
                         0.02 + size * u(rng), 0.02 + size * u(rng));
    o.yaw = M_PI * u(rng);
    g.environment.obstacles.push_back(o);
  }
  const AssemblyModel m(g);
  MotionWorld world(m);
  int accepted = 0, refused = 0, refused_by_sweep = 0;
  for (bool skid : {true, false})
  {
    DriveOptions options;
    options.skid_steer = skid;
    DriveOptions samples_only = options;
    samples_only.sweep_tolerance = 0.0;
    const double tolerance = options.sweep_tolerance;
    int motions = 0;
    for (int i = 0; i < 40000 && motions < 400; ++i)
    {
      const bool carrying = i % 3 == 0;
      world.setScene(carrying ? WorldScene{nullptr, 0, {0, 0.3 * u(rng)}} : WorldScene{});
      const DrivePlanner planner(world, options);
      const DrivePlanner old_check(world, samples_only);
      const Pose2D a{cx - 1.5 + 3.0 * u(rng), cy - 1.0 + 2.0 * u(rng), M_PI * (2.0 * u(rng) - 1.0)};
      const double len = 0.3 * u(rng), dir = 2.0 * M_PI * u(rng);
      const Pose2D b{a.x + len * std::cos(dir), a.y + len * std::sin(dir),
                     std::remainder(a.yaw + M_PI * (2.0 * u(rng) - 1.0), 2.0 * M_PI)};
      if (!world.robotFree(a) || !world.robotFree(b))
        continue;
      ++motions;
      const bool free = planner.motionFree(a, b);
      if (free)
      {
        ++accepted;
        EXPECT_TRUE(old_check.motionFree(a, b));
        EXPECT_TRUE(denseFree(world, planner, a, b, -tolerance - 1e-9))
            << "accepted motion " << i << (skid ? " skid-steer" : " holonomic");
      }
      else
      {
        ++refused;
        refused_by_sweep += old_check.motionFree(a, b) ? 1 : 0;
        EXPECT_FALSE(denseFree(world, planner, a, b, 1e-4))
            << "refused motion " << i << (skid ? " skid-steer" : " holonomic");
      }
    }
  }
  // The random set exercises both outcomes, and motions only the sweep check refuses.
  EXPECT_GT(accepted, 100);
  EXPECT_GT(refused, 100);
  EXPECT_GT(refused_by_sweep, 0);
  RecordProperty("refused_by_sweep", refused_by_sweep);
  std::printf("accepted %d refused %d (by the sweep check alone %d)\n", accepted, refused,
              refused_by_sweep);
}
