/// @file motion_cost_impl.h
/// Internals of MotionEdgeEvaluator shared by motion_cost.cpp (the evaluation of an edge) and
/// motion_evaluator.cpp (caching, obstacles, statistics). Not installed; not an API.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>

#include <memory>
#include <string>
#include <vector>
#include "geometry2d.h"

#include "asm_planner/motion_cost.h"

namespace asm_planner
{
namespace motion_detail
{
inline int wordsFor(const AssemblyModel& model)
{
  return (model.size() + 63) / 64;
}

inline std::string fmt(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

inline std::string at(const Pose2D& p)
{
  return "(" + fmt(p.x) + ", " + fmt(p.y) + ")";
}

inline std::string rectText(const Rect& r)
{
  return "[" + fmt(r.min[0]) + ", " + fmt(r.max[0]) + "] x [" + fmt(r.min[1]) + ", " +
         fmt(r.max[1]) + "]";
}

inline bool inside(const Pose2D& p, const Rect& r)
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

inline uint64_t mix(uint64_t h, int64_t v)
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
constexpr int RETRIEVE_DRIVE = 0;    // b: from_position, c: component
constexpr int CARRY_DRIVE = 1;       // b: component, c: approach
constexpr int OPEN_CARRY_DRIVE = 2;  // as CARRY_DRIVE, the stored components not counting

struct EdgeEntry
{
  EdgeCost cost;
  bool sampled = false;        // a drive came from RRTConnect (depends on the whole world)
  bool lasting_known = false;  // impassable: EdgeCost::lasting was found out (EdgeQuery::lasting)
};

struct Worker
{
  std::unique_ptr<MotionWorld> world;
  std::unique_ptr<DrivePlanner> planner;
  std::size_t synced = 0;  // observed obstacles already added to `world`
  unsigned generation = 0;
};

inline bool pathNear(const std::vector<Pose2D>& path, geometry::Vec2 p, double d)
{
  for (std::size_t i = 1; i < path.size(); ++i)
    if (geometry::pointSegmentDistance(p, {path[i - 1].x, path[i - 1].y}, {path[i].x, path[i].y}) <
        d)
      return true;
  return false;
}

template <typename Map, typename Pred>
inline std::size_t eraseIf(Map& map, Pred pred)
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

}  // namespace motion_detail

struct MotionEdgeEvaluator::Impl
{
  Impl(const AssemblyModel& m, const MotionCostOptions& o) : model(m), options(o), proxy(m) {}

  /// The evaluation, or with `bound_only` its cheap lower bound (see MotionEdgeEvaluator::bound).
  EdgeCost compute(const EdgeQuery& q, motion_detail::Worker& w, bool& sampled,
                   bool bound_only = false);
  DriveResult drive(motion_detail::Worker& w, const motion_detail::Key& key, const Pose2D& from,
                    const Pose2D& to, const WorldScene& scene);
  /// A drive from an arbitrary pose (repair, re-plan, setup tasks): not cached, seeded from its
  /// poses, planned with DrivePlanner::planOneOff (more seeds when sampling finds nothing), or
  /// with DrivePlanner::planReturn when it brings a carried component back to its slot.
  DriveResult poseDrive(motion_detail::Worker& w, const Pose2D& from, const Pose2D& to,
                        const WorldScene& scene, int64_t salt, bool returning = false);
  std::unique_ptr<motion_detail::Worker> acquire();
  void release(std::unique_ptr<motion_detail::Worker> w);
  motion_detail::Key edgeKey(const EdgeQuery& q) const;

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
  std::vector<std::unique_ptr<motion_detail::Worker>> idle;

  mutable std::mutex cache_mutex;
  std::unordered_map<motion_detail::Key, motion_detail::EdgeEntry, motion_detail::KeyHash> edges;
  std::unordered_map<motion_detail::Key, DriveResult, motion_detail::KeyHash> drives;
  uint64_t hits = 0;
  uint64_t evaluations = 0;
  std::vector<double> durations_ms;
};

}  // namespace asm_planner
