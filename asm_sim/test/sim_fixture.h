/// @file sim_fixture.h
/// Helpers shared by the asm_sim tests: scenario goals, an ideal (slip-free) configuration,
/// scripted installation by teleporting the base, and path deviation.
#pragma once

#include <string>
#include <vector>

#include "asm_sim/sim_world.h"

namespace asm_sim
{
namespace test
{
/// A goal of asm_planner/scenarios (NAME.yaml); fails the test when it does not parse.
asm_planner::GoalSpec loadScenario(const std::string& name);
/// No slip, no noise: the ground truth follows the odometry exactly.
SimConfig idealConfig();
/// Runs the current behaviour to its end with 20 ms steps (at most `max_time` s).
ResultCode run(SimWorld& sim, double max_time = 120.0);
/// Teleports to the pick pose of `c`, grasps it, teleports to approach 0 and installs it.
ResultCode teleportInstall(SimWorld& sim, int c);
/// The install request of component `c` (structure frame, as a plan step carries it).
ManipulateRequest placeRequest(const SimWorld& sim, int c);
/// The pose `dx`, `dy` (world axes) from the goal's robot start, with yaw `yaw`. The motion
/// tests drive on the free floor round the start, so they follow the scenario's layout.
Pose2D fromStart(const SimWorld& sim, double dx, double dy, double yaw);
/// Largest distance of the points from the polyline.
double maxDeviation(const std::vector<Pose2D>& points, const std::vector<Pose2D>& polyline);
}  // namespace test
}  // namespace asm_sim
