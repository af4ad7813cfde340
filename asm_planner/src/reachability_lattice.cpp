/// @file reachability_lattice.cpp
/// The skid-steer lattice search of checkInstallable() (reachability.h).

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "reachability_internal.h"

namespace asm_planner
{
namespace reachability_detail
{
bool LatticeSearch::connects(const Pose2D& from, const Pose2D& to, uint64_t& states,
                             std::vector<Pose2D>& path)
{
  path.clear();
  const Rect& room = world_.model().goal().environment.bounds;
  const double r = opt_.resolution;
  // Lattice point (i, j) is from + r * (i, j); i in [i0, i0 + nx).
  i0_ = static_cast<int>(std::floor((room.min[0] - from.x) / r));
  j0_ = static_cast<int>(std::floor((room.min[1] - from.y) / r));
  nx_ = static_cast<int>(std::ceil((room.max[0] - from.x) / r)) - i0_ + 1;
  ny_ = static_cast<int>(std::ceil((room.max[1] - from.y) / r)) - j0_ + 1;
  from_ = from;
  to_ = to;
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_ * HEADINGS;
  pose_.assign(n, 0);
  turn_.assign(n, 0);
  states_ = &states;
  const int sh = nearestHeading(from.yaw);
  const int gh = nearestHeading(to.yaw);
  const int gi = static_cast<int>(std::lround((to.x - from.x) / r));
  const int gj = static_cast<int>(std::lround((to.y - from.y) / r));
  if (!inside(0, 0) || !inside(gi, gj))
    return false;
  // The exact poses and the turns onto the lattice's headings.
  if (!free(from) || !free(to) || !sweepFree(from, from.yaw, yawOf(sh)) ||
      !sweepFree(to, yawOf(gh), to.yaw) || !stateFree(0, 0, sh) || !stateFree(gi, gj, gh))
    return false;

  // A search state: the lattice pose, and with a bound on reversals, the direction of the
  // straight move next to it on its side's path (0 none yet, 1 forwards, 2 backwards: in the
  // drive's own time) and the reversals on that side's path so far.
  const bool bounded = max_reversals_ >= 0;
  const int kmax = bounded ? max_reversals_ : 0;
  const uint64_t dirs = bounded ? 3 : 1;
  struct State
  {
    std::size_t pose;
    int dir, k;
  };
  auto key = [&](int side, const State& s)
  { return ((static_cast<uint64_t>(s.pose) * dirs + s.dir) * (kmax + 1) + s.k) * 2 + side; };
  auto stateOf = [&](uint64_t key)
  {
    State s;
    key /= 2;
    s.k = static_cast<int>(key % (kmax + 1));
    key /= kmax + 1;
    s.dir = static_cast<int>(key % dirs);
    s.pose = static_cast<std::size_t>(key / dirs);
    return s;
  };
  std::unordered_map<uint64_t, uint64_t> parent;  // key -> the key it was reached from
  const State start{index(0, 0, sh), 0, 0};
  const State goal{index(gi, gj, gh), 0, 0};
  const uint64_t start_key = key(0, start), goal_key = key(1, goal);
  auto finish = [&](uint64_t a, uint64_t b)
  {
    // a: a key of the side from `from`, b: one of the side from `to`, both at the same pose.
    std::vector<std::size_t> chain;
    for (uint64_t v = a;; v = parent[v])
    {
      chain.push_back(stateOf(v).pose);
      if (v == start_key)
        break;
    }
    std::reverse(chain.begin(), chain.end());
    for (uint64_t v = b;; v = parent[v])
    {
      if (stateOf(v).pose != chain.back())
        chain.push_back(stateOf(v).pose);
      if (v == goal_key)
        break;
    }
    path.push_back(from);
    for (std::size_t v : chain)
    {
      int i, j, h;
      cellOf(v, i, j, h);
      path.push_back(poseOf(i, j, h));
    }
    path.push_back(to);
    return true;
  };
  parent[start_key] = start_key;
  parent[goal_key] = goal_key;
  if (start.pose == goal.pose)
    return finish(start_key, goal_key);

  // Best-first from both ends at once (the moves are reversible): where the two ends are not
  // connected, the search stops as soon as the smaller of their regions is exhausted, which is
  // usually the pocket of an approach pose a long component enters along one line only. A move
  // is checked when the state it reaches is taken from the queue, not when it is queued: most
  // queued states are never taken, and a turn's sweep is a score of collision checks.
  struct Entry
  {
    double priority;
    uint64_t key, from;  // the state queued, and the state it is reached from
    bool operator>(const Entry& o) const
    {
      return priority > o.priority || (priority == o.priority && key > o.key);
    }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
  Queue open[2];
  auto expand = [&](int side, uint64_t at_key, const State& at)
  {
    int i, j, h;
    cellOf(at.pose, i, j, h);
    // Towards the other end's lattice pose.
    const int ti = side == 0 ? gi : 0, tj = side == 0 ? gj : 0, th = side == 0 ? gh : sh;
    // move: 0 a turn, else the drive's own direction of the straight move (1 fwd, 2 back).
    auto queue = [&](int ni, int nj, int nh, int move)
    {
      State m{index(ni, nj, nh), at.dir, at.k};
      if (bounded && move != 0)
      {
        m.k += at.dir != 0 && at.dir != move;
        m.dir = move;
        if (m.k > kmax)
          return;
      }
      const uint64_t mk = key(side, m);
      if (!parent.count(mk))
        open[side].push({std::hypot(ni - ti, nj - tj) + 0.1 * headingGap(nh, th), mk, at_key});
    };
    for (int sign : {1, -1})
    {
      const int ni = i + sign * STEP[h][0];
      const int nj = j + sign * STEP[h][1];
      // The drive's own direction: side 0 drives at -> m, side 1 drives m -> at.
      if (inside(ni, nj))
        queue(ni, nj, h, (side == 0) == (sign > 0) ? 1 : 2);
    }
    for (int nh : {(h + 1) % HEADINGS, (h + HEADINGS - 1) % HEADINGS})
      queue(i, j, nh, 0);
  };
  // The move between the states a and b (neighbours on the lattice) is free.
  auto moveFree = [&](const State& a, const State& b)
  {
    int i, j, h, ni, nj, nh;
    cellOf(a.pose, i, j, h);
    cellOf(b.pose, ni, nj, nh);
    if (!stateFree(ni, nj, nh))
      return false;
    return h == nh ? midFree(i, j, ni, nj, h) : turnFree(i, j, h, nh);
  };
  expand(0, start_key, start);
  expand(1, goal_key, goal);
  for (int side = 0;; side = 1 - side)
  {
    if (budget_.spent(states) || open[side].empty())
      return false;
    const Entry e = open[side].top();
    open[side].pop();
    const State m = stateOf(e.key);
    if (parent.count(e.key) || !moveFree(stateOf(e.from), m))
      continue;
    parent[e.key] = e.from;
    // The other side at the same pose, with few enough reversals between them.
    for (int od = 0; od < static_cast<int>(dirs); ++od)
      for (int ok = 0; ok + m.k <= kmax; ++ok)
      {
        const bool flip = m.dir != 0 && od != 0 && m.dir != od;
        const uint64_t other = key(1 - side, State{m.pose, od, ok});
        if (ok + m.k + flip <= kmax && parent.count(other))
          return side == 0 ? finish(e.key, other) : finish(other, e.key);
      }
    expand(side, e.key, m);
  }
}

}  // namespace reachability_detail
}  // namespace asm_planner
