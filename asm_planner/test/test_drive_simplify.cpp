// The drive planner's simplified sampled paths: every piece of them stays drivable.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "asm_planner/drive_planner.h"
#include "asm_planner/motion_world.h"
#include "scenario_goal.h"

using namespace asm_planner;

TEST(DrivePlanner, SampledPathsSurviveTheirSimplification)
{
  // Carrying each beam of the four-square lattice out of its storage column to each approach
  // pose needs RRTConnect for most; PathSimplifier's shortcuts used to leave an eighth of those
  // paths blocked (cut off the skid-steer motions, or checked backwards), and the drive failed.
  const GoalSpec goal = test::scenarioGoal("four_square_lattice.yaml");
  const AssemblyModel m(goal);
  MotionWorld world(m);
  DrivePlanner planner(world);
  int sampled = 0;
  for (const Component& c : m.components())
  {
    if (c.kind != ComponentKind::BEAM)
      continue;
    for (int a = 0; a < m.approachCount(); ++a)
    {
      world.setScene({nullptr, c.index, {c.index, MotionWorld::carriedYaw(m, c.index, a)}});
      const DriveResult r = planner.plan(c.pick, c.approaches[a], 1000u + 7u * c.index + a);
      EXPECT_EQ(r.reason.find("re-check"), std::string::npos)
          << c.id << " " << a << ": " << r.reason;
      if (!r.found)
        continue;
      sampled += r.sampled ? 1 : 0;
      for (std::size_t i = 1; i < r.path.size(); ++i)
        EXPECT_TRUE(planner.motionFree(r.path[i - 1], r.path[i])) << c.id << " " << a << " " << i;
    }
  }
  EXPECT_GE(sampled, 8);  // the test exercises the simplifier
}
