/// @file reachability.cpp
/// checkInstallable(): the grid proof of reachability.h.

#include "asm_planner/reachability.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>

#include "asm_planner/motion_world.h"
#include "asm_planner/state_table.h"
#include "drive_internal.h"
#include "geometry2d.h"
#include "reachability_internal.h"

namespace asm_planner
{
namespace
{
using geometry::OrientedBox;
using geometry::Vec2;
using reachability_detail::Budget;
using reachability_detail::LatticeSearch;

OrientedBox toOriented(const WorldBox& b)
{
  return {{b.x, b.y}, {0.5 * b.length, 0.5 * b.width}, b.yaw};
}

/// `b` with every side moved inwards by `by` (`by` below both half extents).
OrientedBox eroded(const OrientedBox& b, double by)
{
  return {b.center, {b.half.x - by, b.half.y - by}, b.yaw};
}

/// True when part `p` and obstacle `o`, eroded by a and b with a + b = `depth`, still overlap,
/// for one of a few splits of `depth` (each one that overlaps is a proof).
bool deepOverlap(const OrientedBox& p, const OrientedBox& o, double depth)
{
  const double hp = std::min(p.half.x, p.half.y);
  const double ho = std::min(o.half.x, o.half.y);
  if (hp + ho <= depth)
    return false;
  const double lo = std::max(0.0, depth - ho);  // the least a leaving b below ho
  const double hi = std::min(depth, hp);        // the most a
  for (double f : {0.5, 0.05, 0.95})
  {
    const double a = lo + f * (hi - lo);
    if (geometry::overlap(eroded(p, a), eroded(o, depth - a)))
      return true;
  }
  return false;
}

/// The obstacles of one proof, bucketed for the part-against-obstacle queries.
class Obstacles
{
 public:
  Obstacles(const Rect& room, std::vector<OrientedBox> boxes) : boxes_(std::move(boxes))
  {
    x0_ = room.min[0] - 1.0;
    y0_ = room.min[1] - 1.0;
    nx_ = static_cast<int>(std::ceil((room.max[0] - room.min[0] + 2.0) / BUCKET)) + 1;
    ny_ = static_cast<int>(std::ceil((room.max[1] - room.min[1] + 2.0) / BUCKET)) + 1;
    buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::size_t k = 0; k < boxes_.size(); ++k)
    {
      forBuckets(geometry::aabb(boxes_[k]),
                 [&](std::vector<int>& bucket) { bucket.push_back(static_cast<int>(k)); });
    }
    stamp_.assign(boxes_.size(), 0);
  }

  /// True when `part` eroded against some obstacle by `depth` still overlaps it.
  bool blocks(const OrientedBox& part, double depth)
  {
    ++tick_;
    bool hit = false;
    forBuckets(geometry::aabb(part),
               [&](std::vector<int>& bucket)
               {
                 for (int k : bucket)
                 {
                   if (hit || stamp_[k] == tick_)
                     continue;
                   stamp_[k] = tick_;
                   hit = deepOverlap(part, boxes_[k], depth);
                 }
               });
    return hit;
  }

 private:
  static constexpr double BUCKET = 0.5;

  template <typename F>
  void forBuckets(const Rect& r, F f)
  {
    auto clampIndex = [](double v, int n)
    { return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1); };
    const int i0 = clampIndex((r.min[0] - x0_) / BUCKET, nx_);
    const int i1 = clampIndex((r.max[0] - x0_) / BUCKET, nx_);
    const int j0 = clampIndex((r.min[1] - y0_) / BUCKET, ny_);
    const int j1 = clampIndex((r.max[1] - y0_) / BUCKET, ny_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        f(buckets_[static_cast<std::size_t>(j) * nx_ + i]);
  }

  std::vector<OrientedBox> boxes_;
  std::vector<std::vector<int>> buckets_;
  std::vector<uint32_t> stamp_;
  uint32_t tick_ = 0;
  double x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
};

/// The grid search for one (component, approach): the robot carrying it from `from` to `to`.
class CarrySearch
{
 public:
  CarrySearch(const Rect& room, const ReachabilityOptions& options) : room_(room), opt_(options)
  {
    nx_ = std::max(1, static_cast<int>(std::ceil((room.max[0] - room.min[0]) / opt_.resolution)));
    ny_ = std::max(1, static_cast<int>(std::ceil((room.max[1] - room.min[1]) / opt_.resolution)));
    dyaw_ = 2.0 * M_PI / opt_.yaw_steps;
  }

  /// `parts`: the robot's boxes at the pose (0, 0, 0) (base first). Returns true when the grid
  /// connects the cells of `from` and `to`; `states` counts the states it classified.
  bool connects(Obstacles& obstacles, const std::vector<OrientedBox>& parts, const Pose2D& from,
                const Pose2D& to, uint64_t& states)
  {
    const double half_diagonal = opt_.resolution * M_SQRT1_2;
    std::vector<double> depth;
    for (const OrientedBox& p : parts)
    {
      double rho = 0.0;
      for (const Vec2& c : geometry::corners(p))
        rho = std::max(rho, geometry::norm(c));
      // 1e-9: the bound is strict (a + b must exceed the largest displacement).
      depth.push_back(half_diagonal + rho * 0.5 * dyaw_ + 1e-9);
    }
    const std::size_t n = static_cast<std::size_t>(nx_) * ny_ * opt_.yaw_steps;
    std::vector<uint8_t> seen(n, 0);
    auto blocked = [&](int i, int j, int k)
    {
      ++states;
      const Pose2D at{room_.min[0] + (i + 0.5) * opt_.resolution,
                      room_.min[1] + (j + 0.5) * opt_.resolution, -M_PI + (k + 0.5) * dyaw_};
      for (std::size_t q = 0; q < parts.size(); ++q)
      {
        const Vec2 c = geometry::transform(at, parts[q].center);
        const OrientedBox placed{c, parts[q].half, parts[q].yaw + at.yaw};
        if (obstacles.blocks(placed, depth[q]))
          return true;
      }
      return false;
    };
    int si, sj, sk, gi, gj, gk;
    cellOf(from, si, sj, sk);
    cellOf(to, gi, gj, gk);
    const std::size_t goal = index(gi, gj, gk);
    auto h = [&](int i, int j) { return std::hypot(i - gi, j - gj); };
    // Greedy best-first: any order finds the goal when it is connected; this one fast.
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const std::size_t start = index(si, sj, sk);
    seen[start] = 1;
    if (blocked(si, sj, sk))
      return false;
    open.push({h(si, sj), start});
    while (!open.empty())
    {
      if (budget_.spent(states))
        return false;
      const std::size_t at = open.top().second;
      open.pop();
      if (at == goal)
        return true;
      const int k = static_cast<int>(at % opt_.yaw_steps);
      const int i = static_cast<int>((at / opt_.yaw_steps) % nx_);
      const int j = static_cast<int>(at / opt_.yaw_steps / nx_);
      const int next[6][3] = {{i + 1, j, k},
                              {i - 1, j, k},
                              {i, j + 1, k},
                              {i, j - 1, k},
                              {i, j, (k + 1) % opt_.yaw_steps},
                              {i, j, (k + opt_.yaw_steps - 1) % opt_.yaw_steps}};
      for (const auto& v : next)
      {
        if (v[0] < 0 || v[0] >= nx_ || v[1] < 0 || v[1] >= ny_)
          continue;
        const std::size_t m = index(v[0], v[1], v[2]);
        if (seen[m])
          continue;
        seen[m] = 1;
        if (!blocked(v[0], v[1], v[2]))
          open.push({h(v[0], v[1]), m});
      }
    }
    return false;
  }

 private:
  std::size_t index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(j) * nx_ + i) * opt_.yaw_steps + k;
  }

  void cellOf(const Pose2D& p, int& i, int& j, int& k) const
  {
    i = std::clamp(static_cast<int>(std::floor((p.x - room_.min[0]) / opt_.resolution)), 0,
                   nx_ - 1);
    j = std::clamp(static_cast<int>(std::floor((p.y - room_.min[1]) / opt_.resolution)), 0,
                   ny_ - 1);
    const double yaw = std::remainder(p.yaw, 2.0 * M_PI) + M_PI;  // [0, 2 pi]
    k = static_cast<int>(std::floor(yaw / dyaw_)) % opt_.yaw_steps;
  }

  Rect room_;
  ReachabilityOptions opt_;
  int nx_ = 1, ny_ = 1;
  double dyaw_ = 0.0;

 public:
  Budget budget_;
};

}  // namespace

ReachabilityResult checkInstallable(const AssemblyModel& model, const ReachabilityQuery& query,
                                    const ReachabilityOptions& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  ReachabilityResult result;
  auto finish = [&](Outcome outcome)
  {
    result.outcome = std::move(outcome);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  if (!(options.resolution > 0.0) || options.yaw_steps < 4 || !(options.fixed_margin >= 0.0))
    return finish(Outcome::failure(
        StatusCode::INVALID_REQUEST,
        "reachability: resolution must be positive, yaw_steps >= 4, fixed_margin >= 0"));
  const int n = model.size();
  std::vector<char> installed(n, 0), away(n, 0);
  for (int c : query.installed)
  {
    if (c < 0 || c >= n)
      return finish(Outcome::failure(StatusCode::INVALID_REQUEST,
                                     "reachability: installed component index out of range"));
    installed[c] = 1;
  }
  for (int c : query.away)
  {
    if (c < 0 || c >= n)
      return finish(Outcome::failure(StatusCode::INVALID_REQUEST,
                                     "reachability: away component index out of range"));
    away[c] = 1;
  }

  MotionWorld world(model);
  for (const ObstacleSpec& o : query.obstacles)
    world.addObstacle(o);
  const Rect& room = model.goal().environment.bounds;
  // `in_slot[c]`: c still stands in its slot (an obstacle to every other component's carry).
  std::vector<char> in_slot(n, 0);
  for (int c = 0; c < n; ++c)
    in_slot[c] = !installed[c] && !away[c];
  std::vector<int> verdict(n, 0);  // 0 unknown, 1 possible
  std::vector<uint64_t> states(n, 0);
  std::vector<std::vector<Pose2D>> paths(n);
  for (int c = 0; c < n; ++c)
    if (!installed[c] && away[c])
      verdict[c] = 1;

  std::vector<Word> installed_words(static_cast<std::size_t>(n + 63) / 64, 0);
  for (int c = 0; c < n; ++c)
    if (installed[c])
      setBit(installed_words.data(), c);

  // Exact checks of the poses the model fixes, against what stays (walls, obstacles, observed
  // obstacles, installed components; the stored ones may leave): the base at the pick pose, and
  // per approach the component held at the pick pose and at the approach pose.
  std::vector<std::string> pose_blocked(n);
  std::vector<std::vector<char>> approach_out(n);
  for (int c = 0; c < n; ++c)
  {
    if (installed[c] || away[c])
      continue;
    const Component& comp = model.component(c);
    WorldScene scene{installed_words.data(), c, {}};
    scene.stored = false;
    world.setScene(scene);
    const int hit = world.robotCollision(comp.pick);
    if (hit >= 0)
    {
      pose_blocked[c] = "the robot at its pick pose " + drive_detail::formatPose(comp.pick) +
                        " collides with " + world.objects()[hit].name;
      continue;
    }
    approach_out[c].assign(comp.approaches.size(), 0);
    std::string why;
    for (std::size_t k = 0; k < comp.approaches.size(); ++k)
    {
      scene.carried = {c, MotionWorld::carriedYaw(model, c, static_cast<int>(k))};
      world.setScene(scene);
      for (const Pose2D& p : {comp.pick, comp.approaches[k]})
      {
        const int h = world.robotCollision(p);
        if (h >= 0 && !approach_out[c][k])
        {
          approach_out[c][k] = 1;
          why += (why.empty() ? "" : "; ") + std::string("approach ") + std::to_string(k) +
                 ": holding it at " + drive_detail::formatPose(p) + " the robot collides with " +
                 world.objects()[h].name;
        }
      }
    }
    if (std::all_of(approach_out[c].begin(), approach_out[c].end(), [](char o) { return o; }))
      pose_blocked[c] = why;
  }

  CarrySearch search(room, options);
  LatticeSearch lattice(world, options);
  std::vector<char> left_slot(n, 0);
  // A search that failed is repeated only once a slot has been emptied since.
  int freed = 0;
  std::vector<int> failed_at(n, -1);
  uint64_t total = 0;
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int c = 0; c < n; ++c)
    {
      if (installed[c] || verdict[c] || failed_at[c] == freed || !pose_blocked[c].empty())
        continue;
      const uint64_t before = states[c];
      if (options.max_states > 0)
        search.budget_.limit = lattice.budget_.limit = before + (options.max_states - total);
      std::vector<OrientedBox> boxes;
      for (const WorldObject& o : world.objects())
      {
        const bool counts =
            o.kind == WorldObjectKind::WALL || o.kind == WorldObjectKind::OBSTACLE ||
            o.kind == WorldObjectKind::OBSERVED ||
            (o.kind == WorldObjectKind::STORED && o.component != c && in_slot[o.component]) ||
            (o.kind == WorldObjectKind::INSTALLED && installed[o.component]);
        if (!counts)
          continue;
        OrientedBox b = toOriented(o.box);
        const bool fixed =
            o.kind != WorldObjectKind::STORED && o.kind != WorldObjectKind::INSTALLED;
        if (!fixed || options.fixed_margin <= 0.0)
        {
          boxes.push_back(b);
          continue;
        }
        // The box grown by the margin is the union of these two and four corner discs: the
        // two alone never claim a pose with clearance >= margin.
        boxes.push_back({b.center, {b.half.x + options.fixed_margin, b.half.y}, b.yaw});
        boxes.push_back({b.center, {b.half.x, b.half.y + options.fixed_margin}, b.yaw});
      }
      Obstacles obstacles(room, std::move(boxes));
      const Component& comp = model.component(c);
      for (std::size_t k = 0; k < comp.approaches.size() && !verdict[c]; ++k)
      {
        if (approach_out[c][k])
          continue;
        const CarriedComponent held{c, MotionWorld::carriedYaw(model, c, static_cast<int>(k))};
        bool connected = false;
        if (options.model == ReachabilityModel::HOLONOMIC)
        {
          const WorldBox base = world.robotBox(Pose2D{0.0, 0.0, 0.0});
          // The carried box as the planner's world holds it: CARRY_MARGIN smaller each side.
          const OrientedBox part =
              eroded(toOriented(world.carriedBox(Pose2D{0.0, 0.0, 0.0}, held)), CARRY_MARGIN);
          std::vector<OrientedBox> parts{toOriented(base)};
          // A lifted component passes over some of the boxes (carry_height); leaving it out
          // keeps the proof sound: only more poses are free.
          if (!(model.goal().manipulator.carry_height > 0.0))
            parts.push_back(part);
          connected = search.connects(obstacles, parts, comp.pick, comp.approaches[k], states[c]);
        }
        else
        {
          for (int d = 0; d < n; ++d)
            left_slot[d] = !in_slot[d];
          WorldScene scene{installed_words.data(), c, held};
          scene.left_slot = &left_slot;
          world.setScene(scene);
          connected = lattice.connects(comp.pick, comp.approaches[k], states[c], paths[c]);
        }
        verdict[c] = connected;
      }
      total += states[c] - before;
      if (search.budget_.exhausted || lattice.budget_.exhausted)
        return finish(
            Outcome::failure(StatusCode::TIMEOUT, "reachability: the budget of " +
                                                      std::to_string(options.max_states) +
                                                      " states ran out before an answer"));
      if (verdict[c])
      {
        in_slot[c] = 0;
        ++freed;
        changed = true;
      }
      else
        failed_at[c] = freed;
    }
  }

  std::string first;
  for (int c = 0; c < n; ++c)
  {
    if (installed[c])
      continue;
    ComponentReachability r;
    r.component = c;
    r.possible = verdict[c] != 0;
    r.states = states[c];
    r.path = paths[c];
    result.states += states[c];
    if (!r.possible)
    {
      const Component& comp = model.component(c);
      if (!pose_blocked[c].empty())
        r.reason = "no plan can install " + comp.id + ": " + pose_blocked[c];
      else
        r.reason = "no plan can install " + comp.id + ": carrying it from its pick pose " +
                   drive_detail::formatPose(comp.pick) + " the robot reaches none of its " +
                   std::to_string(comp.approaches.size()) +
                   " approach poses, in any order of the components that can leave storage " +
                   (options.model == ReachabilityModel::HOLONOMIC
                        ? "(grid proof over "
                        : "(skid-steer lattice, exhaustive at its resolution but not a proof, "
                          "over ") +
                   "the walls, the obstacles, the observed obstacles, the installed components "
                   "and the stored ones that cannot leave; " +
                   std::to_string(r.states) + " states)";
      if (first.empty())
        first = r.reason;
    }
    result.components.push_back(r);
  }
  if (!first.empty())
    return finish(Outcome::failure(StatusCode::INFEASIBLE, first));
  return finish(Outcome::success("every component not installed may still be installed"));
}

}  // namespace asm_planner
