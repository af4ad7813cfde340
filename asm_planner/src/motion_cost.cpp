#include "motion_cost_impl.h"

namespace asm_planner
{
using namespace motion_detail;

MotionCostOptions motionCostOptions(const GoalSpec& goal)
{
  MotionCostOptions o;
  o.seed = goal.planner.seed;
  return o;
}

Key MotionEdgeEvaluator::Impl::edgeKey(const EdgeQuery& q) const
{
  Key k;
  k.state.assign(q.source, q.source + wordsFor(model));
  k.a = q.component;
  k.b = q.approach;
  k.c = q.from_position;
  return k;
}

std::unique_ptr<Worker> MotionEdgeEvaluator::Impl::acquire()
{
  std::unique_ptr<Worker> w;
  {
    std::lock_guard<std::mutex> lock(pool_mutex);
    if (!idle.empty())
    {
      w = std::move(idle.back());
      idle.pop_back();
    }
  }
  if (!w || w->generation != generation)
  {
    w = std::make_unique<Worker>();
    w->world = std::make_unique<MotionWorld>(model);
    w->planner = std::make_unique<DrivePlanner>(*w->world, options.drive);
    w->generation = generation;
  }
  for (; w->synced < observed.size(); ++w->synced)
    w->world->addObstacle(observed[w->synced]);
  return w;
}

void MotionEdgeEvaluator::Impl::release(std::unique_ptr<Worker> w)
{
  // Back at the goal's placement, where the cached evaluations assume the structure.
  if (w->world->scene().structure != StructureOffset{})
    w->world->setScene(WorldScene{});
  std::lock_guard<std::mutex> lock(pool_mutex);
  idle.push_back(std::move(w));
}

DriveResult MotionEdgeEvaluator::Impl::drive(Worker& w, const Key& key, const Pose2D& from,
                                             const Pose2D& to, const WorldScene& scene)
{
  {
    std::lock_guard<std::mutex> lock(cache_mutex);
    auto it = drives.find(key);
    if (it != drives.end())
      return it->second;
  }
  // The seed is a function of the drive's key only: independent of the evaluation order.
  const uint32_t seed = static_cast<uint32_t>(mix(KeyHash()(key), options.seed) >> 16);
  w.world->setScene(scene);
  DriveResult d = w.planner->plan(from, to, seed);
  std::lock_guard<std::mutex> lock(cache_mutex);
  drives.emplace(key, d);
  return d;
}

DriveResult MotionEdgeEvaluator::Impl::poseDrive(Worker& w, const Pose2D& from, const Pose2D& to,
                                                 const WorldScene& scene, int64_t salt,
                                                 bool returning)
{
  uint64_t h = options.seed;
  for (double v : {from.x, from.y, from.yaw, to.x, to.y, to.yaw})
    h = mix(h, std::llround(v * 1e6));
  w.world->setScene(scene);
  const auto seed = static_cast<uint32_t>(mix(h, salt) >> 16);
  return returning ? w.planner->planReturn(from, to, seed) : w.planner->planOneOff(from, to, seed);
}

EdgeCost MotionEdgeEvaluator::Impl::compute(const EdgeQuery& q, Worker& w, bool& sampled,
                                            bool bound_only)
{
  const GoalSpec& goal = model.goal();
  const int c = q.component;
  const Component& comp = model.component(c);
  const Pose2D& approach = comp.approaches[q.approach];
  const CarriedComponent carried{c, MotionWorld::carriedYaw(model, c, q.approach)};
  MotionWorld& world = *w.world;
  DrivePlanner& planner = *w.planner;
  EdgeCost e;
  e.manipulation = goal.planner.manipulation_cost;
  auto fail = [&e](const char* subtask, const std::string& why)
  {
    e.feasible = false;
    e.failed_subtask = subtask;
    e.reason = std::string(subtask) + ": " + why;
    return e;
  };
  // Blocked by something other than a stored component: more structure cannot clear it.
  auto lasting = [&world](int hit)
  { return hit >= 0 && world.objects()[hit].kind != WorldObjectKind::STORED; };
  auto collision = [&world](const Pose2D& p)
  {
    if (!inside(p, world.model().goal().environment.bounds))
      return std::string("is outside the room");
    bool by_carried = false;
    const int hit = world.robotCollision(p, &by_carried);
    return std::string(by_carried ? "(the carried component) " : "") + "collides with " +
           (hit >= 0 ? world.objects()[hit].name : std::string("?"));
  };

  // Where the structure stands: at the placement in a search's (cached) evaluations; from where
  // the robot stopped, where the last reposition left it, and for the installation where this
  // step's reposition puts it.
  const std::vector<Word> words(q.source, q.source + wordsFor(model));
  e.reposition = repositionStep(model, words.data(), c, options.misalignment);
  const StructureOffset now = q.from_pose ? q.structure : StructureOffset{};
  const StructureOffset installing =
      q.from_pose && e.reposition.needed ? StructureOffset{e.reposition.dx, e.reposition.dy} : now;

  // InstallComponent at the approach pose.
  WorldScene install_scene{words.data(), c, carried};
  install_scene.structure = installing;
  world.setScene(install_scene);
  const std::string approach_text =
      "approach pose " + std::to_string(q.approach) + " of " + comp.id + " at " + at(approach);
  if (!planner.poseFree(approach))
  {
    const bool outside = !inside(approach, goal.environment.bounds);
    fail("InstallComponent", approach_text + " " + collision(approach));
    e.lasting = outside || lasting(world.robotCollision(approach));
    return e;
  }
  const double reach = std::hypot(comp.center[0] - approach.x, comp.center[1] - approach.y);
  if (reach > goal.manipulator.reach + geometry::EPS)
  {
    fail("InstallComponent", comp.id + " is " + fmt(reach) + " m from " + approach_text +
                                 ", beyond the manipulator's reach " + fmt(goal.manipulator.reach) +
                                 " m");
    e.lasting = true;
    return e;
  }
  const int hit = world.boxCollision(world.installedBox(c), false);
  if (hit >= 0)
  {
    fail("InstallComponent", comp.id + " installed at (" + fmt(comp.center[0]) + ", " +
                                 fmt(comp.center[1]) + ") collides with " +
                                 world.objects()[hit].name);
    e.lasting = lasting(hit);
    return e;
  }

  // Crane steps.
  const Rect& workspace = goal.crane.workspace;
  e.brace = braceStep(model, words.data(), c);
  if (e.brace.needed && !inside(e.brace.hook, workspace))
    return fail("BraceStructure", "the hook point " + at(e.brace.hook) +
                                      " holding the free end of " +
                                      model.component(e.brace.component).id +
                                      " is outside the crane workspace " + rectText(workspace));
  if (e.reposition.needed)
  {
    Rect moved = structureBounds(model, words.data(), c);
    for (int k = 0; k < 2; ++k)
    {
      const double d = k == 0 ? e.reposition.dx : e.reposition.dy;
      moved.min[k] += d;
      moved.max[k] += d;
    }
    if (!geometry::inside(moved, workspace))
      return fail("RepositionStructure", "moving the structure by (" + fmt(e.reposition.dx) + ", " +
                                             fmt(e.reposition.dy) + ") m to close the cell at " +
                                             model.component(e.reposition.component).id +
                                             " puts its bounds " + rectText(moved) +
                                             " outside the crane workspace " + rectText(workspace));
  }

  // RetrieveComponent: drive to the pick pose (the component still in its slot, an obstacle like
  // every other stored one: the robot stops approach_standoff short of it), then lift.
  WorldScene retrieve_scene{words.data(), -1, {}};
  retrieve_scene.structure = now;
  const WorldScene& carry_scene = install_scene;
  if (bound_only)
  {
    // Everything but the drives: straight lines instead of paths, and the clearance at the
    // drives' end poses (every path's clearance is at most that: its end poses are sampled).
    const bool held = q.carrying && q.from_pose;
    const Pose2D from = q.from_pose ? *q.from_pose : positionPose(model, q.from_position);
    const double cap = options.drive.clearance_cap;
    double clearance = cap;
    world.setScene(retrieve_scene);
    if (!held)
    {
      if (!planner.poseFree(comp.pick))
        return fail("RetrieveComponent", "pick pose of " + comp.id + " at " + at(comp.pick) + " " +
                                             collision(comp.pick));
      clearance = std::min(clearance, world.clearance(comp.pick, cap));
      if (q.from_position != ANY_POSITION || q.from_pose)
        clearance = std::min(clearance, world.clearance(from, cap));
    }
    world.setScene(carry_scene);
    if (!held && !planner.poseFree(comp.pick))
      return fail("RetrieveComponent", "lifting " + comp.id + " at its pick pose " + at(comp.pick) +
                                           ": " + collision(comp.pick));
    clearance = std::min(clearance, world.clearance(approach, cap));
    if (held)
    {
      clearance = std::min(clearance, world.clearance(from, cap));
      e.drive_to_install = distance(from, approach);
    }
    else
    {
      e.drive_to_storage = q.from_position == ANY_POSITION && !q.from_pose
                               ? proxy.retrieveLowerBound(ANY_POSITION, c)
                               : distance(from, comp.pick);
      e.drive_to_install = distance(comp.pick, approach);
    }
    if (q.from_position == ANY_POSITION && !q.from_pose)
      clearance = cap;  // the start of the drive is unknown
    e.clearance = clearance;
    e.cost = e.drive_to_storage + e.drive_to_install + e.manipulation;
    e.cost += options.clearance_weight * std::max(0.0, options.clearance_soft - clearance);
    if (e.brace.needed)
      e.cost += options.brace_cost;
    if (e.reposition.needed)
      e.cost += options.reposition_cost;
    e.cost = std::max(0.0, e.cost * (1.0 - 1e-12));  // rounding must not lift it above the truth
    return e;
  }
  world.setScene(retrieve_scene);
  double clearance = options.drive.clearance_cap;
  if (q.carrying && q.from_pose)
  {
    // Repair after RetrieveComponent: the robot holds the component where it stopped.
  }
  else if (q.from_pose)
  {
    const Pose2D& from = *q.from_pose;
    const DriveResult d = poseDrive(w, from, comp.pick, retrieve_scene, c);
    if (!d.found)
      return fail("RetrieveComponent", "no path from " + at(from) + " to the pick pose of " +
                                           comp.id + " at " + at(comp.pick) + " (" + d.reason +
                                           ")");
    e.retrieve_path = d.path;
    e.drive_to_storage = d.length;
    clearance = std::min(clearance, d.clearance);
  }
  else if (q.from_position == ANY_POSITION)
  {
    e.drive_to_storage = proxy.retrieveLowerBound(ANY_POSITION, c);  // GeometricProxyCost's
    if (!planner.poseFree(comp.pick))
      return fail("RetrieveComponent",
                  "pick pose of " + comp.id + " at " + at(comp.pick) + " " + collision(comp.pick));
  }
  else
  {
    const Pose2D from = positionPose(model, q.from_position);
    const DriveResult d =
        drive(w, Key{words, RETRIEVE_DRIVE, q.from_position, c}, from, comp.pick, retrieve_scene);
    if (!d.found)
      return fail("RetrieveComponent", "no path from " + at(from) + " to the pick pose of " +
                                           comp.id + " at " + at(comp.pick) + " (" + d.reason +
                                           ")");
    sampled = sampled || d.sampled;
    e.retrieve_path = d.path;
    e.drive_to_storage = d.length;
    clearance = std::min(clearance, d.clearance);
  }
  const bool held = q.carrying && q.from_pose;
  world.setScene(carry_scene);
  if (!held && !planner.poseFree(comp.pick))
    return fail("RetrieveComponent", "lifting " + comp.id + " at its pick pose " + at(comp.pick) +
                                         ": " + collision(comp.pick));

  // InstallComponent: the carrying drive.
  const Pose2D carry_from = held ? *q.from_pose : comp.pick;
  // The drive cache holds drives round the structure at its placement.
  const bool one_off = held || installing != StructureOffset{};
  const DriveResult d =
      one_off ? poseDrive(w, carry_from, approach, carry_scene, -1 - q.approach)
              : drive(w, Key{words, CARRY_DRIVE, c, q.approach}, comp.pick, approach, carry_scene);
  if (!d.found)
  {
    fail("InstallComponent",
         "no path carrying " + comp.id + " from " +
             (held ? std::string("where the robot stopped ") : std::string("its pick pose ")) +
             at(carry_from) + " to " + approach_text + " (" + d.reason + ")");
    if (q.lasting && !one_off)
    {
      // Lasting only when the drive is not found with the stored components gone either: more
      // structure empties slots, which could open a way through the storage.
      WorldScene open = carry_scene;
      open.stored = false;
      const DriveResult o =
          drive(w, Key{words, OPEN_CARRY_DRIVE, c, q.approach}, comp.pick, approach, open);
      e.lasting = !o.found;
    }
    return e;
  }
  sampled = sampled || d.sampled;
  e.install_path = d.path;
  e.drive_to_install = d.length;
  e.clearance = std::min(clearance, d.clearance);

  // Same summation order as GeometricProxyCost, penalties last: never below the proxy cost.
  e.cost = e.drive_to_storage + e.drive_to_install + e.manipulation;
  e.cost += options.clearance_weight * std::max(0.0, options.clearance_soft - e.clearance);
  if (e.brace.needed)
    e.cost += options.brace_cost;
  if (e.reposition.needed)
    e.cost += options.reposition_cost;
  return e;
}

}  // namespace asm_planner
