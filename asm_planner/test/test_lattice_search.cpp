// The skid-steer lattice search (reachability_internal.h, white box): the bound on changes
// between driving forwards and backwards, and the search from both ends, which ends as soon as
// the smaller end's region is exhausted.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/motion_world.h"
#include "lattice_goal.h"
#include "motion_test_util.h"
#include "reachability_internal.h"

using namespace asm_planner;
using asm_planner::reachability_detail::LatticeSearch;

namespace
{
/// An obstacle box from its corners (test::box takes the centre and the size).
ObstacleSpec wall(const std::string& id, double x0, double y0, double x1, double y1)
{
  return test::box(id, 0.5 * (x0 + x1), 0.5 * (y0 + y1), x1 - x0, y1 - y0);
}

ReachabilityOptions skidSteer()
{
  ReachabilityOptions o;
  o.model = ReachabilityModel::SKID_STEER;
  o.resolution = 0.05;
  o.dock_distance = 0.4;
  o.margin_everywhere = true;
  return o;
}

/// The changes between forwards and backwards along a path of lattice poses; false in `ok` when
/// two consecutive poses are not one lattice move apart (a straight step along the heading or a
/// turn in place to a neighbouring heading).
int reversals(const std::vector<Pose2D>& path, bool& ok)
{
  ok = true;
  int count = 0, last = 0;
  // path: from, the lattice poses, to.
  for (std::size_t k = 2; k + 1 < path.size(); ++k)
  {
    const Pose2D& a = path[k - 1];
    const Pose2D& b = path[k];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double step = std::hypot(dx, dy);
    if (step < 1e-9)
    {
      const double turn = std::fabs(std::remainder(b.yaw - a.yaw, 2.0 * M_PI));
      ok = ok && turn > 0.3 && turn < 0.5;  // 22.5-26.6 degrees
      continue;
    }
    const double along = dx * std::cos(a.yaw) + dy * std::sin(a.yaw);
    ok = ok && std::fabs(std::fabs(along) - step) < 1e-6 && step < 0.12 &&
         std::fabs(b.yaw - a.yaw) < 1e-12;
    const int dir = along > 0.0 ? 1 : 2;
    count += last != 0 && dir != last;
    last = dir;
  }
  return count;
}
}  // namespace

TEST(LatticeSearch, ReversalsAreBoundedAndTheBoundIsKept)
{
  // The base faces the closed end of a corridor too narrow to turn in, and must end facing the
  // closed end of another: it backs out of the first and drives forwards into the second, one
  // change of direction, which no path avoids.
  GoalSpec g = test::latticeGoal(1, 1);
  g.environment.obstacles = {
      wall("c1_south", 4.0, 8.8, 6.2, 9.0), wall("c1_north", 4.0, 10.0, 6.2, 10.2),
      wall("c1_end", 6.0, 9.0, 6.2, 10.0), wall("c2_west", 1.8, 10.8, 2.0, 13.15),
      wall("c2_east", 3.0, 10.8, 3.2, 13.15)};
  const AssemblyModel model(g);
  MotionWorld world(model);
  world.setScene({nullptr, -1, {}});
  const Pose2D from{5.3, 9.5, 0.0}, to{2.5, 12.0, 0.5 * M_PI};
  for (int bound : {0, 1, -1})
  {
    LatticeSearch search(world, skidSteer());
    search.max_reversals_ = bound;
    uint64_t states = 0;
    std::vector<Pose2D> path;
    const bool found = search.connects(from, to, states, path);
    if (bound == 0)
    {
      EXPECT_FALSE(found) << "no path without a change of direction exists";
      continue;
    }
    ASSERT_TRUE(found) << "bound " << bound;
    bool moves = false;
    const int count = reversals(path, moves);
    EXPECT_TRUE(moves) << "consecutive poses one lattice move apart";
    if (bound >= 0)
    {
      EXPECT_LE(count, bound);
    }
    EXPECT_GE(count, 1);
    EXPECT_EQ(path.front().x, from.x);
    EXPECT_EQ(path.back().yaw, to.yaw);
    for (const Pose2D& p : path)
      EXPECT_TRUE(world.robotFree(p)) << p.x << " " << p.y << " " << p.yaw;
  }
}

TEST(LatticeSearch, AnEnclosedGoalEndsTheSearchInsideItsPocket)
{
  // The goal pose stands in a closed box a little larger than the base, the start in the open
  // room. Searched from the start alone, the whole room (some 700,000 lattice states, each a
  // few collision checks) would be explored before the answer; from both ends, the goal's
  // pocket is exhausted within a few hundred.
  GoalSpec g = test::latticeGoal(1, 1);
  const double cx = 5.0, cy = 10.0;
  g.environment.obstacles = {wall("south", cx - 0.8, cy - 0.7, cx + 0.8, cy - 0.5),
                             wall("north", cx - 0.8, cy + 0.5, cx + 0.8, cy + 0.7),
                             wall("west", cx - 0.8, cy - 0.5, cx - 0.6, cy + 0.5),
                             wall("east", cx + 0.6, cy - 0.5, cx + 0.8, cy + 0.5)};
  const AssemblyModel model(g);
  MotionWorld world(model);
  world.setScene({nullptr, -1, {}});
  const Pose2D from{2.0, 7.0, 0.0}, to{cx, cy, 0.0};
  ASSERT_TRUE(world.robotFree(to));
  for (int bound : {2, -1})
  {
    LatticeSearch search(world, skidSteer());
    search.max_reversals_ = bound;
    uint64_t states = 0;
    std::vector<Pose2D> path;
    EXPECT_FALSE(search.connects(from, to, states, path));
    EXPECT_FALSE(search.budget_.exhausted);
    EXPECT_LT(states, 20000u) << "bound " << bound;
    EXPECT_TRUE(path.empty());
  }
}
