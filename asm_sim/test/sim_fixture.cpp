/// @file sim_fixture.cpp
#include "sim_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "asm_planner/goal_parser.h"

namespace asm_sim
{
namespace test
{
asm_planner::GoalSpec loadScenario(const std::string& name)
{
  const auto r =
      asm_planner::parseGoalFile(std::string(ASM_PLANNER_SCENARIOS) + "/" + name + ".yaml");
  EXPECT_TRUE(r.outcome.ok()) << r.outcome.message;
  return r.goal;
}

SimConfig idealConfig()
{
  SimConfig c;
  c.slip_bias_std = 0.0;
  c.slip_noise_std = 0.0;
  c.turn_slip = 0.0;
  c.place_noise = 0.0;
  c.align_residual = 0.0;
  return c;
}

ResultCode run(SimWorld& sim, double max_time)
{
  sim.runUntilDone(0.02, max_time);
  return sim.behaviour().code;
}

ManipulateRequest placeRequest(const SimWorld& sim, int c)
{
  const auto& model = sim.model();
  const auto& comp = model.component(c);
  ManipulateRequest r;
  r.action = ManipulateAction::PLACE;
  r.component = c;
  // Install pose in the structure frame from the world pose of the goal's placement.
  const auto& pl = model.goal().placement;
  const double dx = comp.center[0] - pl.x, dy = comp.center[1] - pl.y;
  const double cy = std::cos(pl.yaw), sy = std::sin(pl.yaw);
  r.pose = {{cy * dx + sy * dy, -sy * dx + cy * dy, comp.center[2], comp.yaw - pl.yaw}};
  for (int n : model.neighbours(c))
    r.connections.push_back(model.component(n).id);
  return r;
}

ResultCode teleportInstall(SimWorld& sim, int c)
{
  const auto& comp = sim.model().component(c);
  sim.resetRobot(comp.pick);
  ManipulateRequest g;
  g.action = ManipulateAction::GRASP;
  g.component = c;
  sim.startManipulate(g);
  if (run(sim) != ResultCode::SUCCESS)
    return sim.behaviour().code;
  sim.resetRobot(comp.approaches[0]);
  sim.startManipulate(placeRequest(sim, c));
  return run(sim);
}

Pose2D fromStart(const SimWorld& sim, double dx, double dy, double yaw)
{
  const Pose2D& s = sim.model().goal().manipulator.start;
  return {s.x + dx, s.y + dy, yaw};
}

double maxDeviation(const std::vector<Pose2D>& points, const std::vector<Pose2D>& polyline)
{
  double worst = 0.0;
  for (const auto& p : points)
  {
    double best = 1e18;
    for (size_t i = 1; i < polyline.size(); ++i)
    {
      const auto& a = polyline[i - 1];
      const auto& b = polyline[i];
      const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
      const double t =
          l2 > 0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(a.x + t * ex - p.x, a.y + t * ey - p.y));
    }
    worst = std::max(worst, best);
  }
  return worst;
}
}  // namespace test
}  // namespace asm_sim
