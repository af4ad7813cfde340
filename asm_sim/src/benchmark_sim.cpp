/// @file benchmark_sim.cpp
/// `rosrun asm_sim benchmark_sim [GOAL.yaml] [--dt S] [--seed N] [--ideal] [--align] [--backout
/// M]`: a scripted assembly (per component in goal order: Goto pick pose, grasp, Goto approach
/// pose, install) of the four-square lattice by default. Every Goto follows straight-line
/// waypoints: the holonomic polyline asm_planner's DrivePlanner draws round the current world (the
/// direct segment when it finds none). `--align` adds an Align before each install. Prints each
/// failed behaviour, then the simulated time, the wall time of the simulation alone and the
/// real-time factor. Not a test.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "asm_planner/drive_planner.h"
#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_world.h"
#include "asm_planner/plan.h"
#include "asm_sim/sim_world.h"

using namespace asm_sim;

namespace
{
double g_sim_wall = 0.0;  ///< wall time spent in SimWorld calls (s)

ResultCode runBehaviour(SimWorld& sim, double dt, const char* what, const std::string& id,
                        std::map<std::string, int>& counts)
{
  const auto t0 = std::chrono::steady_clock::now();
  const bool trace = std::getenv("ASM_SIM_BENCH_DEBUG") != nullptr;
  long n = 0;
  while (sim.behaviour().running())
  {
    sim.step(dt);
    if (trace && ++n % 25 == 0 && sim.behaviour().kind == BehaviourKind::GOTO)
      std::printf("    t %.1f truth (%.3f %.3f %.3f) odom (%.3f %.3f %.3f) v %.2f w %.2f\n",
                  sim.time(), sim.truePose().x, sim.truePose().y, sim.truePose().yaw,
                  sim.odomPose().x, sim.odomPose().y, sim.odomPose().yaw, sim.velocity().first,
                  sim.velocity().second);
  }
  g_sim_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const BehaviourState& s = sim.behaviour();
  ++counts[resultName(s.code)];
  if (s.code != ResultCode::SUCCESS)
    std::printf("  %-10s %-6s %s: %s\n", what, id.c_str(), resultName(s.code), s.message.c_str());
  return s.code;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string path = std::string(ASM_PLANNER_SCENARIOS) + "/four_square_lattice.yaml";
  double dt = 0.02;
  uint64_t seed = 0;
  SimConfig config;
  bool align = false;
  double backout = 0.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--dt" && i + 1 < argc)
      dt = std::atof(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--backout" && i + 1 < argc)
      backout = std::atof(argv[++i]);
    else if (a == "--align")
      align = true;
    else if (a == "--ideal")
      config.slip_bias_std = config.slip_noise_std = config.turn_slip = 0.0;
    else if (a == "-h" || a == "--help")
    {
      std::printf(
          "usage: benchmark_sim [GOAL.yaml] [--dt S] [--seed N] [--ideal] [--align] [--backout "
          "M]\n");
      return 0;
    }
    else
      path = a;
  }
  const auto parsed = asm_planner::parseGoalFile(path);
  if (!parsed.outcome.ok())
  {
    for (const auto& e : parsed.errors)
      std::fprintf(stderr, "%s\n", e.str().c_str());
    return 2;
  }
  SimWorld sim(parsed.goal, config, seed);
  const auto& model = sim.model();
  asm_planner::MotionWorld motion(model);
  asm_planner::DrivePlanner drives(motion);
  std::vector<asm_planner::Word> installed_bits((model.size() + 63) / 64, 0);
  double planning = 0.0;
  // Waypoints from the odometry pose to `goal`: the planner's polyline, or the direct segment.
  auto waypoints = [&](const Pose2D& goal, int handled, int carried, int approach, bool* found)
  {
    asm_planner::WorldScene scene;
    scene.installed = installed_bits.data();
    scene.handled = handled;
    if (carried >= 0)
      scene.carried = {carried, asm_planner::MotionWorld::carriedYaw(model, carried, approach)};
    motion.setScene(scene);
    const auto t0 = std::chrono::steady_clock::now();
    // A skid-steer base first backs out straight from where it stands (facing a slot or the
    // structure), when the planner's world says that is free, and plans on from there.
    const Pose2D here = sim.odomPose();
    const Pose2D out{here.x - backout * std::cos(here.yaw), here.y - backout * std::sin(here.yaw),
                     here.yaw};
    const bool back = backout > 0.0 && drives.motionFree(here, out);
    auto r = drives.plan(back ? out : here, goal, 1);
    if (back && r.found)
      r.path.insert(r.path.begin(), here);
    planning += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    *found = r.found;
    if (std::getenv("ASM_SIM_BENCH_DEBUG"))
    {
      std::printf("  drive from (%.2f %.2f %.2f):", sim.odomPose().x, sim.odomPose().y,
                  sim.odomPose().yaw);
      for (const auto& p : r.path)
        std::printf(" (%.2f %.2f %.2f)", p.x, p.y, p.yaw);
      std::printf("\n");
    }
    if (!r.found || r.path.size() < 2)
      return std::vector<Pose2D>{goal};
    return std::vector<Pose2D>(r.path.begin() + 1, r.path.end());
  };
  std::map<std::string, int> counts;
  int installed = 0, unplanned = 0;
  for (int c = 0; c < model.size(); ++c)
  {
    const auto& comp = model.component(c);
    bool found = false;
    // The first approach pose the planner can reach carrying it (from the pick pose).
    int approach = 0;
    for (int k = 0; k < static_cast<int>(comp.approaches.size()); ++k)
    {
      asm_planner::WorldScene scene;
      scene.installed = installed_bits.data();
      scene.handled = c;
      scene.carried = {c, asm_planner::MotionWorld::carriedYaw(model, c, k)};
      motion.setScene(scene);
      if (drives.poseFree(comp.approaches[k]))
      {
        approach = k;
        break;
      }
    }
    GotoRequest to_pick;
    to_pick.waypoints = waypoints(comp.pick, c, -1, 0, &found);
    unplanned += found ? 0 : 1;
    sim.startGoto(to_pick);
    runBehaviour(sim, dt, "goto-pick", comp.id, counts);
    ManipulateRequest grasp;
    grasp.component = c;
    grasp.approach = approach;
    sim.startManipulate(grasp);
    if (runBehaviour(sim, dt, "grasp", comp.id, counts) != ResultCode::SUCCESS)
      continue;
    GotoRequest to_install;
    to_install.waypoints = waypoints(comp.approaches[approach], c, c, approach, &found);
    unplanned += found ? 0 : 1;
    sim.startGoto(to_install);
    runBehaviour(sim, dt, "goto-inst", comp.id, counts);
    if (align)
    {
      AlignRequest a;
      for (int n : model.neighbours(c))
        if (sim.component(n).location == ComponentLocation::INSTALLED)
          for (int k = 0; k < asm_planner::MARKERS_PER_COMPONENT; ++k)
            a.markers.push_back(n * asm_planner::MARKERS_PER_COMPONENT + k);
      sim.startAlign(a);
      runBehaviour(sim, dt, "align", comp.id, counts);
    }
    ManipulateRequest place;
    place.action = ManipulateAction::PLACE;
    place.component = c;
    const auto& pl = model.goal().placement;
    const double dx = comp.center[0] - pl.x, dy = comp.center[1] - pl.y;
    place.pose = {{std::cos(pl.yaw) * dx + std::sin(pl.yaw) * dy,
                   -std::sin(pl.yaw) * dx + std::cos(pl.yaw) * dy, comp.center[2],
                   comp.yaw - pl.yaw}};
    for (int n : model.neighbours(c))
      place.connections.push_back(model.component(n).id);
    sim.startManipulate(place);
    if (runBehaviour(sim, dt, "install", comp.id, counts) == ResultCode::SUCCESS)
    {
      ++installed;
      asm_planner::setBit(installed_bits.data(), c);
    }
    else if (sim.carried() == c)  // could not put it down: open the gripper here
    {
      ManipulateRequest release;
      release.action = ManipulateAction::RELEASE;
      release.component = c;
      sim.startManipulate(release);
      runBehaviour(sim, dt, "release", comp.id, counts);
    }
  }
  const double wall = g_sim_wall;
  std::printf("goal %s: %d of %d components installed, %zu connections\n",
              model.goal().name.c_str(), installed, model.size(), sim.connections().size());
  std::printf("outcomes:");
  for (const auto& kv : counts)
    std::printf(" %s=%d", kv.first.c_str(), kv.second);
  std::printf("\ndrives without a planned path: %d; drive planning %.3f s (not simulation)\n",
              unplanned, planning);
  std::printf(
      "simulated time %.1f s in %ld steps of %.3f s, wall time %.3f s, real-time factor %.0f\n",
      sim.time(), sim.stepCount(), dt, wall, wall > 0 ? sim.time() / wall : 0.0);
  return 0;
}
