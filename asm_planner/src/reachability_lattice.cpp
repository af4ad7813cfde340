/// @file reachability_lattice.cpp
/// The skid-steer lattice search of checkInstallable() (reachability.h).

#include <algorithm>
#include <cmath>
#include <queue>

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
  seen_.assign(n, 0);
  parent_.assign(n, 0);
  states_ = &states;
  const int sh = nearestHeading(from.yaw);
  const int gh = nearestHeading(to.yaw);
  const int gi = static_cast<int>(std::lround((to.x - from.x) / r));
  const int gj = static_cast<int>(std::lround((to.y - from.y) / r));
  if (!inside(0, 0) || !inside(gi, gj))
    return false;
  const std::size_t start = index(0, 0, sh);
  const std::size_t goal = index(gi, gj, gh);
  // The exact poses and the turns onto the lattice's headings.
  if (!free(from) || !free(to) || !sweepFree(from, from.yaw, yawOf(sh)) ||
      !sweepFree(to, yawOf(gh), to.yaw))
    return false;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  seen_[start] = 1;
  if (!stateFree(0, 0, sh))
    return false;
  open.push({0.0, start});
  while (!open.empty())
  {
    if (budget_.spent(states))
      return false;
    const std::size_t at = open.top().second;
    open.pop();
    if (at == goal)
    {
      for (std::size_t v = at;; v = parent_[v])
      {
        const int vh = static_cast<int>(v % HEADINGS);
        path.push_back(poseOf(static_cast<int>((v / HEADINGS) % nx_) + i0_,
                              static_cast<int>(v / HEADINGS / nx_) + j0_, vh));
        if (v == start)
          break;
      }
      path.push_back(from);
      std::reverse(path.begin(), path.end());
      path.push_back(to);
      return true;
    }
    const int h = static_cast<int>(at % HEADINGS);
    const int i = static_cast<int>((at / HEADINGS) % nx_) + i0_;
    const int j = static_cast<int>(at / HEADINGS / nx_) + j0_;
    auto push = [&](int ni, int nj, int nh)
    {
      const std::size_t m = index(ni, nj, nh);
      seen_[m] = 1;
      parent_[m] = at;
      open.push({std::hypot(ni - gi, nj - gj) + 0.1 * headingGap(nh, gh), m});
    };
    for (int sign : {1, -1})
    {
      const int ni = i + sign * STEP[h][0];
      const int nj = j + sign * STEP[h][1];
      if (inside(ni, nj) && !seen_[index(ni, nj, h)] && stateFree(ni, nj, h) &&
          midFree(i, j, ni, nj, h))
        push(ni, nj, h);
    }
    for (int nh : {(h + 1) % HEADINGS, (h + HEADINGS - 1) % HEADINGS})
      if (!seen_[index(i, j, nh)] && stateFree(i, j, nh) && turnFree(i, j, h, nh))
        push(i, j, nh);
  }
  return false;
}

}  // namespace reachability_detail
}  // namespace asm_planner
