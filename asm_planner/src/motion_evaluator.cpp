// MotionEdgeEvaluator's public side: the edge cache, observed obstacles, bounds, statistics.
#include "motion_cost_impl.h"

#include "asm_planner/reachability.h"

namespace asm_planner
{
using namespace motion_detail;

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
    // Without the component itself: a lower bound of the clearance penalty at the pick pose.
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
    // An impassable edge evaluated without asking whether for good is evaluated again when
    // asked (its drives come from the drive cache).
    if (it != impl_->edges.end() &&
        !(query.lasting && !it->second.cost.feasible && !it->second.lasting_known))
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
  impl_->edges.insert_or_assign(std::move(key), EdgeEntry{e, sampled, query.lasting});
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
                                            int carried, const StructureOffset& structure)
{
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  const std::vector<Word> words(state, state + wordsFor(impl_->model));
  WorldScene scene{words.data(), carried, {}};
  scene.structure = structure;
  if (carried >= 0)
    scene.carried = CarriedComponent{carried, MotionWorld::carriedYaw(impl_->model, carried, 0)};
  const DriveResult d = impl_->poseDrive(*w, from, to, scene, -100, carried >= 0);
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

bool MotionEdgeEvaluator::pickReachable(const Word* state, const Pose2D& from, int component)
{
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  const std::vector<Word> words(state, state + wordsFor(impl_->model));
  WorldScene scene{words.data(), component, {}};
  scene.stored = false;
  w->world->setScene(scene);
  const bool reachable = w->planner->connected(from, impl_->model.component(component).pick);
  impl_->release(std::move(w));
  return reachable;
}

std::string MotionEdgeEvaluator::installBlocked(int component)
{
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  WorldScene scene{nullptr, component, {}};
  scene.stored = false;
  w->world->setScene(scene);
  const int hit = w->world->boxCollision(w->world->installedBox(component), false);
  const std::string what = hit >= 0 ? w->world->objects()[hit].name : std::string();
  impl_->release(std::move(w));
  return hit >= 0 ? "where it is installed it collides with " + what : std::string();
}

std::string MotionEdgeEvaluator::installUnreachable(const Word* state)
{
  ReachabilityQuery query;
  query.obstacles = observedObstacles();
  if (query.obstacles.empty())
    return {};  // the goal's world, where the first plan installed everything
  for (int c = 0; c < impl_->model.size(); ++c)
    if (testBit(state, c))
      query.installed.push_back(c);
  // A budget of a few seconds: a proof that is not found in time is not given.
  ReachabilityOptions options;
  options.max_states = 4000000;
  const ReachabilityResult r = checkInstallable(impl_->model, query, options);
  return r.outcome.code == StatusCode::INFEASIBLE ? r.outcome.message : std::string();
}

EdgeCost MotionEdgeEvaluator::evaluateRetrace(const Word* state, const Pose2D& from,
                                              const std::vector<Pose2D>& drive, int carried,
                                              int approach, const StructureOffset& structure)
{
  EdgeCost e;
  e.feasible = false;
  e.failed_subtask = "ReturnComponent";
  const int n = impl_->model.size();
  if (carried < 0 || carried >= n || approach < 0 ||
      approach >= static_cast<int>(impl_->model.component(carried).approaches.size()))
  {
    e.reason = "no carried component or approach to retrace with";
    return e;
  }
  const std::vector<Pose2D> path = retracePath(from, drive, impl_->options.drive.max_reverse);
  if (path.size() < 2)
  {
    e.reason = "no drive to retrace";
    return e;
  }
  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  std::unique_ptr<Worker> w = impl_->acquire();
  const std::vector<Word> words(state, state + wordsFor(impl_->model));
  WorldScene scene{words.data(), carried, {}};
  scene.carried =
      CarriedComponent{carried, MotionWorld::carriedYaw(impl_->model, carried, approach)};
  scene.structure = structure;
  w->world->setScene(scene);
  // The robot stopped against what it touched: the way back out starts in collision.
  const std::size_t bad = w->planner->firstCollision(path);
  const double clearance =
      bad ? 0.0 : w->planner->pathClearance(path, impl_->options.drive.clearance_cap);
  impl_->release(std::move(w));
  if (bad)
  {
    e.reason = "back along the carrying drive: the motion " + at(path[bad - 1]) + " -> " +
               at(path[bad]) + " collides";
    return e;
  }
  e.feasible = true;
  e.failed_subtask.clear();
  e.retrieve_path = path;
  e.drive_to_storage = DrivePlanner::pathLength(path);
  e.clearance = clearance;
  e.cost = e.drive_to_storage;
  return e;
}

std::size_t MotionEdgeEvaluator::addObstacle(const ObstacleSpec& obstacle)
{
  std::unique_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  auto same = [&obstacle](const ObstacleSpec& k)
  {
    auto near = [](double a, double b) { return std::abs(a - b) <= 1e-6; };
    return near(k.center[0], obstacle.center[0]) && near(k.center[1], obstacle.center[1]) &&
           near(k.size[0], obstacle.size[0]) && near(k.size[1], obstacle.size[1]) &&
           near(k.yaw, obstacle.yaw);
  };
  if (std::any_of(impl_->observed.begin(), impl_->observed.end(), same))
    return 0;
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
                if (!e.feasible)
                  return false;
                return entry.sampled || pathNear(e.retrieve_path, centre, near) ||
                       pathNear(e.install_path, centre, near) ||
                       geometry::norm(centre - geometry::Vec2{comp.center[0], comp.center[1]}) <
                           size + 0.5 * std::hypot(comp.size[0], comp.size[1]);
              });
  dropped += eraseIf(impl_->drives, [&](const Key&, const DriveResult& d)
                     { return d.found && (d.sampled || pathNear(d.path, centre, near)); });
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

LatticeFallback::LatticeFallback(const AssemblyModel& model, const MotionCostOptions& base,
                                 uint64_t states, bool anywhere)
{
  MotionCostOptions mo = base;
  mo.drive.lattice_states = states;
  mo.drive.lattice_observed_only = !anywhere;
  // Anywhere, the lattice's drives keep the margin where RRTConnect's do not find one, and the
  // tight drives a drifting base cannot follow are left out (DriveOptions).
  mo.drive.tight_against_structure = !anywhere;
  costs = std::make_unique<MotionEdgeEvaluator>(model, mo);
  bound = std::make_unique<MotionBoundCost>(*costs);
  name = std::string("with the skid-steer lattice ") +
         (anywhere ? "anywhere" : "past observed obstacles") + " (" + std::to_string(states) +
         " states)";
}

}  // namespace asm_planner
