#include "asm_planner/motion_cost.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>

#include "geometry2d.h"

namespace asm_planner
{
namespace
{
int wordsFor(const AssemblyModel& model)
{
  return (model.size() + 63) / 64;
}

std::string fmt(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string at(const Pose2D& p)
{
  return "(" + fmt(p.x) + ", " + fmt(p.y) + ")";
}

std::string rectText(const Rect& r)
{
  return "[" + fmt(r.min[0]) + ", " + fmt(r.max[0]) + "] x [" + fmt(r.min[1]) + ", " +
         fmt(r.max[1]) + "]";
}

bool inside(const Pose2D& p, const Rect& r)
{
  return p.x >= r.min[0] - geometry::EPS && p.x <= r.max[0] + geometry::EPS &&
         p.y >= r.min[1] - geometry::EPS && p.y <= r.max[1] + geometry::EPS;
}

/// Cache key: a state and three small integers.
struct Key
{
  std::vector<Word> state;
  int a = 0;
  int b = 0;
  int c = 0;
  bool operator==(const Key& o) const
  {
    return a == o.a && b == o.b && c == o.c && state == o.state;
  }
};

uint64_t mix(uint64_t h, int64_t v)
{
  h ^= static_cast<uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return (h ^ (h >> 31)) * 0xd6e8feb86659fd93ull;
}

struct KeyHash
{
  std::size_t operator()(const Key& k) const
  {
    uint64_t h = hashState(k.state.data(), static_cast<int>(k.state.size()));
    for (int v : {k.a, k.b, k.c})
      h = mix(h, v);
    return static_cast<std::size_t>(h);
  }
};

/// Kinds of drive keys (Key::a).
constexpr int RETRIEVE_DRIVE = 0;  // b: from_position, c: component
constexpr int CARRY_DRIVE = 1;     // b: component, c: approach

struct EdgeEntry
{
  EdgeCost cost;
  bool sampled = false;  // a drive came from RRTConnect (depends on the whole world)
};

struct Worker
{
  std::unique_ptr<MotionWorld> world;
  std::unique_ptr<DrivePlanner> planner;
  std::size_t synced = 0;  // observed obstacles already added to `world`
  unsigned generation = 0;
};

bool pathNear(const std::vector<Pose2D>& path, geometry::Vec2 p, double d)
{
  for (std::size_t i = 1; i < path.size(); ++i)
    if (geometry::pointSegmentDistance(p, {path[i - 1].x, path[i - 1].y}, {path[i].x, path[i].y}) <
        d)
      return true;
  return false;
}

template <typename Map, typename Pred>
std::size_t eraseIf(Map& map, Pred pred)
{
  std::size_t n = 0;
  for (auto it = map.begin(); it != map.end();)
  {
    if (pred(it->first, it->second))
    {
      it = map.erase(it);
      ++n;
    }
    else
      ++it;
  }
  return n;
}

}  // namespace

MotionCostOptions motionCostOptions(const GoalSpec& goal)
{
  MotionCostOptions o;
  o.seed = goal.planner.seed;
  return o;
}

struct MotionEdgeEvaluator::Impl
{
  Impl(const AssemblyModel& m, const MotionCostOptions& o) : model(m), options(o), proxy(m) {}

  /// The evaluation, or with `bound_only` its cheap lower bound (see MotionEdgeEvaluator::bound).
  EdgeCost compute(const EdgeQuery& q, Worker& w, bool& sampled, bool bound_only = false);
  DriveResult drive(Worker& w, const Key& key, const Pose2D& from, const Pose2D& to,
                    const WorldScene& scene);
  /// A drive from an arbitrary pose (repair, re-plan): not cached, seeded from its poses.
  DriveResult poseDrive(Worker& w, const Pose2D& from, const Pose2D& to, const WorldScene& scene,
                        int64_t salt);
  std::unique_ptr<Worker> acquire();
  void release(std::unique_ptr<Worker> w);
  Key edgeKey(const EdgeQuery& q) const;

  const AssemblyModel& model;
  MotionCostOptions options;
  GeometricProxyCost proxy;
  double max_radius = 0.0;
  /// Per component: the clearance penalty every edge installing it pays at least (its drives
  /// pass its pick pose, whose clearance can only shrink as the structure grows).
  std::vector<double> pick_penalty;

  mutable std::shared_mutex world_mutex;  // shared: evaluations; exclusive: obstacle changes
  std::vector<ObstacleSpec> observed;
  unsigned generation = 0;

  std::mutex pool_mutex;
  std::vector<std::unique_ptr<Worker>> idle;

  mutable std::mutex cache_mutex;
  std::unordered_map<Key, EdgeEntry, KeyHash> edges;
  std::unordered_map<Key, DriveResult, KeyHash> drives;
  uint64_t hits = 0;
  uint64_t evaluations = 0;
  std::vector<double> durations_ms;
};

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
                                                 const WorldScene& scene, int64_t salt)
{
  uint64_t h = options.seed;
  for (double v : {from.x, from.y, from.yaw, to.x, to.y, to.yaw})
    h = mix(h, std::llround(v * 1e6));
  w.world->setScene(scene);
  return w.planner->plan(from, to, static_cast<uint32_t>(mix(h, salt) >> 16));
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
  auto collision = [&world](const Pose2D& p)
  {
    if (!inside(p, world.model().goal().environment.bounds))
      return std::string("is outside the room");
    bool by_carried = false;
    const int hit = world.robotCollision(p, &by_carried);
    return std::string(by_carried ? "(the carried component) " : "") + "collides with " +
           (hit >= 0 ? world.objects()[hit].name : std::string("?"));
  };

  // InstallComponent at the approach pose.
  const std::vector<Word> words(q.source, q.source + wordsFor(model));
  world.setScene({words.data(), c, carried});
  const std::string approach_text =
      "approach pose " + std::to_string(q.approach) + " of " + comp.id + " at " + at(approach);
  if (!planner.poseFree(approach))
    return fail("InstallComponent", approach_text + " " + collision(approach));
  const double reach = std::hypot(comp.center[0] - approach.x, comp.center[1] - approach.y);
  if (reach > goal.manipulator.reach + geometry::EPS)
    return fail("InstallComponent", comp.id + " is " + fmt(reach) + " m from " + approach_text +
                                        ", beyond the manipulator's reach " +
                                        fmt(goal.manipulator.reach) + " m");
  const int hit = world.boxCollision(world.installedBox(c), false);
  if (hit >= 0)
    return fail("InstallComponent", comp.id + " installed at (" + fmt(comp.center[0]) + ", " +
                                        fmt(comp.center[1]) + ") collides with " +
                                        world.objects()[hit].name);

  // Crane steps.
  const Rect& workspace = goal.crane.workspace;
  e.brace = braceStep(model, words.data(), c);
  if (e.brace.needed && !inside(e.brace.hook, workspace))
    return fail("BraceStructure", "the hook point " + at(e.brace.hook) +
                                      " holding the free end of " +
                                      model.component(e.brace.component).id +
                                      " is outside the crane workspace " + rectText(workspace));
  e.reposition = repositionStep(model, words.data(), c, options.misalignment);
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

  // RetrieveComponent: drive to the pick pose (the component still in its slot), then lift.
  const WorldScene retrieve_scene{words.data(), c, {}};
  const WorldScene carry_scene{words.data(), c, carried};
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
  const DriveResult d =
      held ? poseDrive(w, carry_from, approach, carry_scene, -1 - q.approach)
           : drive(w, Key{words, CARRY_DRIVE, c, q.approach}, comp.pick, approach, carry_scene);
  if (!d.found)
    return fail(
        "InstallComponent",
        "no path carrying " + comp.id + " from " +
            (held ? std::string("where the robot stopped ") : std::string("its pick pose ")) +
            at(carry_from) + " to " + approach_text + " (" + d.reason + ")");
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

MotionEdgeEvaluator::MotionEdgeEvaluator(const AssemblyModel& model)
    : MotionEdgeEvaluator(model, motionCostOptions(model.goal()))
{
}

MotionEdgeEvaluator::MotionEdgeEvaluator(const AssemblyModel& model,
                                         const MotionCostOptions& options)
    : impl_(new Impl(model, options))
{
  std::unique_ptr<Worker> w = impl_->acquire();
  impl_->max_radius = w->world->maxFootprintRadius();
  for (const Component& c : model.components())
  {
    w->world->setScene(WorldScene{nullptr, c.index, {}});
    const double clear = w->world->clearance(c.pick, options.drive.clearance_cap);
    impl_->pick_penalty.push_back(options.clearance_weight *
                                  std::max(0.0, options.clearance_soft - clear));
  }
  impl_->release(std::move(w));
}

MotionEdgeEvaluator::~MotionEdgeEvaluator() = default;

EdgeCost MotionEdgeEvaluator::evaluate(const EdgeQuery& query)
{
  const auto t0 = std::chrono::steady_clock::now();
  if (query.from_pose)
  {
    // Repair / re-plan from where the robot stopped: a one-off, not cached.
    std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
    std::unique_ptr<Worker> w = impl_->acquire();
    bool sampled = false;
    EdgeCost e = impl_->compute(query, *w, sampled);
    impl_->release(std::move(w));
    std::lock_guard<std::mutex> lock(impl_->cache_mutex);
    ++impl_->evaluations;
    return e;
  }
  Key key = impl_->edgeKey(query);
  {
    std::lock_guard<std::mutex> lock(impl_->cache_mutex);
    auto it = impl_->edges.find(key);
    if (it != impl_->edges.end())
    {
      ++impl_->hits;
      return it->second.cost;
    }
  }
  // Held until the entry is stored, so that no obstacle change slips in between.
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  bool sampled = false;
  EdgeCost e = impl_->compute(query, *w, sampled);
  impl_->release(std::move(w));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  impl_->edges.emplace(std::move(key), EdgeEntry{e, sampled});
  ++impl_->evaluations;
  impl_->durations_ms.push_back(ms);
  return e;
}

EdgeCost MotionEdgeEvaluator::bound(const EdgeQuery& query)
{
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  bool sampled = false;
  EdgeCost e = impl_->compute(query, *w, sampled, true);
  impl_->release(std::move(w));
  return e;
}

double MotionEdgeEvaluator::stateLowerBound(const Word* state) const
{
  return impl_->options.brace_cost * bracesStillNeeded(impl_->model, state);
}

double MotionEdgeEvaluator::lowerBound(int component) const
{
  return impl_->proxy.lowerBound(component) + impl_->pick_penalty[component];
}

double MotionEdgeEvaluator::retrieveLowerBound(int from_position, int component) const
{
  return impl_->proxy.retrieveLowerBound(from_position, component);
}

double MotionEdgeEvaluator::installLowerBound(int component) const
{
  return impl_->proxy.installLowerBound(component) + impl_->pick_penalty[component];
}

double MotionEdgeEvaluator::retrieveLowerBoundFromPose(const Pose2D& pose, int component) const
{
  return impl_->proxy.retrieveLowerBoundFromPose(pose, component);
}

EdgeCost MotionEdgeEvaluator::evaluateDrive(const Word* state, const Pose2D& from, const Pose2D& to,
                                            int carried)
{
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  const std::vector<Word> words(state, state + wordsFor(impl_->model));
  WorldScene scene{words.data(), carried, {}};
  if (carried >= 0)
    scene.carried = CarriedComponent{carried, MotionWorld::carriedYaw(impl_->model, carried, 0)};
  const DriveResult d = impl_->poseDrive(*w, from, to, scene, -100);
  impl_->release(std::move(w));
  EdgeCost e;
  e.feasible = d.found;
  if (!d.found)
  {
    e.failed_subtask = "ReturnComponent";
    e.reason = "no path from " + at(from) + " to " + at(to) + " (" + d.reason + ")";
    return e;
  }
  e.retrieve_path = d.path;
  e.drive_to_storage = d.length;
  e.clearance = d.clearance;
  e.cost = d.length;
  return e;
}

std::size_t MotionEdgeEvaluator::addObstacle(const ObstacleSpec& obstacle)
{
  std::unique_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  ObstacleSpec o = obstacle;
  if (o.id.empty())
    o.id = "observed" + std::to_string(impl_->observed.size());
  impl_->observed.push_back(o);
  const geometry::Vec2 centre{o.center[0], o.center[1]};
  const double size = 0.5 * std::hypot(o.size[0], o.size[1]) + 1e-6;
  const double near = size + impl_->max_radius + impl_->options.drive.clearance_cap;
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  std::size_t dropped =
      eraseIf(impl_->edges,
              [&](const Key& k, const EdgeEntry& entry)
              {
                const EdgeCost& e = entry.cost;
                const Component& comp = impl_->model.component(k.a);
                return !e.feasible || entry.sampled || pathNear(e.retrieve_path, centre, near) ||
                       pathNear(e.install_path, centre, near) ||
                       geometry::norm(centre - geometry::Vec2{comp.center[0], comp.center[1]}) <
                           size + 0.5 * std::hypot(comp.size[0], comp.size[1]);
              });
  dropped += eraseIf(impl_->drives, [&](const Key&, const DriveResult& d)
                     { return !d.found || d.sampled || pathNear(d.path, centre, near); });
  return dropped;
}

std::size_t MotionEdgeEvaluator::clearObstacles()
{
  std::unique_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  impl_->observed.clear();
  ++impl_->generation;  // workers rebuild their worlds
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  const std::size_t dropped = impl_->edges.size() + impl_->drives.size();
  impl_->edges.clear();
  impl_->drives.clear();
  return dropped;
}

std::vector<ObstacleSpec> MotionEdgeEvaluator::observedObstacles() const
{
  std::shared_lock<std::shared_mutex> lock(impl_->world_mutex);
  return impl_->observed;
}

std::size_t MotionEdgeEvaluator::cacheSize() const
{
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  return impl_->edges.size();
}

std::size_t MotionEdgeEvaluator::driveCacheSize() const
{
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  return impl_->drives.size();
}

uint64_t MotionEdgeEvaluator::cacheHits() const
{
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  return impl_->hits;
}

uint64_t MotionEdgeEvaluator::evaluations() const
{
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  return impl_->evaluations;
}

double MotionEdgeEvaluator::medianEvaluationMs() const
{
  std::vector<double> d;
  {
    std::lock_guard<std::mutex> lock(impl_->cache_mutex);
    d = impl_->durations_ms;
  }
  if (d.empty())
    return 0.0;
  auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  if (d.size() % 2 == 1)
    return *mid;
  return 0.5 * (*mid + *std::max_element(d.begin(), mid));
}

void MotionEdgeEvaluator::clearCache()
{
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  impl_->edges.clear();
  impl_->drives.clear();
}

const MotionCostOptions& MotionEdgeEvaluator::options() const
{
  return impl_->options;
}

}  // namespace asm_planner
