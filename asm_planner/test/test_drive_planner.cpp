// The drive planner: the margin kept from walls and obstacles, paths round an obstacle (fixed
// candidates, sampling, determinism, the corridor pre-check), escapes from a start in collision,
// the skid-steer lattice's one line through a gap (anywhere, or past observed obstacles only).
#include <gtest/gtest.h>

#include <cmath>

#include "asm_planner/drive_planner.h"
#include "asm_planner/motion_world.h"
#include "motion_test_util.h"

using namespace asm_planner;
using namespace asm_planner::test;

TEST(DrivePlanner, TheMarginFromObstaclesIsNeverGivenUp)
{
  // A barrier across the room with one gap 4 cm wider than the base on each side: a drive that
  // keeps the margin cannot pass, and with ~drive_margin it is not planned at true size either
  // (a drifting base stops in such a gap); without the margin it passes.
  GoalSpec g = lattice(1, 1);
  const Rect room = g.environment.bounds;
  const double gap_y = 9.5, gap = g.manipulator.footprint[1] + 2 * 0.04, x = 4.2;
  const double south = gap_y - 0.5 * gap - room.min[1], north = room.max[1] - gap_y - 0.5 * gap;
  g.environment.obstacles = {box("barrier_s", x, room.min[1] + 0.5 * south, 0.2, south),
                             box("barrier_n", x, room.max[1] - 0.5 * north, 0.2, north)};
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  const Pose2D a{1.5, gap_y, 0.0}, b{7.0, gap_y, 0.0};
  DriveOptions tight;
  DrivePlanner plain(world, tight);
  const DriveResult through = plain.plan(a, b, 7);
  ASSERT_TRUE(through.found) << through.reason;
  EXPECT_TRUE(pathFreeDense(world, through.path));
  DriveOptions margin;
  margin.drive_margin = true;
  DrivePlanner careful(world, margin);
  const DriveResult none = careful.plan(a, b, 7);
  EXPECT_FALSE(none.found);
  EXPECT_FALSE(none.reason.empty());
}

TEST(DrivePlanner, WithoutTightDrivesEveryDriveKeepsTheMarginFromTheStructureToo)
{
  // A barrier across the room whose one gap runs between the installed node n0_0 and a barrier
  // piece: the base passes 4 cm from the node and 10 cm from the piece. With ~drive_margin the
  // drive is planned again at true size against the structure (tight_against_structure, the
  // loop's main evaluator); without (the lattice fallback anywhere) it is not found.
  GoalSpec g = lattice(1, 1);
  const AssemblyModel probe(g);
  const Component& node = probe.component(probe.indexOf("n0_0"));
  const Rect room = g.environment.bounds;
  const double half = 0.5 * node.size[0], width = g.manipulator.footprint[1];
  const double node_gap = 0.04, piece_gap = 0.1;  // below and above DRIVE_MARGIN
  const double west_end = node.center[0] - half,
               east_start = node.center[0] + half + node_gap + width + piece_gap;
  const double y = node.center[1], thick = node.size[1];
  g.environment.obstacles = {
      box("barrier_w", 0.5 * (room.min[0] + west_end), y, west_end - room.min[0], thick),
      box("barrier_e", 0.5 * (east_start + room.max[0]), y, room.max[0] - east_start, thick)};
  const AssemblyModel m(g);
  MotionWorld world(m);
  const std::vector<Word> s = state(m, {"n0_0"});
  WorldScene scene{s.data(), -1, {}};
  scene.stored = false;
  world.setScene(scene);
  const double x = node.center[0] + half + node_gap + 0.5 * width;
  const Pose2D a{x, y - 2.5, 0.5 * M_PI}, b{x, y + 2.5, 0.5 * M_PI};
  ASSERT_TRUE(world.robotFree(a));
  ASSERT_TRUE(world.robotFree(b));
  DriveOptions tight;
  tight.drive_margin = true;
  DrivePlanner loop(world, tight);
  const DriveResult through = loop.plan(a, b, 7);
  ASSERT_TRUE(through.found) << through.reason;
  EXPECT_TRUE(pathFreeDense(world, through.path));
  DriveOptions strict = tight;
  strict.tight_against_structure = false;
  DrivePlanner careful(world, strict);
  const DriveResult none = careful.plan(a, b, 7);
  EXPECT_FALSE(none.found) << none.path.size();
  EXPECT_FALSE(none.reason.empty());
  // Without the node the gap keeps the margin: found either way.
  world.setScene({nullptr, -1, {}, false});
  EXPECT_TRUE(careful.plan(a, b, 7).found);
}

TEST(DrivePlanner, PlansAroundAnObstacle)
{
  GoalSpec g = lattice(1, 1);
  const Pose2D a{1.5, 9.5, 0.0};
  const Pose2D b{7.0, 9.5, 0.0};
  g.environment.obstacles.push_back(box("wall_piece", 4.2, 9.5, 0.4, 2.0));
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  DrivePlanner planner(world);
  ASSERT_FALSE(planner.motionFree(a, b));
  const DriveResult r = planner.plan(a, b, 7);
  ASSERT_TRUE(r.found) << r.reason;
  EXPECT_TRUE(r.sampled);  // no fixed candidate or detour gets past the wall piece
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front().x, a.x);
  EXPECT_EQ(r.path.front().y, a.y);
  EXPECT_EQ(r.path.back().x, b.x);
  EXPECT_EQ(r.path.back().yaw, b.yaw);
  EXPECT_TRUE(pathFreeDense(world, r.path));
  EXPECT_GE(r.length, distance(a, b));
  EXPECT_NEAR(r.length, DrivePlanner::pathLength(r.path), 1e-9);
  EXPECT_GT(r.clearance, 0.0);
  EXPECT_LE(r.clearance, planner.options().clearance_cap);

  // Same query, same seed: the same path, whatever ran before, on this or a fresh planner.
  planner.plan({1.5, 8.5, 1.0}, {7.0, 10.5, -2.0}, 3);
  MotionWorld other_world(m);
  other_world.setScene({nullptr, -1, {}});
  DrivePlanner other(other_world);
  other.plan({7.0, 10.5, 0.5}, {1.5, 8.5, 2.0}, 11);
  for (const DriveResult& again : {planner.plan(a, b, 7), other.plan(a, b, 7)})
  {
    ASSERT_EQ(again.path.size(), r.path.size());
    for (std::size_t i = 0; i < r.path.size(); ++i)
    {
      EXPECT_EQ(again.path[i].x, r.path[i].x);
      EXPECT_EQ(again.path[i].y, r.path[i].y);
      EXPECT_EQ(again.path[i].yaw, r.path[i].yaw);
    }
  }
  // Another seed may give another path, still free.
  EXPECT_TRUE(pathFreeDense(world, planner.plan(a, b, 8).path));

  // Enclosed goal: the corridor pre-check rejects it without sampling.
  g.environment.obstacles = {box("n", 6, 10.2, 3, 0.2), box("s", 6, 7.8, 3, 0.2),
                             box("w", 4.6, 9, 0.2, 2.6), box("e", 7.4, 9, 0.2, 2.6)};
  const AssemblyModel walled(g);
  MotionWorld walled_world(walled);
  walled_world.setScene({nullptr, -1, {}});
  DrivePlanner walled_planner(walled_world);
  const DriveResult none = walled_planner.plan(a, {6.0, 9.0, 0.0}, 1);
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.reason.find("no free corridor"), std::string::npos) << none.reason;
}

TEST(DrivePlanner, EscapesAStartPoseDriftPutInCollision)
{
  // The believed pose 5 cm into a crate at the rear-left corner of the 1.0 x 0.8 m base (at
  // (3, 9.5) facing east it spans x 2.5 .. 3.5, y 9.1 .. 9.9): the robot stopped short of it,
  // its odometry did not. Leaving it takes 0.35 m or more, further than the escape went once.
  GoalSpec g = lattice(1, 1);
  g.environment.obstacles.push_back(box("crate", 2.65, 9.95, 0.4, 0.2));
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  DrivePlanner planner(world);
  const Pose2D start{3.0, 9.5, 0.0}, goal{7.0, 9.5, 0.0};
  ASSERT_FALSE(planner.poseFree(start));
  const DriveResult r = planner.plan(start, goal, 7);
  ASSERT_TRUE(r.found) << r.reason;
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front().x, start.x);
  EXPECT_EQ(r.path.front().y, start.y);
  EXPECT_EQ(r.path.front().yaw, start.yaw);
  // Straight forward along the crate's side (back would slide along it as deep), just far
  // enough, then on: free from the escape's end.
  EXPECT_NEAR(r.path[1].x, 3.35, 1e-9);
  EXPECT_EQ(r.path[1].y, start.y);
  EXPECT_EQ(r.path[1].yaw, start.yaw);
  EXPECT_TRUE(pathFreeDense(world, {r.path.begin() + 1, r.path.end()}));
  EXPECT_NEAR(r.length, DrivePlanner::pathLength(r.path), 1e-9);

  // A post at the front-left corner and a block 3.5 cm behind: no straight move leaves the
  // post (forward slides along it, back meets the block), a turn clockwise in place does
  // (counter-clockwise would swing the corner deeper into the post).
  g.environment.obstacles.back() = box("post", 3.55, 9.95, 0.2, 0.2);
  g.environment.obstacles.push_back(box("block", 2.415, 9.5, 0.1, 0.06));
  const AssemblyModel m2(g);
  MotionWorld world2(m2);
  world2.setScene({nullptr, -1, {}});
  DrivePlanner turner(world2);
  ASSERT_FALSE(turner.poseFree(start));
  const DriveResult t = turner.plan(start, goal, 7);
  ASSERT_TRUE(t.found) << t.reason;
  EXPECT_EQ(t.path[1].x, start.x);
  EXPECT_EQ(t.path[1].y, start.y);
  EXPECT_NEAR(t.path[1].yaw, -M_PI / 12, 1e-9);
  EXPECT_TRUE(pathFreeDense(world2, {t.path.begin() + 1, t.path.end()}));

  // Flush along a rail: every turn swings a corner deeper into it and no straight drive within
  // reach leaves it, so the start is refused with what it collides with.
  g.environment.obstacles = {box("rail", 3.0, 9.95, 3.0, 0.2)};
  const AssemblyModel m3(g);
  MotionWorld world3(m3);
  world3.setScene({nullptr, -1, {}});
  DrivePlanner stuck(world3);
  const DriveResult none = stuck.plan(start, goal, 7);
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.reason.find("start pose (3.00, 9.50) collides with obstacle rail"),
            std::string::npos)
      << none.reason;
}

TEST(DrivePlanner, APathOutOfAStartInCollisionIsCheckedAsAnEscape)
{
  // The base 5 cm into a crate at its rear-left corner (as above): forward and on leaves the
  // crate and is free; a clockwise turn swings that corner deeper into it and is not; from a
  // free start, the first colliding motion is named.
  GoalSpec g = lattice(1, 1);
  g.environment.obstacles.push_back(box("crate", 2.65, 9.95, 0.4, 0.2));
  g.environment.obstacles.push_back(box("post", 6.0, 9.5, 0.3, 0.3));
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  DrivePlanner planner(world);
  const Pose2D start{3.0, 9.5, 0.0};
  ASSERT_FALSE(planner.poseFree(start));
  ASSERT_FALSE(planner.motionFree(start, {3.5, 9.5, 0.0}));  // the strict check refuses it
  EXPECT_EQ(planner.firstCollision({start, {3.5, 9.5, 0.0}, {4.5, 9.5, 0.0}}), 0u);
  EXPECT_EQ(planner.firstCollision({start, {3.0, 9.5, -0.3}}), 1u) << "deeper into the crate";
  EXPECT_EQ(planner.firstCollision({start, {3.5, 9.5, 0.0}, {7.0, 9.5, 0.0}}), 2u)
      << "out of the crate, then into the post";
  EXPECT_EQ(planner.firstCollision({{3.5, 9.5, 0.0}, {4.5, 9.5, 0.0}, {7.0, 9.5, 0.0}}), 2u);
  EXPECT_EQ(planner.firstCollision({{3.5, 9.5, 0.0}, {4.5, 9.5, 0.0}}), 0u);
  // Deeper than escape_overlap (10 cm) is refused at once.
  EXPECT_EQ(planner.firstCollision({{3.0, 9.75, 0.0}, {3.5, 9.75, 0.0}}), 1u);
}

TEST(DrivePlanner, WithTheMarginNoTurnSweepsACornerToAWall)
{
  // Campaign run 28: the robot stood 2 cm from the east wall (a base corner 2 cm off it),
  // facing south-west, and its next drive turned the short way, clockwise, onto a heading
  // west-north-west: the corner's circle (0.64 m) passes 5 mm from the wall. The planner took
  // that at true size; the simulator's base (its believed pose a centimetre off) stopped at
  // once, every time. With the drive margin and DriveOptions::fixed_clearance the planner keeps
  // that much from walls everywhere, and a start closer leaves by a motion that goes no closer.
  GoalSpec g = lattice(1, 1);
  const double wall = g.environment.bounds.max[0];
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.setScene({nullptr, -1, {}});
  const double radius =
      std::hypot(0.5 * g.manipulator.footprint[0], 0.5 * g.manipulator.footprint[1]);
  const Pose2D start{wall - radius - 0.0053, 9.5, -2.248};
  const Pose2D goal{start.x - 1.125, start.y + 0.523, 2.706};
  auto eastmost = [&g](const Pose2D& p)
  {
    const double hl = 0.5 * g.manipulator.footprint[0], hw = 0.5 * g.manipulator.footprint[1];
    return p.x + hl * std::fabs(std::cos(p.yaw)) + hw * std::fabs(std::sin(p.yaw));
  };
  const double start_gap = wall - eastmost(start);
  ASSERT_GT(start_gap, 0.015);
  ASSERT_LT(start_gap, 0.025);

  DrivePlanner plain(world);  // no margin: the short turn, 5 mm from the wall
  const DriveResult tight = plain.plan(start, goal, 7);
  ASSERT_TRUE(tight.found) << tight.reason;
  double closest = 1e9;
  forEachPoseDense(world, tight.path,
                   [&](const Pose2D& p)
                   { return (closest = std::min(closest, wall - eastmost(p))), true; });
  EXPECT_LT(closest, 0.01);

  DriveOptions margin;
  margin.drive_margin = true;
  margin.fixed_clearance = 0.03;
  MotionWorld careful_world(m);
  careful_world.setScene({nullptr, -1, {}});
  DrivePlanner careful(careful_world, margin);
  EXPECT_FALSE(careful.poseFree(start));  // inside the clearance: an escape first
  const DriveResult r = careful.plan(start, goal, 7);
  ASSERT_TRUE(r.found) << r.reason;
  EXPECT_EQ(r.path.front().x, start.x);
  EXPECT_EQ(r.path.back().x, goal.x);
  EXPECT_TRUE(pathFreeDense(world, r.path));
  // No pose nearer the wall than the start; once 3 cm off it, never nearer than 3 cm again.
  bool left = false;
  const bool kept = forEachPoseDense(world, r.path,
                                     [&](const Pose2D& p)
                                     {
                                       const double gap = wall - eastmost(p);
                                       left = left || gap >= margin.fixed_clearance;
                                       return gap >= start_gap - 1e-6 &&
                                              (!left || gap >= margin.fixed_clearance - 1e-3);
                                     });
  EXPECT_TRUE(kept);
  EXPECT_TRUE(left);
}

namespace
{
/// A barrier across the room, 1.5 m thick, with one gap 20 cm wider than a beam (bx0_0) carried
/// crosswise, and the ends of a drive through it 2.4 m either side.
struct OneLineGap
{
  ObstacleSpec west;
  ObstacleSpec east;
  Pose2D a;
  Pose2D b;
};

OneLineGap oneLineGap(const GoalSpec& g)
{
  constexpr double LONG = 1.5;  // the gap's length along the way through (m)
  const AssemblyModel probe(g);
  const Component& beam = probe.component(probe.indexOf("bx0_0"));
  const Rect room = g.environment.bounds;
  const double gap = beam.size[0] + 2 * 0.1, gap_x = 0.5 * (room.min[0] + room.max[0]) + 0.13;
  const double y = 0.5 * (room.min[1] + room.max[1]);
  const double west = gap_x - 0.5 * gap - room.min[0], east = room.max[0] - gap_x - 0.5 * gap;
  return {box("barrier_w", room.min[0] + 0.5 * west, y, west, LONG),
          box("barrier_e", room.max[0] - 0.5 * east, y, east, LONG),
          {gap_x - 1.0, y - 0.5 * LONG - 2.4, 0.5 * M_PI},
          {gap_x + 1.0, y + 0.5 * LONG + 2.4, 0.5 * M_PI}};
}

/// The same drive, bit for bit.
void expectSamePath(const DriveResult& x, const DriveResult& y)
{
  ASSERT_EQ(x.path.size(), y.path.size());
  for (std::size_t i = 0; i < x.path.size(); ++i)
  {
    EXPECT_EQ(x.path[i].x, y.path[i].x);
    EXPECT_EQ(x.path[i].y, y.path[i].y);
    EXPECT_EQ(x.path[i].yaw, y.path[i].yaw);
  }
}
}  // namespace

TEST(DrivePlanner, TheLatticeFindsTheOneLineThroughAGapThatSamplingMisses)
{
  // The gap (oneLineGap): keeping the 8 cm drive margin, the beam passes only driven straight
  // through, square to the barrier and within 3 cm of the gap's middle, a line that
  // RRTConnect's uniform samples miss. The skid-steer lattice search finds it
  // (DriveOptions::lattice_states); an independent dense re-check finds the path free.
  GoalSpec g = lattice(1, 1);
  const OneLineGap gap = oneLineGap(g);
  g.environment.obstacles = {gap.west, gap.east};
  const AssemblyModel m(g);
  MotionWorld world(m);
  const int c = m.indexOf("bx0_0");
  world.setScene({nullptr, c, {c, MotionWorld::carriedYaw(m, c, 0)}});
  ASSERT_TRUE(world.robotFree(gap.a));
  ASSERT_TRUE(world.robotFree(gap.b));
  DriveOptions options;
  options.drive_margin = true;
  options.lattice_states = 600000;
  DriveOptions sampling_only = options;
  sampling_only.lattice_states = 0;
  DrivePlanner rrt(world, sampling_only);
  const DriveResult missed = rrt.plan(gap.a, gap.b, 7);
  EXPECT_FALSE(missed.found) << missed.path.size() << " sampled " << missed.sampled;
  DrivePlanner planner(world, options);
  const DriveResult through = planner.plan(gap.a, gap.b, 7);
  ASSERT_TRUE(through.found) << through.reason;
  EXPECT_TRUE(through.sampled);
  EXPECT_TRUE(pathFreeDense(world, through.path));
  expectSamePath(planner.plan(gap.a, gap.b, 7), through);  // deterministic
}

TEST(DrivePlanner, TheLatticeRescuesOnlyDrivesPastObservedObstacles)
{
  // The gap, one side of it an obstacle observed during execution
  // (DriveOptions::lattice_observed_only, as the re-plan fallback sets it): the lattice's line
  // through it is used. The same gap between two of the goal's own obstacles is not rescued
  // (the loop's drives there are RRTConnect's or none).
  GoalSpec g = lattice(1, 1);
  const OneLineGap gap = oneLineGap(g);
  DriveOptions options;
  options.drive_margin = true;
  options.lattice_states = 600000;
  options.lattice_observed_only = true;

  g.environment.obstacles = {gap.west};
  const AssemblyModel m(g);
  MotionWorld world(m);
  world.addObstacle(gap.east);
  const int c = m.indexOf("bx0_0");
  world.setScene({nullptr, c, {c, MotionWorld::carriedYaw(m, c, 0)}});
  DrivePlanner planner(world, options);
  const DriveResult through = planner.plan(gap.a, gap.b, 7);
  ASSERT_TRUE(through.found) << through.reason;
  EXPECT_TRUE(pathFreeDense(world, through.path));
  expectSamePath(planner.plan(gap.a, gap.b, 7), through);

  g.environment.obstacles = {gap.west, gap.east};
  const AssemblyModel fixed(g);
  MotionWorld fixed_world(fixed);
  fixed_world.setScene({nullptr, c, {c, MotionWorld::carriedYaw(fixed, c, 0)}});
  DrivePlanner fixed_planner(fixed_world, options);
  EXPECT_FALSE(fixed_planner.plan(gap.a, gap.b, 7).found);
  // Without lattice_observed_only the lattice finds it there too (the test above).
  options.lattice_observed_only = false;
  DrivePlanner anywhere(fixed_world, options);
  EXPECT_TRUE(anywhere.plan(gap.a, gap.b, 7).found);
}
